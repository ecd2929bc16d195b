// ScheduleChart: the Figure 4.8 rows show the thesis's printed impulses, burn times, coast
// semimajor axes and periods (tests/data/figure-4.8.csv); segment extents are the schedule's
// cumulative impulses in either unit system; axis labels carry units; hovering a burn shows
// its numbers; stale dims.

#include "plot_fixtures.h"

#include "perigee/widgets/schedulechart.h"

#include <QGraphicsOpacityEffect>
#include <QRegularExpression>

using namespace perigee;
using namespace perigee::widgets;

namespace {
std::vector<double> numbersIn(const QString& text)
{
    std::vector<double> out;
    static const QRegularExpression re(QStringLiteral("-?\\d+(\\.\\d+)?"));
    auto it = re.globalMatch(text);
    while (it.hasNext())
        out.push_back(it.next().captured(0).toDouble());
    return out;
}
} // namespace

class TestScheduleChart : public QObject {
    Q_OBJECT
private slots:
    void figure48AsPrinted()
    {
        const auto rows = fixtures::readCsv("figure-4.8.csv");
        QVERIFY(rows.size() == 12);
        const EscapeProblem problem = fixtures::appendixB();
        ScheduleChart chart;
        const std::vector<double> lambdas{-5000.0, 0.0, 20000.0};
        std::vector<ScheduleRow> scheduleRows;
        for (double l : lambdas)
            scheduleRows.push_back({QString(), fixtures::figure48Schedule(l)});
        chart.setSchedules(problem, scheduleRows, UnitSystem::Thesis);
        QCOMPARE(chart.rowCount(), 3);
        for (const auto& row : rows) {
            const double lambda = row.at(QStringLiteral("lambda")).toDouble();
            const int r = static_cast<int>(std::find(lambdas.begin(), lambdas.end(), lambda) - lambdas.begin());
            const int k = row.at(QStringLiteral("k")).toInt();
            QCOMPARE(chart.burnCount(r), 5);
            QCPItemRect* rect = chart.burnRect(r, k - 1);
            QVERIFY(rect);
            const double width = rect->bottomRight->coords().x() - rect->topLeft->coords().x();
            // Printed to 1 fps, sometimes truncated (tests/data/README.md: 2360 printed for 2360.8).
            QVERIFY2(std::abs(width - row.at(QStringLiteral("dV_Ik_fps")).toDouble()) < 1.0,
                     qPrintable(QStringLiteral("lambda %1 burn %2: %3").arg(lambda).arg(k).arg(width)));
            // The coast label of coast k: "a<k> = <a> mi / T<k> = <T> h".
            const QString tip = chart.burnToolTip(r, k - 1);
            QVERIFY(tip.contains(QStringLiteral("Burn %1 of 5").arg(k)));
            const QString coastLine = tip.section(QLatin1Char('\n'), -1);
            const std::vector<double> coast = numbersIn(coastLine);
            QVERIFY2(coast.size() >= 3, qPrintable(coastLine));
            // Printed to 1 mi below 10000 mi and to 4 significant digits above (20,980).
            const double printedA = row.at(QStringLiteral("coast_a_mi")).toDouble();
            QVERIFY2(std::abs(coast[1] - printedA) <= std::max(1.5, 1.0e-3 * printedA), qPrintable(coastLine));
            QVERIFY(std::abs(coast[2] - row.at(QStringLiteral("coast_T_h")).toDouble()) <= 0.015);  // printed to 0.01 h
            const QString burnLine = tip.section(QLatin1Char('\n'), 3, 3);
            QVERIFY2(std::abs(numbersIn(burnLine).front() - row.at(QStringLiteral("Tb_s")).toDouble()) <= 1.0, qPrintable(burnLine));
        }
        // The three rows share Delta-V_I = 10953 fps (Figure 4.8's total, printed to 1 fps).
        for (int r = 0; r < 3; ++r)
            QVERIFY(std::abs(chart.burnRect(r, 4)->bottomRight->coords().x() - 10953.0) < 1.0);
        // Row labels name lambda and T_s: 27.02, 22.98 (22.987 truncated), 18.79 h.
        QVERIFY(chart.rowLabel(0).contains(QStringLiteral("-5000 ft")));
        QVERIFY(chart.rowLabel(0).contains(QStringLiteral("27.02 h")));
        QVERIFY(chart.rowLabel(2).contains(QStringLiteral("18.79 h")));
    }

