// computeFamiliesData: the time-open scan (Figures 4.1, 4.2) forms disjoint N-burn families
// whose 5-burn member reaching 5000 fps starts with the 1960 fps impulse and takes the 22.98 h
// of Figure 4.8; the approximate solution's N range is Table 3.1's; the optimal 5-burn
// time-open solution exists at 15000 fps (section 4.2's text).

#include "appendixbfamilies.h"
#include "thesis_csv.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/base/problem.h"
#include "perigee/singleton/families.h"
#include "perigee/singleton/solver.h"

#include <QtTest>

using namespace perigee;

class TestFamilies : public QObject {
    Q_OBJECT
private:
    FamiliesData m_data;

private slots:
    void initTestCase()
    {
        m_data = familiestest::appendixBFamilies(thesisFamilyVinfs());
        QVERIFY(!m_data.cancelled);
        QCOMPARE(m_data.byBurns.size(), std::size_t{4});
        QCOMPARE(m_data.byBurns.back().vinf, 15000.0 * constants::foot);
    }

    void familiesAreDisjoint()
    {
        QVERIFY(m_data.scan.size() >= 6);
        // N decreases as Delta-V1 grows, and the first-impulse intervals do not overlap.
        for (std::size_t i = 0; i + 1 < m_data.scan.size(); ++i) {
            const FamilyScanCurve& fewer = m_data.scan[i];     // sorted by N ascending
            const FamilyScanCurve& more = m_data.scan[i + 1];
            QVERIFY(fewer.burns < more.burns);
            QVERIFY(more.points.back().firstImpulse < fewer.points.front().firstImpulse);
        }
        for (const FamilyScanCurve& c : m_data.scan)
            for (std::size_t i = 1; i < c.points.size(); ++i)
                QVERIFY(c.points[i].vinf >= c.points[i - 1].vinf); // Fig. 4.1: rising in Delta-V1
    }

    void fiveBurnMemberMatchesFigure48()
    {
        const FamilyScanCurve* five = familiestest::scanCurve(m_data, 5);
        QVERIFY(five);
        const double target = 5000.0 * constants::foot;
        for (std::size_t i = 1; i < five->points.size(); ++i) {
            const FamilyScanPoint& a = five->points[i - 1];
            const FamilyScanPoint& b = five->points[i];
            if (a.vinf <= target && b.vinf >= target) {
                const double s = (target - a.vinf) / (b.vinf - a.vinf);
                const double dv1 = (a.firstImpulse + s * (b.firstImpulse - a.firstImpulse)) / constants::foot;
                const double ts = (a.transferTime + s * (b.transferTime - a.transferTime)) / 3600.0;
                QVERIFY2(std::abs(dv1 - 1960.0) < 1.5, qPrintable(QString::number(dv1)));  // printed to 1 fps
                QVERIFY2(std::abs(ts - 22.98) < 0.02, qPrintable(QString::number(ts)));    // 22.987, truncated
                return;
            }
        }
        QFAIL("the 5-burn family does not reach 5000 fps");
    }

    void approximateRangeIsTable31()
    {
        // Table 3.1: 5000 fps -> N 4..31, 10000 fps -> 5..8, 15000 fps -> none (N shown up to 10).
        const auto rows = thesis::readTable("table-3.1.csv").rows;
        for (const auto& row : rows) {
            const double vinfFps = row.at(QStringLiteral("v_inf_fps")).toDouble();
            const BurnCountSeries* series = nullptr;
            for (const BurnCountSeries& s : m_data.byBurns)
                if (std::abs(s.vinf / constants::foot - vinfFps) < 1e-6)
                    series = &s;
            if (!series)
                continue;
            QList<int> valid;
            for (const BurnCountPoint& p : series->approximate)
                if (p.shortBurnOk)
                    valid.append(p.burns);
            const QString lower = row.at(QStringLiteral("lower_N"));
            if (lower.isEmpty()) {
                QVERIFY(valid.isEmpty());
                continue;
            }
            const QString upperText = row.at(QStringLiteral("upper_N"));
            const int upper = upperText == QLatin1String("inf") ? 10 : std::min(10, upperText.toInt());
            QList<int> expected;
            for (int n = lower.toInt(); n <= upper; ++n)
                expected.append(n);
            QCOMPARE(valid, expected);
        }
    }

    void optimalFiveBurnAt15000()
    {
        const BurnCountSeries& s = m_data.byBurns.back();
        bool five = false;
        for (const BurnCountPoint& p : s.optimal)
            five = five || (p.burns == 5 && p.shortBurnOk);
        QVERIFY(five);
    }

    void familyReachIsWhereBurnNMinus1Escapes_data()
    {
        QTest::addColumn<int>("burns");
        for (int n : {2, 3, 5, 10})
            QTest::newRow(qPrintable(QStringLiteral("N = %1").arg(n))) << n;
    }

    // familyRange's upper end of the time-open N-burn family is the recursion's, worked out in
    // appendixbfamilies.h with Appendix B's V0 and c; for N = 5 it is the 15467 ft/s the
    // workbench's banner quotes (docs/workbench.md).
    void familyReachIsWhereBurnNMinus1Escapes()
    {
        QFETCH(int, burns);
        const EscapeProblem p = appendixBProblem();
        const FamilyRange range = familyRange(p, burns, 0.0);
        QVERIFY(range.exists);
        const double derived = familiestest::timeOpenFamilyMaxVinf(p.circularSpeed(), p.exhaustVelocity(), burns);
        QVERIFY2(std::abs(range.maxVinf / derived - 1.0) < 1e-9,
                 qPrintable(QStringLiteral("%1 ft/s, derived %2 ft/s").arg(range.maxVinf / constants::foot, 0, 'f', 6)
                                .arg(derived / constants::foot, 0, 'f', 6)));
        if (burns == 5)
            QCOMPARE(QString::number(derived / constants::foot, 'f', 0), QStringLiteral("15467"));
    }

    void cancelAndBadRequest()
    {
        FamiliesRequest request;
        request.vinfs = {5000.0 * constants::foot};
        const FamiliesData cancelled = computeFamiliesData(appendixBProblem(), request, [] { return true; });
        QVERIFY(cancelled.cancelled);
        request.maxBurns = 0;
        QVERIFY_THROWS_EXCEPTION(perigee::Error, computeFamiliesData(appendixBProblem(), request));
        request.maxBurns = 10;
        request.scanPoints = 2;
        QVERIFY_THROWS_EXCEPTION(perigee::Error, computeFamiliesData(appendixBProblem(), request));
    }
};

QTEST_APPLESS_MAIN(TestFamilies)
#include "test_families.moc"
