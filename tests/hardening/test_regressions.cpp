// Inputs that the property tests or the fuzzers found breaking an invariant, kept exactly
// (17 significant digits) so that each bug stays fixed. Each row says where it was found.
// A row still open in its owner's code is marked QEXPECT_FAIL with the bug it shows; when the
// fix lands the row XPASSes, which fails the test as a reminder to drop the mark.

#include "invariants.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/copps/copps.h"
#include "perigee/departure/departure.h"
#include "perigee/flight/dynamics.h"
#include "perigee/singleton/optimum.h"
#include "perigee/singleton/solver.h"
#include "perigee/singleton/tradeoff.h"
#include "perigee/singleton/verify.h"

#include <QtTest>

#include <algorithm>

using namespace perigee;

Q_DECLARE_METATYPE(perigee::EscapeProblem)

class TestHardeningRegressions : public QObject {
    Q_OBJECT

private slots:
    void timeFixedSchedules_data();
    void timeFixedSchedules();
    void optimumSolutions_data();
    void optimumSolutions();
    void verifyParabolicEscape();
    void verifyShortBurnLateInTheFlight();
    void familyBeyondVinfLimit();
    void tradeoffCurveStaysOnItsBranch();
    void verifyStopsAtItsBudget();
    void verifyBudgetBinds();
    void verifyRefusesALastBurnOnTooLittleMass();
    void coppsEstimates_data();
    void coppsEstimates();
    void departTinyMuLongFlightHitsC3();
    void departUnboundParkingCircle();
};

void TestHardeningRegressions::timeFixedSchedules_data()
{
    QTest::addColumn<EscapeProblem>("problem");
    QTest::addColumn<double>("vinf");
    QTest::addColumn<int>("burns");
    QTest::addColumn<double>("transferTime");
    QTest::addColumn<QString>("openBug");
    // test_property_schedule, timeFixedSchedulesMeetTheirTransferTime case 566: returned as
    // Infeasible a lambda = 0 schedule whose last impulse is 1.345e7 m/s (Delta-V_I 1.35e7
    // instead of 74501 m/s) and whose T_s is 11885 s, not the 11315.56 s requested.
    QTest::newRow("property case 566")
        << EscapeProblem{86856577520502704.0, 2684947.0400124174, 0.013637652695656402, 549.21054568998989}
        << 746.04551302871619 << 31 << 11315.563541923866
        << QString(); // fixed: solveForTransferTime keeps the curve point that met T_s
}

void TestHardeningRegressions::timeFixedSchedules()
{
    QFETCH(EscapeProblem, problem);
    QFETCH(double, vinf);
    QFETCH(int, burns);
    QFETCH(double, transferTime);
    QFETCH(QString, openBug);
    const ScheduleResult r = solveForTransferTime(problem, Target::fromVinf(vinf), burns, transferTime);
    const std::string broken = checks::checkScheduleResult(problem, r, vinf, burns, nullptr, transferTime);
    if (!openBug.isEmpty())
        QEXPECT_FAIL("", qPrintable(openBug), Continue);
    QVERIFY2(broken.empty(), broken.c_str());
}

void TestHardeningRegressions::optimumSolutions_data()
{
    QTest::addColumn<EscapeProblem>("problem");
    QTest::addColumn<double>("vinf");
    QTest::addColumn<int>("burns");
    QTest::addColumn<double>("transferTime"); // <= 0: time-open
    // fuzz_solvers (fuzz/regressions/solvers/optimum-empty-svd), and the same crash (SIGSEGV,
    // null address) in test_property_schedule's first run: a JacobiSVD of an empty matrix in
    // solveSystem (optimum.cpp) for a case whose system has no unknowns. Fixed in optimum.cpp.
    QTest::newRow("Appendix B N=1") << appendixBProblem() << 1524.0 << 1 << 0.0;
    QTest::newRow("Appendix B N=1 time-fixed") << appendixBProblem() << 1524.0 << 1 << 72000.0;
}

