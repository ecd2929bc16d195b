// The workbench answers what the CLI answers: the model's results for a question against
// perigee-cli's JSON for the same question, run in-process (perigee::cli::runCli). Neither side's
// number is taken as truth; they must agree, in the values a user reads.
//
// The case is an NTR stage to Mars: Earth, 407 km, F/W 0.15, Isp 900 s, C3 = 10 km^2/s^2.
// - the best N for a required T_s of 48 h and 168 h (required-T_s mode) against `best`;
// - the design of N = 7, whose intermediate apogee sits on Earth's default 200 000 km cap,
//   against `design` (the workbench's sweep designs under the same default cap);
// - the best N within a total time of 24 h of the loss-against-total-time view against
//   `design --max-total-time 24 --best`;
// - the Which N table's rows for N = 7 to 9 at a required T_s of 48 h against `schedule`
//   (Singleton's time-open schedule), `design` (each N with the sweep's budget) and `best`;
// - a 400 000 km apogee target in one burn against `design --apogee-altitude`, flown to it.
// And the Mars Orbiter Mission's elliptic start (248.4 x 23 550 km, F/W = 440 N / (1337 kg g0),
// Isp 314 s) to an apogee of 192 874 km in 6 burns: the model's schedule against `schedule
// --parking-apogee` and against core's solver on the problem the CLI builds (written out here);
// its departure refused with the reason naming the workbench's control.
#include "../cli/cli_harness.h"

#include "perigee/model/departurejob.h"
#include "perigee/model/designsweep.h"
#include "perigee/model/designtradeoff.h"
#include "perigee/model/whichn.h"
#include "perigee/model/reasontext.h"
#include "perigee/model/workbenchmodel.h"

#include <QSignalSpy>
#include <QtTest>

using namespace perigee;
using namespace perigee::model;
using namespace clitest;
using io::ScheduleMode;
using io::TargetKind;
using io::WorkbenchSettings;

namespace {

const QString marsCase = QStringLiteral("--body earth --altitude 407 --fw 0.15 --isp 900 --format json ");

WorkbenchSettings marsSettings()
{
    WorkbenchSettings s = io::appendixBSettings();
    const CentralBody* earth = findBody("earth");
    s.bodyKey = earth->key;
    s.gravitationalParameter = earth->gravitationalParameter;
    s.bodyRadius = earth->radius;
    s.parkingAltitude = 407.0e3;
    s.thrustToWeight = 0.15;
    s.specificImpulse = 900.0;
    s.units = UnitSystem::SI;
    s.targetKind = TargetKind::C3;
    s.c3 = 10.0e6;
    s.vinf = std::sqrt(s.c3);
    return s;
}

// The workbench's sweep of the Mars case for N = lo to hi, as the Loss against N tab runs it.
bool designMars(DesignSweep& sweep, int lo, int hi)
{
    QSignalSpy finished(&sweep, &DesignSweep::finished);
    DesignSweepRequest request;
    request.problem = marsSettings().problem();
    request.target = marsSettings().target();
    request.minBurns = lo;
    request.maxBurns = hi;
    request.options = sweepOptions();
    sweep.start(request);
    return finished.wait(120000);
}
// The Mars Orbiter Mission's separation orbit and vehicle (docs/cli.md).
constexpr double momPerigeeAltitude = 248.4e3, momApogeeAltitude = 23550.0e3, momTargetApogee = 192874.0e3; // m
constexpr double momThrustToWeight = 440.0 / (1337.0 * 9.80665);

} // namespace

class TestWorkbenchAnswersCli : public QObject {
    Q_OBJECT
private slots:
    void bestBurnsForARequiredTime_data()
    {
        QTest::addColumn<double>("hours");
        QTest::newRow("48 h") << 48.0;
        QTest::newRow("168 h") << 168.0;
    }

    void bestBurnsForARequiredTime()
    {
        QFETCH(double, hours);
        const QJsonObject cli = json(run(marsCase + QStringLiteral("best --c3 10 --transfer-time %1").arg(hours)));
        QVERIFY(cli.contains(QStringLiteral("n_burns")));

        WorkbenchSettings s = marsSettings();
        s.mode = ScheduleMode::FixedTransferTime;
        s.transferTime = hours * 3600.0;
        WorkbenchModel model;
        model.setBackgroundEnabled(false);
        model.setSettings(s);
        const auto& best = model.results().best;
        QVERIFY(best && best->ok());
        QCOMPARE(best->burns, cli[QStringLiteral("n_burns")].toInt());
        CLI_VERIFY_SAME(best->best.schedule->gravityLoss, cli[QStringLiteral("gravity_loss")].toDouble());
    }