    void segmentsInBothUnits()
    {
        const EscapeProblem problem = fixtures::appendixB();
        const Schedule s = fixtures::figure48Schedule(0.0);
        ScheduleChart chart;
        for (UnitSystem u : {UnitSystem::SI, UnitSystem::Thesis}) {
            chart.setSchedule(problem, s, u);
            const double f = unitFactor(u, Quantity::Speed);
            for (int k = 0; k < s.burnCount(); ++k) {
                const Burn& b = s.burns[static_cast<std::size_t>(k)];
                QCOMPARE(chart.burnRect(0, k)->topLeft->coords().x(), b.impulseBefore / f);
                QCOMPARE(chart.burnRect(0, k)->bottomRight->coords().x(), (b.impulseBefore + b.impulse) / f);
            }
            const QString unit = QString::fromUtf8(unitName(u, Quantity::Speed));
            QVERIFY(chart.plot()->xAxis->label().contains(QStringLiteral("(%1)").arg(unit)));
            QVERIFY(chart.burnToolTip(0, 0).contains(unit));
            QVERIFY(chart.burnToolTip(0, 0).contains(QString::fromUtf8(unitName(u, Quantity::Distance))));
        }
        QVERIFY(chart.plot()->xAxis->label().contains(QStringLiteral("(ft/s)")));
        chart.setUnits(UnitSystem::SI);
        QVERIFY(chart.plot()->xAxis->label().contains(QStringLiteral("(m/s)")));
        QCOMPARE(chart.burnRect(0, 1)->topLeft->coords().x(), s.burns[1].impulseBefore);
    }

    void hoverShowsTheBurnsNumbers()
    {
        ScheduleChart chart;
        const Schedule s = fixtures::figure48Schedule(0.0);
        chart.setSchedule(fixtures::appendixB(), s, UnitSystem::Thesis);
        chart.resize(900, 300);
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        chart.plot()->replot();
        QCPItemRect* rect = chart.burnRect(0, 2);
        const QPoint centre = QRectF(rect->topLeft->pixelPosition(), rect->bottomRight->pixelPosition()).center().toPoint();
        const auto hit = chart.burnAt(centre);
        QVERIFY(hit);
        QCOMPARE(hit->first, 0);
        QCOMPARE(hit->second, 2);
        QTest::mouseMove(chart.plot(), centre);
        QTRY_VERIFY(!chart.hoverText().isEmpty());
        QCOMPARE(chart.hoverText(), chart.burnToolTip(0, 2));
        const QString tip = chart.hoverText();
        for (const char* item : {"Burn 3 of 5", "Impulse", "Burn time", "mass fraction", "Correction factor", "displacement",
                                 "Gravity loss", "Short-burn limit: met"})
            QVERIFY2(tip.contains(QString::fromUtf8(item)), item);
        QTest::mouseMove(chart.plot(), QPoint(5, 5));
        QTRY_VERIFY(chart.hoverText().isEmpty());
    }

    void staleDims()
    {
        ScheduleChart chart;
        chart.setSchedule(fixtures::appendixB(), fixtures::figure48Schedule(0.0), UnitSystem::SI);
        chart.resize(700, 260);
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        QCoreApplication::processEvents();
        const QImage fresh = chart.grab().toImage();
        QSignalSpy spy(&chart, &PlotBase::staleChanged);
        chart.setStale(true);
        QVERIFY(chart.isStale());
        QCOMPARE(spy.count(), 1);
        auto* effect = qobject_cast<QGraphicsOpacityEffect*>(chart.plot()->graphicsEffect());
        QVERIFY(effect);
        QVERIFY(effect->opacity() < 0.5);
        const QImage dimmed = chart.grab().toImage();
        // Dimmed toward the background: dark ink becomes light, so the mean lightness rises.
        QVERIFY(fixtures::meanLightness(dimmed) > fixtures::meanLightness(fresh) + 0.01);
        QCOMPARE(chart.burnCount(), 5); // the last valid data stays
        chart.setStale(false);
        QVERIFY(!chart.plot()->graphicsEffect());
        QCOMPARE(spy.count(), 2);
    }
};

QTEST_MAIN(TestScheduleChart)
#include "test_schedule_chart.moc"