void TestHardeningRegressions::optimumSolutions()
{
    QFETCH(EscapeProblem, problem);
    QFETCH(double, vinf);
    QFETCH(int, burns);
    QFETCH(double, transferTime);
    std::optional<double> t;
    if (transferTime > 0.0)
        t = transferTime;
    const OptimumReport r = solveOptimum(problem, Target::fromVinf(vinf), burns, t);
    for (const std::string& broken : {checks::checkScheduleResult(problem, r.recursion, vinf, burns),
                                      checks::checkExact(problem, r.firstOrder, vinf, burns, "first-order"),
                                      checks::checkExact(problem, r.trueOptimum, vinf, burns, "true optimum")})
        QVERIFY2(broken.empty(), broken.c_str());
}

// test_property_verify case 22: solveForTarget returns schedules for V_inf = 0 (parabolic
// escape, inside its documented range [0, 10 VE]), but verifySchedule throws perigee::Error
// "schedule.vinf = 0 m/s is out of range: it must be > 0". Expected: an integration to the
// parabolic energy, or a Status with a reason; not a precondition error on a solver's output.
// Fixed by the truth owner (verify accepts V_inf = 0).
void TestHardeningRegressions::verifyParabolicEscape()
{
    const EscapeProblem p{50923587920073896.0, 36840079.533672146, 0.48677298870179375, 1571.1680949843458};
    const ScheduleResult r = solveForTarget(p, Target::fromVinf(0.0), 3);
    QVERIFY(r.schedule);
    QString error;
    VerificationResult v;
    try {
        v = verifySchedule(p, *r.schedule);
    } catch (const Error& e) {
        error = QString::fromUtf8(e.what());
    }
    QVERIFY2(error.isEmpty(), qPrintable(error));
    if (error.isEmpty())
        QVERIFY2(checks::checkVerification(p, *r.schedule, v).empty(), checks::checkVerification(p, *r.schedule, v).c_str());
}

// A short last burn late in a long flight. After a first burn to 0.4142 V0, just under escape
// ((sqrt 2 - 1) V0 = 0.41421 V0), the orbit's energy is about -2e-5 mu/R: a = R/(4e-5) and the
// period 2 pi (a^3/mu)^0.5 is some 2.5e7 parking-orbit radians of time, while the last burn,
// 3e-5 V0 at F/W 100, lasts about 3e-7 of them: below 1e-14 of the time it starts at. Integrated
// in the flight's absolute time, the burn's end was resolved only to ulp(2.5e7) = 3.7e-9, a
// percent of the burn, and the C3 it reached missed the target. Each burn is integrated in its
// own time from ignition, so its end is resolved to the burn's own precision: the final C3 must
// equal the schedule's C3 = (V0 + sum of impulses)^2 - 2 mu/R to the invariants' 1e-6.
void TestHardeningRegressions::verifyShortBurnLateInTheFlight()
{
    const EscapeProblem p{3.986004418e14, 6778137.0, 100.0, 450.0};
    const double v0 = std::sqrt(p.gravitationalParameter / p.parkingRadius);
    const std::vector<double> impulses{0.4142 * v0, 3e-5 * v0};
    const Schedule s = evaluateSchedule(p, impulses, 0.0);
    const double vp = v0 + impulses[0] + impulses[1];
    const double c3 = vp * vp - 2.0 * p.gravitationalParameter / p.parkingRadius;
    QVERIFY(c3 > 0.0);
    QCOMPARE_LE(std::abs(s.c3 - c3), 1e-9 * v0 * v0);
    const VerificationResult v = verifySchedule(p, s);
    QCOMPARE(v.status, Status::Ok);
    QCOMPARE_LE(std::abs(v.finalC3 - c3), 1e-6 * c3);
    QVERIFY2(checks::checkVerification(p, s, v).empty(), checks::checkVerification(p, s, v).c_str());
}