    void aDesignOnTheDefaultApogeeCap()
    {
        const QJsonObject cli = json(run(marsCase + QStringLiteral("design --c3 10 --burns 7")));
        const QJsonObject cliDesign = cli[QStringLiteral("designs")].toArray().at(0).toObject();
        QCOMPARE(cliDesign[QStringLiteral("status")].toString(), QStringLiteral("ok"));
        QCOMPARE(cli[QStringLiteral("max_apogee_altitude")].toDouble(), 200000.0); // km: Earth's default cap

        DesignSweep sweep;
        QVERIFY(designMars(sweep, 7, 7));
        const DesignSweepPoint* point = sweep.point(7);
        QVERIFY(point && point->design.ok());
        QVERIFY(point->design.maxApogeeAltitude);
        QCOMPARE(*point->design.maxApogeeAltitude, 200000.0e3);
        double highest = 0.0;
        for (const DesignedBurn& b : point->design.burns)
            if (b.index < 7 && b.apogeeAltitude)
                highest = std::max(highest, *b.apogeeAltitude);
        QVERIFY2(highest > 0.999 * 200000.0e3 && highest <= 200000.0e3 * (1.0 + 1e-6), qPrintable(QString::number(highest)));
        // The same optimum: SLSQP stops at 1e-9 relative change, and the two run with different
        // evaluation budgets (the sweep's and the CLI's default), so 1e-6 relative.
        CLI_VERIFY_NEAR(point->design.gravityLoss, cliDesign[QStringLiteral("gravity_loss")].toDouble(), 1e-6 * point->design.gravityLoss);
    }

    void bestDesignWithinATotalTime()
    {
        const QJsonObject cli = json(run(marsCase + QStringLiteral("design --c3 10 --burns 3-6 --max-total-time 24 --best")));
        const QJsonObject cliBest = cli[QStringLiteral("best")].toObject();
        QVERIFY(!cliBest.isEmpty());

        const WorkbenchSettings s = marsSettings();
        DesignTradeoff tradeoff;
        QSignalSpy finished(&tradeoff, &DesignTradeoff::finished);
        DesignTradeoffRequest request;
        request.problem = s.problem();
        request.target = s.target();
        request.minBurns = 3;
        request.maxBurns = 6;
        request.sweepTime = 24.0 * 3600.0;
        request.times = 2;
        request.requiredTime = 24.0 * 3600.0;
        tradeoff.start(request);
        QVERIFY(finished.wait(120000));
        QVERIFY(tradeoff.result() && tradeoff.result()->choice.best);
        const DesignBest& best = *tradeoff.result()->choice.best;
        QCOMPARE(best.burns, cliBest[QStringLiteral("n")].toInt());
        CLI_VERIFY_SAME(best.gravityLoss, cliBest[QStringLiteral("gravity_loss")].toDouble());
        CLI_VERIFY_SAME(best.totalTime / 3600.0, cliBest[QStringLiteral("total_time_h")].toDouble());
        QVERIFY(best.next);
        QCOMPARE(best.next->burnCount, cliBest[QStringLiteral("next_n")].toInt());
    }

    // An apogee target of 400 000 km altitude in one burn: the workbench stores its C3
    // (-2 mu/(R + r_a), vis-viva with the perigee at R) and its target carries the apogee radius
    // back (r_a = -2 mu/C3 - R), so the sweep's design cuts its burn off on the osculating
    // apogee, as `design --apogee-altitude 400000` does: the flown apogee is the target to 1 km
    // (an energy cut-off falls hundreds of km short at F/W 0.15, the burns raising the perigee).
    void anApogeeTargetIsFlownToItsApogee()
    {
        WorkbenchSettings s = marsSettings();
        s.targetKind = TargetKind::Apogee;
        const double apogeeRadius = s.bodyRadius + 400000.0e3;
        s.c3 = -2.0 * s.gravitationalParameter / (s.parkingRadius() + apogeeRadius);
        const Target target = s.target();
        QVERIFY(target.apogeeRadius());
        CLI_VERIFY_NEAR(*target.apogeeRadius(), apogeeRadius, 1e-9 * apogeeRadius);

        DesignSweep sweep;
        QSignalSpy finished(&sweep, &DesignSweep::finished);
        DesignSweepRequest request;
        request.problem = s.problem();
        request.target = target;
        request.minBurns = 1;
        request.maxBurns = 1;
        request.options = sweepOptions(1);
        sweep.start(request);
        QVERIFY(finished.wait(120000));
        const DesignSweepPoint* point = sweep.point(1);
        QVERIFY(point && point->error.empty());
        QVERIFY2(point->design.ok() && point->design.finalOrbit, point->design.reason.text().c_str());
        QVERIFY2(std::abs(point->design.finalOrbit->apogeeRadius - apogeeRadius) < 1.0e3,
                 qPrintable(QString::number(point->design.finalOrbit->apogeeRadius - apogeeRadius)));

        const QJsonObject cli = json(run(marsCase + QStringLiteral("design --apogee-altitude 400000 --burns 1 --max-evaluations %1")
                                                        .arg(sweepOptions(1).maxFunctionEvaluations)));
        const QJsonObject d = cli[QStringLiteral("designs")].toArray().at(0).toObject();
        CLI_VERIFY_NEAR(point->design.gravityLoss, d[QStringLiteral("gravity_loss")].toDouble(), 1e-6 * point->design.gravityLoss);
        const double cliApogee = d[QStringLiteral("final_orbit")].toObject()[QStringLiteral("apogee_altitude")].toDouble(); // km
        QVERIFY2(std::abs(cliApogee - 400000.0) < 1.0, qPrintable(QString::number(cliApogee)));
    }

