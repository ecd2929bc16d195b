// The loss-against-N view: wiring only. The numbers of the designs themselves are
// checked against the thesis, derivations and optimality in tests/design; here each plotted
// value must be what core's designDeparture returns for the same problem and N, the shaded
// short-burn region what core's short-burn check of Singleton's schedule says, a change of case
// must never leave the previous case's points on screen, and the banner of a schedule that
// breaks the short-burn limit must offer the design: time-open, or in required-T_s mode the
// design perigee-cli design --max-total-time T_s gives (run in-process).
#include "plot_fixtures.h"
#include "../cli/cli_harness.h"

#include "perigee/base/limits.h"
#include "perigee/design/design.h"
#include "perigee/io/session.h"
#include "perigee/model/designsweep.h"
#include "perigee/model/designwithin.h"
#include "perigee/singleton/solver.h"
#include "perigee/widgets/designchart.h"
#include "perigee/widgets/mainwindow.h"
#include "perigee/widgets/orbitview.h"
#include "perigee/widgets/plotstyle.h"

#include <qcustomplot.h>

#include <QPushButton>
#include <QTabWidget>
#include <QTableWidget>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace perigee;
using namespace perigee::model;
using namespace perigee::widgets;

namespace {

// The workbench's problem for Singleton's Appendix B case (the body radius included, as the
// workbench passes it).
EscapeProblem thesisCase() { return io::appendixBSettings().problem(); }

const double thesisC3 = fixtures::vinf5000 * fixtures::vinf5000;

std::optional<double> valueAt(const QCPGraph* g, int n)
{
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
        if (it->key == n)
            return it->value;
    return std::nullopt;
}

std::unique_ptr<MainWindow> makeWindow()
{
    MainWindow::Options options;
    options.useSettings = false;
    options.confirmDiscard = false;
    options.messageBoxes = false;
    auto w = std::make_unique<MainWindow>(options);
    w->model()->setBackgroundEnabled(false);
    w->resize(1400, 900);
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get()))
        qWarning("window not exposed");
    return w;
}

} // namespace

class TestDesignChart : public QObject {
    Q_OBJECT
private slots:
    void plottedPointsAreCoresDesigns()
    {
        DesignChart chart;
        chart.resize(1300, 480);
        chart.show();
        const EscapeProblem p = thesisCase();
        chart.setCase(p, Target::fromC3(thesisC3), 5);
        QCOMPARE(chart.sweptMinBurns(), 1);
        QCOMPARE(chart.sweptMaxBurns(), 10);
        QVERIFY(chart.waitForSweep());
        QVERIFY(chart.isCurrent());
        QCOMPARE(static_cast<int>(chart.sweep()->points().size()), 10);
        for (UnitSystem units : {UnitSystem::SI, UnitSystem::Thesis}) {
            chart.setUnits(units);
            const double speed = unitFactor(units, Quantity::Speed);
            for (int n = 1; n <= 10; ++n) {
                const DesignResult core = designDeparture(p, Target::fromC3(thesisC3), n, sweepOptions(n));
                const std::optional<double> plotted = valueAt(chart.designGraph(), n);
                QCOMPARE(plotted.has_value(), core.ok());
                if (plotted)
                    QVERIFY2(std::abs(*plotted - core.gravityLoss / speed) <= 1e-12 * *plotted, qPrintable(QString::number(n)));
                const std::pair<const QCPGraph*, std::optional<double>> baselines[] = {
                    {chart.robbinsGraph(), core.robbinsLoss}, {chart.verifyGraph(), core.verifyLoss}, {chart.tangentGraph(), core.tangentLoss}};
                for (const auto& [graph, value] : baselines) {
                    const std::optional<double> shown = valueAt(graph, n);
                    QCOMPARE(shown.has_value(), value.has_value());
                    if (shown)
                        QVERIFY(std::abs(*shown - *value / speed) <= 1e-12 * *shown);
                }
            }
            QVERIFY(chart.lossPlot()->yAxis->label().contains(QString::fromLatin1(unitName(units, Quantity::Speed))));
            QVERIFY(chart.designGraph()->name().contains(QString::fromLatin1(unitName(units, Quantity::Speed))));
            QCOMPARE(chart.burnsTable()->horizontalHeaderItem(4)->text().contains(QString::fromLatin1(unitName(units, Quantity::Speed))), true);
            QVERIFY(chart.burnsTable()->horizontalHeaderItem(6)->text().contains(QString::fromLatin1(unitName(units, Quantity::Distance))));
        }
        // The case's N is selected: its burns in the table, its steering (one curve per burn,
        // core's samples) and its flight in the orbit view.
        QCOMPARE(chart.selectedBurns(), 5);
        const DesignResult five = designDeparture(p, Target::fromC3(thesisC3), 5, sweepOptions(5));
        QCOMPARE(chart.burnsTable()->rowCount(), 5);
        for (int k = 0; k < 5; ++k)
            QCOMPARE(chart.burnsTable()->item(k, 3)->text(), QString::number(five.burns[static_cast<std::size_t>(k)].burnTime, 'f', 1));
        QCOMPARE(chart.steeringPlot()->graphCount(), 5);
        const SteeringSample& first = five.burns[2].steering.front();
        QCOMPARE(chart.steeringPlot()->graph(2)->data()->constBegin()->value, first.pitch * 180.0 / constants::pi);
        QCOMPARE(chart.orbitView()->burnArcCurves().size(), 5);
        QVERIFY(chart.orbitView()->parkingCurve());
    }