// fuzz_solvers, fuzz/regressions/solvers/familyrange-minvinf-gt-maxvinf: familyRange returned
// minVinf = 68368 m/s > maxVinf = 44106 m/s (the V_inf limit 10 VE, to which it capped the max).
// The lambda > 0 term alone bounds the second impulse from below: with F/m_1 >= F/m0 and
// dT/dx increasing, (3.2-19) gives d_2^2 >= (lambda/3) (F/m0)^2 dT/dx(0), and Kepler's third law
// at the circle gives dT/dv = 6 pi V0 R^2.5 / mu^1.5. Every 2-burn schedule of this lambda leaves
// faster than vis-viva at V0 + d_2 allows, above the limit: the family exists for no V_inf asked.
void TestHardeningRegressions::familyBeyondVinfLimit()
{
    const EscapeProblem p{390138051956764.12, 40109782.96631451, 0.10000000000000001, 18.215968663777151};
    const double lambda = 171608926.26270652;
    const double mu = p.gravitationalParameter, r = p.parkingRadius;
    const double v0 = std::sqrt(mu / r), ve = std::sqrt(2.0 * mu / r);
    const double a0 = p.thrustToWeight * 9.80665;
    const double periodSlope = 6.0 * M_PI * v0 * std::pow(r, 2.5) / std::pow(mu, 1.5);
    const double secondImpulseFloor = std::sqrt(lambda / 3.0 * a0 * a0 * periodSlope);
    const double vinfFloor = std::sqrt(std::pow(v0 + secondImpulseFloor, 2) - ve * ve);
    const double vinfLimit = 10.0 * ve;
    QVERIFY(vinfFloor > vinfLimit); // the premise: no 2-burn schedule reaches an accepted V_inf

    const FamilyRange range = familyRange(p, 2, lambda);
    QVERIFY(!range.exists);
    QVERIFY(range.beyondVinfLimit);
    QVERIFY(range.minVinf <= range.maxVinf);
    QVERIFY2(range.minVinf >= vinfFloor * (1.0 - 1e-12), qPrintable(QString::number(range.minVinf)));
    QVERIFY(!range.minVinfShortBurn && !range.maxVinfShortBurn);
    const std::string text = describeVinfRange(range).text();
    QVERIFY2(text.find("above the V_inf input limit") != std::string::npos, text.c_str());

    const ScheduleResult s = solveForTarget(p, Target::fromVinf(0.5 * vinfLimit), 2, lambda);
    QVERIFY2(s.status == Status::OutOfRange, s.reason.text().c_str());
    QVERIFY(!s.schedule);
    QVERIFY2(s.reason.text().find("above the V_inf input limit") != std::string::npos, s.reason.text().c_str());
}

// fuzz_solvers, fuzz/regressions/solvers/tradeoff-branch-jump: with c = 188 m/s the mass ratio
// reaches e^17 by burn 32, so lambda ~ -2e-4 m matters while the first-perigee lambda scale is
// 6 km. Near the end of the curve x_N(lambda) = Delta-V_I has three roots at one d_1 (for
// lambda < 0 the excess is not monotone: dT/dx grows with x_k; the curve is an S in d_1). The
// warm start stepped 0.06 m, past all three, and points hopped between branches: T_s 205 645 s,
// then 533 603 s, then 205 739 s. The thesis's curves (Figures 4.7, 4.9) have T_s increasing
// along each N-curve; so must this one, over all its points, up to 2 x the time-open T_s.
void TestHardeningRegressions::tradeoffCurveStaysOnItsBranch()
{
    const EscapeProblem p{398600441799999.94, 6778100.0, 2.7322800310752551, 19.156039216645674};
    const double vinf = 587.90084018009691;
    const TradeoffFamily f = traceTradeoff(p, Target::fromVinf(vinf), 32, 32, 23003);
    QCOMPARE(f.curves.size(), std::size_t(1));
    const TradeoffCurve& c = f.curves.front();
    QVERIFY(c.points.size() > 20000);
    for (std::size_t i = 1; i < c.points.size(); ++i) {
        QVERIFY2(c.points[i].transferTime > c.points[i - 1].transferTime,
                 qPrintable(QStringLiteral("point %1: T_s %2 s after %3 s").arg(i).arg(c.points[i].transferTime, 0, 'f', 0)
                                .arg(c.points[i - 1].transferTime, 0, 'f', 0)));
        QVERIFY(c.points[i].firstImpulse > c.points[i - 1].firstImpulse);
    }
    // The curve ends where T_s is twice the time-open T_s (traceTradeoff's contract).
    const ScheduleResult open = solveForTarget(p, Target::fromVinf(vinf), 32);
    QVERIFY(open.schedule);
    QVERIFY2(c.points.back().transferTime <= 2.0 * open.schedule->transferTime * 1.001,
             qPrintable(QStringLiteral("last T_s %1 s, time-open %2 s").arg(c.points.back().transferTime).arg(open.schedule->transferTime)));
}