    // N = 7 to 9: Singleton's apogee above Earth's 200 000 km design cap (N = 7, 8) and beyond
    // its sphere of influence (N = 9); designs on the cap, two of them not converged.
    void whichNRowsAreTheCliAnswers()
    {
        WorkbenchSettings s = marsSettings();
        s.mode = ScheduleMode::FixedTransferTime;
        s.transferTime = 48.0 * 3600.0;
        WorkbenchModel model;
        model.setBackgroundEnabled(false);
        model.setSettings(s);
        DesignSweep sweep;
        QVERIFY(designMars(sweep, 7, 9));
        const io::WhichNTable table = whichNTable(model.results(), sweep.points(), 7, 9);

        const QJsonObject best = json(run(marsCase + QStringLiteral("best --c3 10 --transfer-time 48")));
        QVERIFY(table.bestBurns);
        QCOMPARE(*table.bestBurns, best[QStringLiteral("n_burns")].toInt());
        CLI_VERIFY_SAME(table.bestLoss, best[QStringLiteral("gravity_loss")].toDouble());
        const double sphere = findBody("earth")->sphereOfInfluence - findBody("earth")->radius; // m altitude
        QCOMPARE(static_cast<int>(table.rows.size()), 3);
        for (const io::WhichNRow& row : table.rows) {
            const int n = row.burns;
            const QJsonObject schedule = json(run(marsCase + QStringLiteral("schedule --c3 10 --burns %1").arg(n)));
            QVERIFY(row.singletonLoss && row.singletonTransferTime && row.singletonApogeeAltitude);
            CLI_VERIFY_SAME(*row.singletonLoss, schedule[QStringLiteral("gravity_loss")].toDouble());
            CLI_VERIFY_SAME(*row.singletonTransferTime / 3600.0, schedule[QStringLiteral("transfer_time_h")].toDouble());
            // The highest coast apogee, 2a - R above the surface (every coast's perigee is at R).
            double apogee = 0.0;
            for (const auto& coast : schedule[QStringLiteral("coasts")].toArray())
                apogee = std::max(apogee, 2.0 * coast.toObject()[QStringLiteral("sma")].toDouble() * 1e3 - s.parkingRadius() - s.bodyRadius);
            CLI_VERIFY_NEAR(*row.singletonApogeeAltitude, apogee, 1e-9 * apogee);

            const QJsonObject design = json(run(marsCase + QStringLiteral("design --c3 10 --burns %1 --max-evaluations %2").arg(n).arg(1000000 * n)));
            const QJsonObject d = design[QStringLiteral("designs")].toArray().at(0).toObject();
            const double cap = design[QStringLiteral("max_apogee_altitude")].toDouble() * 1e3;
            QVERIFY(row.designStatus);
            QCOMPARE(QString::fromLatin1(statusName(*row.designStatus)), d[QStringLiteral("status")].toString());
            CLI_VERIFY_SAME(*row.designLoss, d[QStringLiteral("gravity_loss")].toDouble());
            CLI_VERIFY_SAME(*row.designTotalTime / 3600.0, d[QStringLiteral("total_time_h")].toDouble());
            QStringList active;
            for (const auto& a : d[QStringLiteral("active_constraints")].toArray())
                active << a.toString();
            QCOMPARE(row.binding, active);
            double longest = 0.0;
            for (const auto& b : d[QStringLiteral("burns")].toArray())
                longest = std::max(longest, b.toObject()[QStringLiteral("burn_time_s")].toDouble());
            CLI_VERIFY_SAME(*row.longestBurn, longest);

            const unsigned singletonFlag = apogee > sphere ? io::SingletonApogeeBeyondSphere : apogee > cap ? io::SingletonApogeeOverCap : 0u;
            QCOMPARE(row.flags & (io::SingletonApogeeBeyondSphere | io::SingletonApogeeOverCap), singletonFlag);
            QCOMPARE(row.flags & (io::DesignApogeeBeyondSphere | io::DesignApogeeOverCap), 0u); // the design keeps its cap
            QVERIFY(!io::whichNNote(table, row, UnitSystem::SI).isEmpty());

            double timed = std::nan("");
            for (const auto& c : best[QStringLiteral("candidates")].toArray())
                if (c.toObject()[QStringLiteral("n")].toInt() == n && c.toObject()[QStringLiteral("status")].toString() == QLatin1String("ok"))
                    timed = c.toObject()[QStringLiteral("gravity_loss")].toDouble();
            QVERIFY(row.timedLoss);
            CLI_VERIFY_SAME(*row.timedLoss, timed);
            QCOMPARE(row.best, n == *table.bestBurns);
        }
    }