    void shortBurnRegionIsCoresCheck()
    {
        DesignChart chart;
        chart.resize(1300, 480);
        chart.show();
        const EscapeProblem p = thesisCase();
        chart.setCase(p, Target::fromC3(thesisC3), 5);
        QVERIFY(chart.waitForSweep());
        QList<int> expected;
        for (int n = 1; n <= 10; ++n) {
            const ScheduleResult s = solveForTarget(p, Target::fromC3(thesisC3), n, 0.0);
            if (s.schedule && !s.schedule->shortBurnOk)
                expected << n;
        }
        QCOMPARE(chart.shortBurnRegion(), expected);
        // One burn delivers all of Delta-V_I = sqrt(2 mu/R + C3) - sqrt(mu/R) (10953 ft/s) and
        // so lasts the rocket equation's (c/a0)(1 - exp(-Delta-V_I/c)), far over
        // Tb_max = sqrt(R^3/mu) = 837.6 s: N = 1 must be shaded. Table 3.1: N >= 4 are short.
        const double mu = p.gravitationalParameter, r = p.parkingRadius;
        const double impulse = std::sqrt(2.0 * mu / r + thesisC3) - std::sqrt(mu / r);
        const double oneBurn = p.exhaustVelocity() / p.initialAcceleration() * -std::expm1(-impulse / p.exhaustVelocity());
        QVERIFY(oneBurn > std::sqrt(r * r * r / mu));
        QVERIFY(chart.shortBurnRegion().contains(1));
        for (int n = 4; n <= 10; ++n)
            QVERIFY(!chart.shortBurnRegion().contains(n));
        // The legend explains the shading, with Tb_max in seconds.
        bool explained = false;
        for (int i = 0; i < chart.lossPlot()->legend->itemCount(); ++i)
            if (auto* item = qobject_cast<QCPPlottableLegendItem*>(chart.lossPlot()->legend->item(i)))
                explained = explained || (item->plottable()->name().contains(QStringLiteral("Tb_max = 838 s")));
        QVERIFY(explained);
    }