// fuzz_verify, fuzz/regressions/verify/verify-timeout-61s: verifySchedule ran for over 60 s.
// Burn 1 (11029 m/s at F/W = 5.5e-4, c = 7845 m/s) lasts (c/a0)(1 - exp(-dV/c)) = 1.09e6 s,
// about 73 000 revolutions of the 15 s parking orbit: past any sensible step count. It must
// end NotConverged, with a reason naming the budget, within one step of the budget.
void TestHardeningRegressions::verifyStopsAtItsBudget()
{
    const EscapeProblem p{398587932628992.06, 131072.0, 0.00055268855167418525, 800.0};
    const double v0 = std::sqrt(p.gravitationalParameter / p.parkingRadius);
    const Schedule schedule = evaluateSchedule(p, std::vector<double>{0.2 * v0, 0.15 * v0, 0.1 * v0}, 0.0);
    const double c = 800.0 * 9.80665, a0 = p.thrustToWeight * 9.80665;
    const double burnTime = c / a0 * -std::expm1(-schedule.burns[0].impulse / c);
    const double period = 2.0 * M_PI * std::sqrt(std::pow(p.parkingRadius, 3) / p.gravitationalParameter);
    QVERIFY(burnTime / period > 5e4); // the premise: tens of thousands of revolutions in one burn

    PropagationOptions options;
    options.samplesPerBurn = 10;
    const VerificationResult v = verifySchedule(p, schedule, options, [](const TrajectorySample&) {});
    QVERIFY2(v.status == Status::NotConverged, v.reason.text().c_str());
    // It names the budget as a setting, which each edge spells its own way (the CLI: --max-evaluations).
    const auto& parts = v.reason.parts();
    QVERIFY2(std::find(parts.begin(), parts.end(), Reason::Part(Setting::MaxEvaluations)) != parts.end(), v.reason.text().c_str());
    // Dormand-Prince 5(4) with FSAL costs 6 evaluations a step (7 on a rejected first try).
    QVERIFY(v.functionEvaluations > options.maxFunctionEvaluations);
    QVERIFY(v.functionEvaluations <= options.maxFunctionEvaluations + 7);
}

// fuzz_verify, fuzz/regressions/verify/verify-last-burn-on-1e-58-of-the-mass: Isp 1.06 s and
// impulses of 1171, 195 and 0.14 m/s. The rocket equation puts burn 3's start at
// exp(-(1171.1 + 195.2) / (1.0575 g0)) = 6e-58 of m0, where the thrust acceleration overflows
// and the samples were non-finite. It is refused as infeasible, nothing flown.
void TestHardeningRegressions::verifyRefusesALastBurnOnTooLittleMass()
{
    const EscapeProblem p{398587932628992.06, 6539086.5407999996, 0.099999999860783104, 1.0574664429557654};
    const std::vector<double> impulses{1171.1021805758514, 195.19575514532639, 0.14213775655214061};
    const double startOfLast = std::exp(-(impulses[0] + impulses[1]) / (p.specificImpulse * 9.80665));
    QVERIFY(startOfLast < 1e-50); // the premise
    const Schedule schedule = evaluateSchedule(p, impulses, 0.0);
    long samples = 0;
    const VerificationResult v = verifySchedule(p, schedule, PropagationOptions{}, [&](const TrajectorySample&) { ++samples; });
    QCOMPARE(v.status, Status::Infeasible);
    QCOMPARE(samples, 0L);
    const auto& parts = v.reason.parts();
    QVERIFY2(std::find(parts.begin(), parts.end(), Reason::Part(Setting::SpecificImpulse)) != parts.end(), v.reason.text().c_str());
}