    void anEllipticStartAsTheCliStartsIt()
    {
        const QJsonObject cli = json(run(QStringLiteral("--body earth --altitude 248.4 --parking-apogee 23550 --fw %1 --isp 314 "
                                                        "--format json schedule --apogee-altitude 192874 --burns 6")
                                             .arg(momThrustToWeight, 0, 'g', 17)));
        QVERIFY(cli.contains(QStringLiteral("gravity_loss")));

        // The problem perigee-cli's parseGlobals builds for those options.
        const CentralBody* earth = findBody("earth");
        EscapeProblem problem{earth->gravitationalParameter, earth->radius + momPerigeeAltitude, momThrustToWeight, 314.0};
        problem.bodyRadius = earth->radius;
        problem.sphereOfInfluence = earth->sphereOfInfluence;
        problem.defaultMaxApogeeAltitude = earth->defaultMaxApogeeAltitude;
        problem.parkingApogeeRadius = earth->radius + momApogeeAltitude;
        // The apogee target with its perigee at R: a = (R + r_a)/2, C3 = -mu/a.
        const double c3 = -2.0 * earth->gravitationalParameter / (problem.parkingRadius + earth->radius + momTargetApogee);
        const ScheduleResult core = solveForTarget(problem, Target::fromC3(c3), 6);
        QVERIFY2(core.ok(), core.reason.text().c_str());

        WorkbenchSettings s = marsSettings();
        s.parkingAltitude = momPerigeeAltitude;
        s.parkingApogeeAltitude = momApogeeAltitude;
        s.thrustToWeight = momThrustToWeight;
        s.specificImpulse = 314.0;
        s.targetKind = TargetKind::Apogee;
        s.c3 = c3;
        s.burns = 6;
        WorkbenchModel model;
        model.setBackgroundEnabled(false);
        model.setSettings(s);
        const WorkbenchResults& r = model.results();
        QVERIFY2(r.scheduleOk, qPrintable(model.problemText()));
        QVERIFY(r.problem == problem);
        QCOMPARE(r.schedule.schedule->gravityLoss, core.schedule->gravityLoss);
        CLI_VERIFY_SAME(r.schedule.schedule->gravityLoss, cli[QStringLiteral("gravity_loss")].toDouble());
        CLI_VERIFY_SAME(r.schedule.schedule->totalImpulse, cli[QStringLiteral("total_impulse")].toDouble());

        // The aimed departure is the circle's: refused, naming the control that makes it one.
        DepartureSettings departure;
        const DepartureAnswer answer = aimForSettings(r.problem, s.bodyKey, Target::fromC3(14.06e6), 3, departure);
        QVERIFY2(answer.error.empty(), answer.error.text().c_str());
        QVERIFY(!answer.aim.ok() && answer.aim.solutions.empty());
        const QString why = reasonText(answer.aim.reason, s.units);
        QVERIFY2(why.contains(QStringLiteral("Parking apogee altitude")) && !why.contains(QStringLiteral("--")), qPrintable(why));
    }
};

QTEST_GUILESS_MAIN(TestWorkbenchAnswersCli)
#include "test_workbench_answers_cli.moc"