    void aChangeOfCaseLeavesNoStaleResult()
    {
        DesignChart chart;
        chart.resize(1300, 480);
        chart.show();
        chart.setRange(1, 6);
        const EscapeProblem a = thesisCase();
        EscapeProblem b = a;
        b.thrustToWeight = 0.4;
        chart.setCase(a, Target::fromC3(thesisC3), 2);
        QList<double> deliveredFor;
        bool changed = false;
        bool wasRunning = false;
        int before = 0;
        // The case changes as soon as A's first point lands, with five more N of A to go.
        connect(chart.sweep(), &DesignSweep::pointReady, this, [&] {
            deliveredFor << chart.sweep()->request().problem.thrustToWeight;
            if (changed)
                return;
            changed = true;
            wasRunning = chart.sweep()->isRunning();
            before = static_cast<int>(deliveredFor.size());
            chart.setCase(b, Target::fromC3(thesisC3), 2);
        });
        chart.resume(); // start now, not after the pause
        QTRY_VERIFY_WITH_TIMEOUT(changed, 30000);
        QVERIFY(wasRunning);
        QCOMPARE(before, 1);
        // Until B's sweep starts, nothing of A counts as current and A's points are dimmed.
        QVERIFY(!chart.isCurrent());
        QVERIFY(chart.currentPoint(1) == nullptr);
        QVERIFY(chart.isStale());
        QVERIFY(chart.waitForSweep());
        QVERIFY(!chart.isStale());
        for (int i = before; i < deliveredFor.size(); ++i)
            QCOMPARE(deliveredFor[i], 0.4);
        QCOMPARE(static_cast<int>(chart.sweep()->points().size()), 6);
        for (int n = 1; n <= 6; ++n) {
            const DesignResult core = designDeparture(b, Target::fromC3(thesisC3), n, sweepOptions(n));
            QCOMPARE(chart.sweep()->point(n)->design.gravityLoss, core.gravityLoss);
            const std::optional<double> plotted = valueAt(chart.designGraph(), n);
            QCOMPARE(plotted.has_value(), core.ok());
            if (plotted)
                QCOMPARE(*plotted, core.gravityLoss);
        }
    }

    void clickingAPointSelectsItsN()
    {
        DesignChart chart;
        chart.resize(1300, 480);
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        chart.setRange(1, 5);
        chart.setCase(thesisCase(), Target::fromC3(thesisC3), 5);
        QVERIFY(chart.waitForSweep());
        QCustomPlot* plot = chart.lossPlot();
        plot->replot();
        const double loss = *valueAt(chart.designGraph(), 3);
        const QPoint pixel(static_cast<int>(std::lround(plot->xAxis->coordToPixel(3))),
                           static_cast<int>(std::lround(plot->yAxis->coordToPixel(loss))));
        QSignalSpy selected(&chart, &DesignChart::burnsSelected);
        QTest::mouseClick(plot, Qt::LeftButton, {}, pixel);
        QCOMPARE(selected.count(), 1);
        QCOMPARE(chart.selectedBurns(), 3);
        QCOMPARE(chart.burnsTable()->rowCount(), 3);
        QCOMPARE(chart.orbitView()->burnArcCurves().size(), 3);
        QCOMPARE(chart.selectedBurnsBox()->value(), 3);
        QVERIFY(chart.statusText().contains(QStringLiteral("N = 3")));
    }

    void bannerOffersTheDesignForOneBurn()
    {
        auto w = makeWindow();
        WorkbenchSettings s = w->model()->settings();
        s.burns = 1;
        w->applySettings(s, -1, QStringLiteral("test"));
        QVERIFY(w->problemLabel()->isVisibleTo(w.get()));
        QVERIFY(w->problemLabel()->text().contains(QStringLiteral("short-burn")));
        QVERIFY(w->designOfferButton()->isVisibleTo(w.get()));
        QVERIFY(w->designChart()->waitForSweep());
        QCoreApplication::processEvents();
        const DesignResult core = designDeparture(s.problem(), Target::fromC3(s.target().c3()), 1, sweepOptions(1));
        QVERIFY2(core.ok(), core.reason.text().c_str());
        const QString loss = plotstyle::quantity(core.gravityLoss, s.units, Quantity::Speed, 1);
        QVERIFY2(w->designOfferButton()->text().contains(QStringLiteral("N = 1 loses ") + loss), qPrintable(w->designOfferButton()->text()));
        QVERIFY(loss.contains(QString::fromLatin1(unitName(s.units, Quantity::Speed))));
        QTest::mouseClick(w->designOfferButton(), Qt::LeftButton);
        auto* tabs = w->findChild<QTabWidget*>(QStringLiteral("plotTabs"));
        QCOMPARE(tabs->currentWidget(), static_cast<QWidget*>(w->designChart()));
        QCOMPARE(w->designChart()->selectedBurns(), 1);
        QCOMPARE(w->designChart()->burnsTable()->rowCount(), 1);
        QCOMPARE(w->designChart()->orbitView()->burnArcCurves().size(), 1);

        // A feasible schedule needs no offer.
        s.burns = 5;
        w->applySettings(s, -1, QStringLiteral("test"));
        QVERIFY(!w->designOfferButton()->isVisibleTo(w.get()));
    }

