// computeFamiliesData and FamiliesChart: the time-open scan (Figures 4.1, 4.2) forms disjoint
// N-burn families whose 5-burn member reaching 5000 fps starts with the 1960 fps impulse and
// takes the 22.98 h of Figure 4.8; the approximate solution's N range is Table 3.1's; the
// optimal 5-burn time-open solution exists at 15000 fps (section 4.2's text); the widget
// shows one graph per N and per V_inf in labelled axes.

#include "plot_fixtures.h"

#include "perigee/error.h"
#include "perigee/widgets/familieschart.h"

#include <QTabWidget>

using namespace perigee;
using namespace perigee::widgets;

class TestFamiliesChart : public QObject {
    Q_OBJECT
private:
    FamiliesData m_data;

    const FamilyScanCurve* scanCurve(int burns) const
    {
        for (const FamilyScanCurve& c : m_data.scan)
            if (c.burns == burns)
                return &c;
        return nullptr;
    }

private slots:
    void initTestCase()
    {
        FamiliesRequest request;
        request.maxBurns = 10;
        request.vinfs = {fixtures::vinf5000, fixtures::vinf10000, 15000.0 * fixtures::foot};
        m_data = computeFamiliesData(fixtures::appendixB(), request);
        QVERIFY(!m_data.cancelled);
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
        const FamilyScanCurve* five = scanCurve(5);
        QVERIFY(five);
        const double target = fixtures::vinf5000;
        for (std::size_t i = 1; i < five->points.size(); ++i) {
            const FamilyScanPoint& a = five->points[i - 1];
            const FamilyScanPoint& b = five->points[i];
            if (a.vinf <= target && b.vinf >= target) {
                const double s = (target - a.vinf) / (b.vinf - a.vinf);
                const double dv1 = (a.firstImpulse + s * (b.firstImpulse - a.firstImpulse)) / fixtures::foot;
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
        const auto rows = fixtures::readCsv("table-3.1.csv");
        for (const auto& row : rows) {
            const double vinfFps = row.at(QStringLiteral("v_inf_fps")).toDouble();
            const BurnCountSeries* series = nullptr;
            for (const BurnCountSeries& s : m_data.byBurns)
                if (std::abs(s.vinf / fixtures::foot - vinfFps) < 1e-6)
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

    void widgetShowsTheData()
    {
        FamiliesChart chart;
        chart.setData(m_data, UnitSystem::Thesis);
        using P = FamiliesChart::Panel;
        QCOMPARE(chart.plot(P::VinfVsFirstImpulse)->graphCount(), static_cast<int>(m_data.scan.size()));
        QCOMPARE(chart.plot(P::TransferTimeVsFirstImpulse)->graphCount(), static_cast<int>(m_data.scan.size()));
        QCOMPARE(chart.plot(P::LossVsBurns)->graphCount(), 2 * static_cast<int>(m_data.byBurns.size()));
        const FamilyScanCurve* five = scanCurve(5);
        QCPGraph* g = chart.scanGraph(P::VinfVsFirstImpulse, 5);
        QVERIFY(g);
        QCOMPARE(g->dataCount(), static_cast<int>(five->points.size()));
        const auto d = g->data()->at(3);
        QCOMPARE(d->key, five->points[3].firstImpulse / fixtures::foot);
        QCOMPARE(d->value, five->points[3].vinf / fixtures::foot);
        QCPGraph* t = chart.scanGraph(P::TransferTimeVsFirstImpulse, 5);
        QCOMPARE(t->data()->at(3)->value, five->points[3].transferTime / 3600.0);
        QVERIFY(chart.optimalGraph(P::TransferTimeVsBurns, 0)->dataCount() > 0);
        QVERIFY(chart.approximateGraph(P::LossVsBurns, 0)->dataCount() > 0);
        for (UnitSystem u : {UnitSystem::Thesis, UnitSystem::SI}) {
            chart.setUnits(u);
            const QString speed = QStringLiteral("(%1)").arg(QString::fromUtf8(unitName(u, Quantity::Speed)));
            QVERIFY(chart.plot(P::VinfVsFirstImpulse)->xAxis->label().contains(speed));
            QVERIFY(chart.plot(P::VinfVsFirstImpulse)->yAxis->label().contains(speed));
            QVERIFY(chart.plot(P::TransferTimeVsFirstImpulse)->yAxis->label().contains(QStringLiteral("(h)")));
            QVERIFY(chart.plot(P::LossVsBurns)->yAxis->label().contains(speed));
            QVERIFY(chart.plot(P::TransferTimeVsBurns)->yAxis->label().contains(QStringLiteral("(h)")));
        }
        QCOMPARE(chart.scanGraph(P::VinfVsFirstImpulse, 5)->data()->at(3)->value, five->points[3].vinf);
        QCOMPARE(chart.plots().size(), 4);
        QCOMPARE(chart.plotNames().size(), 4);
        chart.setStale(true);
        for (QCustomPlot* p : chart.plots())
            QVERIFY(p->graphicsEffect());
    }

    void cancelAndBadRequest()
    {
        FamiliesRequest request;
        request.vinfs = {fixtures::vinf5000};
        const FamiliesData cancelled = computeFamiliesData(fixtures::appendixB(), request, [] { return true; });
        QVERIFY(cancelled.cancelled);
        request.maxBurns = 0;
        QVERIFY_THROWS_EXCEPTION(perigee::Error, computeFamiliesData(fixtures::appendixB(), request));
        request.maxBurns = 10;
        request.scanPoints = 2;
        QVERIFY_THROWS_EXCEPTION(perigee::Error, computeFamiliesData(fixtures::appendixB(), request));
    }
};

QTEST_MAIN(TestFamiliesChart)
#include "test_families_chart.moc"