// The budget binds on an ordinary schedule too: a budget of half what the full Appendix B run
// used must stop it, NotConverged, within one Dormand-Prince step (7 evaluations) of the budget.
void TestHardeningRegressions::verifyBudgetBinds()
{
    const EscapeProblem p = appendixBProblem();
    const ScheduleResult r = solveForTarget(p, Target::fromVinf(5000.0 * constants::foot), 5); // Appendix B: 5000 ft/s, 5 burns
    QVERIFY(r.schedule);
    const VerificationResult full = verifySchedule(p, *r.schedule);
    QVERIFY(full.ok());
    qInfo("Appendix B verify: %ld evaluations", full.functionEvaluations);
    PropagationOptions tight;
    tight.maxFunctionEvaluations = std::max(100L, full.functionEvaluations / 2);
    QVERIFY(tight.maxFunctionEvaluations < full.functionEvaluations);
    const VerificationResult cut = verifySchedule(p, *r.schedule, tight);
    QVERIFY2(cut.status == Status::NotConverged, cut.reason.text().c_str());
    QVERIFY(cut.functionEvaluations <= tight.maxFunctionEvaluations + 7);
    PropagationOptions bad;
    bad.maxFunctionEvaluations = 10; // below the range 1e2 .. 1e10
    QVERIFY_THROWS_EXCEPTION(Error, verifySchedule(p, *r.schedule, bad));
}

void TestHardeningRegressions::coppsEstimates_data()
{
    QTest::addColumn<double>("vgz");
    QTest::addColumn<double>("by");
    QTest::addColumn<double>("tau");
    QTest::addColumn<double>("accel");
    QTest::addColumn<QString>("openBug");
    // fuzz_verify (fuzz/regressions/verify/copps-tiny-tau): tau = DBL_MIN passes validate(), then
    // (K' - 1/tau)^2 overflows in estimateFromScalars (copps.cpp) and lambda_2 = -inf comes
    // back in a result. Expected: finite outputs, and "no burn" (the propellant is gone at once).
    QTest::newRow("tau = DBL_MIN") << 4375.0 << 0.0 << 2.2250738585072014e-308 << 1.0000002384186499
                                   << QString() /* fixed in 953f740: validate() bounds every input */;
    // fuzz_verify (fuzz/regressions/verify/copps-huge-b): |b| = 4e169 m/s^2 passes validate() (finite),
    // then |b x V_g|^2 overflows to inf in coefficients() and K'' = inf comes back.
    QTest::newRow("|b| = 4e169") << 900.00000049366668 << 3.9572873761675175e+169 << 9.9999999947697251
                                 << 0.00010000000046918996 << QString() /* fixed in 953f740: validate() bounds every input */;
    // fuzz_verify (fuzz/regressions/verify/copps-denormal-thrust): a_T = 6.8e-312 (denormal) passes
    // validate(), then rho = v_g/a_T = inf. (The meter and tau = DBL_MAX: same class.)
    QTest::newRow("a_T denormal") << 5000.0 << 0.0 << 1.7976931348623157e+308 << 6.7890602837195181e-312
                                  << QString() /* fixed in 953f740: validate() bounds every input */;
}

void TestHardeningRegressions::coppsEstimates()
{
    QFETCH(double, vgz);
    QFETCH(double, by);
    QFETCH(double, tau);
    QFETCH(double, accel);
    QFETCH(QString, openBug);
    CoppsInput in;
    in.velocityToBeGained = Eigen::Vector3d(0.0, -0.0, vgz);
    in.bVector = Eigen::Vector3d(0.0, by, 0.0);
    in.massTimeConstant = tau;
    in.thrustAcceleration = accel;
    std::string broken;
    try {
        broken = checks::checkCopps(in, estimateTimeToGo(in));
    } catch (const Error&) {
        // Refusing tau as out of range is a valid answer too.
    }
    if (!openBug.isEmpty())
        QEXPECT_FAIL("", qPrintable(openBug), Continue);
    QVERIFY2(broken.empty(), broken.c_str());
}

