// The departure panel headless: it aims on its worker thread once it has a
// vehicle, at the workbench's target on its N (a new target or N is a new aim; a bound target
// is refused with the reason, aiming nothing), shows both branches and the target on the sky map, puts the RAAN and ignition
// point in its status line, follows a slider change with a new aim, and reports an
// unreachable DLA with the least inclination, and flies the design engine's burns when its
// schedule selector says so. What it shows is checked against aimDeparture called directly
// with the same request.
#include "departure_cases.h"

#include "perigee/widgets/departurepanel.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QtTest>

using namespace perigee;
using namespace perigee::widgets;
using namespace departure_cases;

class TestDeparturePanel : public QObject {
    Q_OBJECT
private slots:
    void aimsOnTheWorkerAndShowsIt()
    {
        DeparturePanel panel;
        panel.resize(1100, 600);
        QSignalSpy results(&panel, &DeparturePanel::resultsChanged);
        const EscapeProblem p = earth407(0.2, 900.0);
        io::WorkbenchSettings w;
        w.bodyKey = "earth";
        w.units = UnitSystem::SI;
        w.targetKind = io::TargetKind::C3;
        w.c3 = 14.06e6;
        w.burns = 3;
        panel.setWorkbench(p, w);
        QVERIFY(results.wait(20000));
        QVERIFY(panel.hasResult());
        const DepartureAim& shown = panel.aim();
        QVERIFY(shown.ok());
        const DepartureSettings s = panel.settings();
        const DepartureAim direct = aimDeparture(p, w.burns, {Target::fromC3(w.c3), s.rightAscension, s.declination}, s.inclination, withJ2());
        QCOMPARE(shown.solutions.size(), direct.solutions.size());
        for (std::size_t k = 0; k < direct.solutions.size(); ++k)
            QVERIFY(std::abs(shown.solutions[k].orientation.raan - direct.solutions[k].orientation.raan) < 1e-12);
        const QString status = panel.statusText();
        QVERIFY2(status.contains(QStringLiteral("ascending: RAAN")) && status.contains(QStringLiteral("descending: RAAN")),
                 qPrintable(status));
        QVERIFY(status.contains(QStringLiteral("miss if J2 ignored")));
        QVERIFY(panel.findChild<QLabel*>(QStringLiteral("departureTarget"))->text().contains(QStringLiteral("C3 = 14.06")));
        // Each branch's loss, Δv and burn table are core's; the cheaper branch is named with
        // its saving, both from the direct aim.
        const QString branches = panel.branchesText();
        QVERIFY(direct.solutions.size() == 2 && direct.solutions[0].ok() && direct.solutions[1].ok());
        for (const AimedDeparture& d : direct.solutions) {
            double dv = 0.0;
            for (const DepartureBurn& b : d.flight.burns) {
                dv += b.impulse;
                QVERIFY2(branches.contains(QString::number(b.burnTime, 'f', 1)), qPrintable(branches));
                QVERIFY2(branches.contains(QString::number(b.inclination / degree, 'f', 3)), qPrintable(branches));
            }
            QVERIFY2(branches.contains(QStringLiteral("<b>%1</b>: gravity loss %2 m/s, Δv %3 m/s")
                                           .arg(QString::fromLatin1(departureBranchName(d.branch)))
                                           .arg(d.flight.integratedLoss, 0, 'f', 2)
                                           .arg(dv, 0, 'f', 2)),
                     qPrintable(branches));
        }
        const auto& [a, b] = std::pair(direct.solutions[0].flight.integratedLoss, direct.solutions[1].flight.integratedLoss);
        const QString cheaper = QString::fromLatin1(departureBranchName(direct.solutions[a <= b ? 0 : 1].branch));
        QVERIFY2(branches.contains(QStringLiteral("The %1 branch costs less: %2 m/s less").arg(cheaper).arg(std::abs(a - b), 0, 'f', 2)),
                 qPrintable(branches));
        // Per branch: plane, achieved, no-J2 miss, apse lines; and the target.
        QCOMPARE(panel.plot()->graphCount(), 9);
        QCOMPARE(panel.zoomPlot()->graphCount(), 5); // achieved and no-J2 per branch, the target

        // A slider change is a new aim, with the new inclination.
        auto* slider = panel.findChild<QSlider*>(QStringLiteral("departureInclinationSlider"));
        QVERIFY(slider);
        slider->setValue(516);
        QVERIFY(results.wait(20000));
        QCOMPARE(panel.settings().inclination, 51.6 * degree);
        QVERIFY(panel.aim().ok());
        const DepartureAim at516 = aimDeparture(p, w.burns, {Target::fromC3(w.c3), s.rightAscension, s.declination}, 51.6 * degree, withJ2());
        QVERIFY(std::abs(panel.aim().solutions.front().orientation.raan - at516.solutions.front().orientation.raan) < 1e-12);

        // DLA beyond the plane's reach: the status says so, with the least inclination.
        DepartureSettings far = panel.settings();
        far.declination = 60.0 * degree;
        panel.setSettings(far);
        QVERIFY(results.wait(20000));
        QVERIFY(panel.aim().status == Status::OutOfRange);
        QVERIFY2(panel.statusText().contains(QStringLiteral("Least inclination: 60.000")), qPrintable(panel.statusText()));
        QCOMPARE(panel.plot()->graphCount(), 1); // the target alone

        // The schedule selector: the design engine's burns, aimed as aimDeparture aims them.
        far.declination = s.declination;
        panel.setSettings(far);
        QVERIFY(results.wait(20000));
        auto* schedule = panel.findChild<QComboBox*>(QStringLiteral("departureSchedule"));
        QVERIFY(schedule);
        QCOMPARE(schedule->currentText(), QStringLiteral("Singleton (short burns)"));
        schedule->setCurrentIndex(schedule->findData(static_cast<int>(DepartureSchedule::Design)));
        QVERIFY(results.wait(20000));
        QVERIFY(panel.settings().schedule == DepartureSchedule::Design);
        QVERIFY(panel.aim().ok() && panel.aim().scheduleKind == DepartureSchedule::Design);
        DepartureOptions designOptions = withJ2();
        designOptions.schedule = DepartureSchedule::Design;
        const DepartureAim designed =
            aimDeparture(p, w.burns, {Target::fromC3(w.c3), s.rightAscension, s.declination}, 51.6 * degree, designOptions);
        QVERIFY(std::abs(panel.aim().solutions.front().orientation.raan - designed.solutions.front().orientation.raan) < 1e-12);
        QVERIFY2(panel.statusText().contains(QStringLiteral("design engine")), qPrintable(panel.statusText()));
        QCOMPARE(panel.plot()->graphCount(), 9);
    }