    // N = 3 at a required T_s of 5 h: Singleton's schedule fires burn 3 for 1420 s, over
    // Tb_max = 837.6 s. The time-open design takes 8.6 h; within 5 h it loses more.
    void bannerOffersADesignWithinTheRequiredTime()
    {
        const QJsonObject cli = clitest::json(clitest::run(QStringLiteral("--units thesis --format json design --vinf 5000 --burns 3 --max-total-time 5")));
        const QJsonObject cliDesign = cli[QStringLiteral("designs")].toArray().at(0).toObject();
        QCOMPARE(cliDesign[QStringLiteral("status")].toString(), QStringLiteral("ok"));
        const double cliLoss = cliDesign[QStringLiteral("gravity_loss")].toDouble() * clitest::kFoot; // m/s
        const double cliHours = cliDesign[QStringLiteral("total_time_h")].toDouble();
        QVERIFY2(cliHours <= 5.0 * (1.0 + 1e-9), qPrintable(QString::number(cliHours)));

        auto w = makeWindow();
        WorkbenchSettings s = w->model()->settings();
        s.burns = 3;
        s.mode = io::ScheduleMode::FixedTransferTime;
        s.transferTime = 5.0 * 3600.0;
        w->applySettings(s, -1, QStringLiteral("test"));
        QVERIFY(w->problemLabel()->text().contains(QStringLiteral("short-burn")));
        QVERIFY(w->designOfferButton()->isVisibleTo(w.get()));
        QVERIFY2(w->designOfferButton()->text().startsWith(QStringLiteral("Designing N = 3 to meet T_s = 5.0 h")),
                 qPrintable(w->designOfferButton()->text()));
        QVERIFY(w->designWithin()->waitForFinished(60000));
        QCoreApplication::processEvents();
        const auto& answer = w->designWithin()->answer();
        QVERIFY(answer && answer->design.ok());
        // The workbench's R is the body's radius plus the parking altitude, an ulp off the CLI's
        // preset R; SLSQP stops at a relative change of 1e-9, so the two optima agree to 1e-8.
        CLI_VERIFY_NEAR(answer->design.gravityLoss, cliLoss, 1e-8 * cliLoss);
        CLI_VERIFY_NEAR(answer->design.totalTime / 3600.0, cliHours, 1e-8 * cliHours);
        QVERIFY(answer->design.totalTime <= 5.0 * 3600.0 * (1.0 + 1e-9));
        const QString loss = plotstyle::quantity(cliLoss, s.units, Quantity::Speed, 1);
        const QString hours = plotstyle::quantity(cliHours * 3600.0, s.units, Quantity::Hours, 1);
        QCOMPARE(w->designOfferButton()->text(), QStringLiteral("Designed instead: N = 3 loses %1 in %2 (open)").arg(loss, hours));

        // Time-open: the loss-against-N sweep's design, as before.
        s.mode = io::ScheduleMode::TimeOpen;
        w->applySettings(s, -1, QStringLiteral("test"));
        QVERIFY(w->designOfferButton()->isVisibleTo(w.get()));
        QVERIFY(w->designChart()->waitForSweep());
        QCoreApplication::processEvents();
        const DesignResult open = designDeparture(s.problem(), Target::fromC3(s.target().c3()), 3, sweepOptions(3));
        QVERIFY2(open.ok(), open.reason.text().c_str());
        QCOMPARE(w->designOfferButton()->text(),
                 QStringLiteral("Designed instead: N = 3 loses %1 (open)").arg(plotstyle::quantity(open.gravityLoss, s.units, Quantity::Speed, 1)));
    }

    void tooManyBurnsAreNamed()
    {
        // The workbench offers N up to 40, design optimises up to limits::maxDesignBurns: the
        // view says so rather than designing or hanging.
        DesignChart chart;
        chart.setCase(thesisCase(), Target::fromC3(thesisC3), limits::maxDesignBurns + 6);
        QCOMPARE(chart.sweptMaxBurns(), DesignChart::defaultMaxBurns);
        QVERIFY(chart.statusText().contains(QStringLiteral("1 to %1").arg(limits::maxDesignBurns)));
    }
};

QTEST_MAIN(TestDesignChart)
#include "test_design_chart.moc"