// Fuzz finding depart-c3-miss-tiny-mu (fuzz/regressions/depart): a body of mu = 1.3e6
// m^3/s^2 with Earth's J2, F/W 0.2, so the thrust is 7e7 times the parking orbit's gravity
// and the flight lasts 50 years (t ~ 100 units of sqrt(R^3/mu)). Timed on the flight's
// absolute clock, whose rounding there is 1.4e-14 units, the energy event moved by
// a0 v dt ~ 1.5e-6 of an energy target of 0.17 mu/R: a miss of 9e-6 relative. Each solution
// must reach the target C3 to limits::departureC3Tolerance (the target is the check) on
// the state it returns, or say why not; both schedules.
void TestHardeningRegressions::departTinyMuLongFlightHitsC3()
{
    const EscapeProblem p{1303314.5474438195, 6785137.0, 0.2, 450.0};
    DepartureOptions o;
    o.j2 = 1.08262668e-3; // Earth's, the harness's draw
    o.j2ReferenceRadius = 6378141.0;
    o.steering = SteeringLaw::Inertial;
    o.maxFunctionEvaluations = 100000;
    const AsymptoteTarget target{Target::fromC3(0.065394536019995925), 2.9670597283903604, 1.0471975511965976};
    for (const DepartureSchedule schedule : {DepartureSchedule::Singleton, DepartureSchedule::Design}) {
        o.schedule = schedule;
        const DepartureAim aim = aimDeparture(p, 3, target, 1.6929693744344996, o);
        QVERIFY2(aim.ok(), aim.reason.text().c_str());
        const ZonalField field{p.gravitationalParameter, o.j2, o.j2ReferenceRadius};
        for (const AimedDeparture& s : aim.solutions) {
            QVERIFY2(s.ok(), s.reason.text().c_str());
            QVERIFY(s.flight.totalTime > 40.0 * 365.25 * 86400.0);
            const double c3 = 2.0 * field.energy(s.flight.finalState.position, s.flight.finalState.velocity);
            QVERIFY2(std::abs(c3 / target.energy.c3() - 1.0) <= limits::departureC3Tolerance,
                     qPrintable(QString::number(c3 / target.energy.c3() - 1.0)));
        }
    }
}

// fuzz_depart, fuzz/regressions/depart/depart-parking-circle-unbound-huge-j2: J2 = -0.0219 at
// Re = 1e10 m over R = 2.62e7 m, so J2 (Re/R)^2 = -3182.6. In the equator P2(0) = -1/2 and
// U(R) = -(mu/R) [1 + J2 (Re/R)^2 / 2] = +1590.3 mu/R: the "parking circle" has the energy
// 0.5 + 1590.3 > 0 before any burn, above the target, and the energy event's root finder was
// handed no bracket (a Boost domain_error that escaped as a crash). Expected: no solution,
// with a reason that says the circle is not bound; no exception.
void TestHardeningRegressions::departUnboundParkingCircle()
{
    const EscapeProblem p{398600441800000.0, 26214400.0, 0.19999997662363148, 131.18287413641738};
    DepartureOptions o;
    o.j2 = -0.021870338916778587;
    o.j2ReferenceRadius = 9999999999.9791908;
    o.relativeTolerance = 3.023649985765881e-09;
    o.asymptoteRadius = 8399.5559290831279;
    o.maxFunctionEvaluations = 99380;
    const DepartureAim aim = aimDeparture(p, 1, {Target::fromC3(37.655287625587377), 0.0, 0.0}, 0.0, o);
    QVERIFY(!aim.ok());
    for (const AimedDeparture& s : aim.solutions)
        QVERIFY(!s.ok());
    QVERIFY2(QString::fromStdString(aim.reason.text()).contains(QStringLiteral("not bound")), aim.reason.text().c_str());
}

QTEST_APPLESS_MAIN(TestHardeningRegressions)
#include "test_regressions.moc"