    // The workbench's target and N are the departure's: a new C3, a new N, each a new aim equal
    // to aimDeparture's for them; a bound target aims nothing and says why.
    void followsTheWorkbenchTarget()
    {
        DeparturePanel panel;
        QSignalSpy results(&panel, &DeparturePanel::resultsChanged);
        const EscapeProblem p = earth407(0.2, 900.0);
        io::WorkbenchSettings w;
        w.bodyKey = "earth";
        w.targetKind = io::TargetKind::C3;
        w.c3 = 20.0e6;
        w.burns = 4;
        panel.setWorkbench(p, w);
        QVERIFY(results.wait(20000));
        const DepartureSettings s = panel.settings();
        const AsymptoteTarget aimed{Target::fromC3(w.c3), s.rightAscension, s.declination};
        const DepartureAim direct = aimDeparture(p, 4, aimed, s.inclination, withJ2());
        QVERIFY(panel.aim().ok() && direct.ok());
        QCOMPARE(panel.aim().solutions.front().flight.burns.size(), std::size_t{4});
        QVERIFY(std::abs(panel.aim().solutions.front().flight.integratedLoss - direct.solutions.front().flight.integratedLoss) < 1e-9);

        w.c3 = -1.0e6;
        panel.setWorkbench(p, w);
        QVERIFY(panel.refusesBoundTarget() && !panel.hasResult() && !panel.answer() && !panel.isBusy());
        const QString why = panel.statusText();
        QVERIFY2(why.contains(QStringLiteral("needs an escape (C3 > 0)")) && why.contains(QStringLiteral("Target control")),
                 qPrintable(why));
        QCOMPARE(panel.plot()->graphCount(), 1); // the target alone
    }
};

QTEST_MAIN(TestDeparturePanel)
#include "test_departure_panel.moc"
