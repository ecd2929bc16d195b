// An elliptic parking orbit (EscapeProblem::parkingApogeeRadius): its degenerate case, the
// ellipse whose apogee is its perigee, flies and designs as the circle does (to 1e-9 of the
// orbit's scale and of the design's loss, through the elliptic code: burn 1 placed by its
// centroid on the ellipse's perigee); a short burn at
// the ellipse's perigee gives the orbit that the test's own vis-viva and Kepler's third law
// predict for the same impulse there; a design from the ellipse needs the impulse the test's
// vis-viva gives, sqrt(VE^2 + C3) - v_p. Singleton's schedule from the ellipse (V0 read as v_p,
// docs/solvers.md) has that impulse, coasts of Kepler's period at v_p + x_k, and flown from
// the ellipse's perigee it loses what Robbins predicts. The aimed departure, which turns burn
// 1's ignition point about a circle, refuses the ellipse, naming the setting.

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/base/problem.h"
#include "perigee/base/target.h"
#include "perigee/departure/departure.h"
#include "perigee/design/design.h"
#include "perigee/plan/plan.h"
#include "perigee/singleton/solver.h"
#include "perigee/singleton/verify.h"

#include <QTest>

#include <cmath>

using namespace perigee;

namespace {

constexpr double kMu = 3.986004418e14; // Earth, IERS 2010
constexpr double kEarthRadius = 6378.137e3;
constexpr double kG0 = 9.80665;

// The Mars Orbiter Mission's separation orbit, 248.4 x 23 550 km, and its vehicle (440 N,
// 1337 kg, Isp 314 s); the circle of the same perigee when apogee == 0.
EscapeProblem momProblem(double apogeeAltitude)
{
    EscapeProblem p;
    p.gravitationalParameter = kMu;
    p.bodyRadius = kEarthRadius;
    p.parkingRadius = kEarthRadius + 248.4e3;
    p.parkingApogeeRadius = apogeeAltitude > 0.0 ? kEarthRadius + apogeeAltitude : 0.0;
    p.thrustToWeight = 440.0 / (1337.0 * kG0);
    p.specificImpulse = 314.0;
    return p;
}

bool close(double a, double b, double relative) { return std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b)); }

std::vector<PlannedBurn> burns(std::initializer_list<double> times)
{
    std::vector<PlannedBurn> plan;
    for (double t : times)
        plan.push_back({false, t, 0.0, SteeringLaw::Tangent});
    return plan;
}

} // namespace

class TestEllipticParking : public QObject {
    Q_OBJECT

private slots:
    void degenerateEllipseFliesAsTheCircle()
    {
        EscapeProblem circle = momProblem(0.0);
        EscapeProblem ellipse = circle;
        ellipse.parkingApogeeRadius = ellipse.parkingRadius;
        const auto plan = burns({600.0, 700.0, 800.0});
        const FlownPlan a = flyPlan(circle, plan);
        const FlownPlan b = flyPlan(ellipse, plan);
        QVERIFY(a.ok() && b.ok());
        QCOMPARE(b.burns.size(), a.burns.size());
        // Speeds to 1e-9 of the circular speed V0: the burns' integration holds the state to its
        // relative tolerance, 1e-10, in either frame (the ellipse's start is the circle's rotated
        // back by burn 1's centroid offset), and an impulse is a difference of two perigee speeds.
        const double v0 = circle.circularSpeed();
        for (std::size_t k = 0; k < a.burns.size(); ++k) {
            const FlownBurn& x = a.burns[k];
            const FlownBurn& y = b.burns[k];
            QVERIFY2(close(x.apogeeRadius, y.apogeeRadius, 1e-9), qPrintable(QString::number(x.apogeeRadius - y.apogeeRadius)));
            QVERIFY(close(x.perigeeRadius, y.perigeeRadius, 1e-9));
            QVERIFY(close(x.period, y.period, 1e-9));
            QVERIFY(close(x.ignitionTime, y.ignitionTime, 1e-9));
            QVERIFY2(std::abs(x.impulsiveDv - y.impulsiveDv) < 1e-9 * v0, qPrintable(QString::number(x.impulsiveDv - y.impulsiveDv)));
            QVERIFY2(std::abs(x.gravityLoss - y.gravityLoss) < 1e-9 * v0, qPrintable(QString::number(x.gravityLoss - y.gravityLoss)));
        }
    }

    // A 2 s burn at the perigee of 248.4 x 23 550 km: to first order the impulse
    // dV = c ln(m0/m1) at r_p, so v_p' = v_p + dV, a' = 1/(2/r_p - v_p'^2/mu) (vis-viva),
    // r_a' = 2a' - r_p and T' = 2 pi sqrt(a'^3/mu). The finite burn's loss, of order
    // (mu/r^3) dV Tb^2/24 ~ 2e-7 m/s, moves r_a' by ~7 mm (dr_a/dv ~ 33 km per m/s here);
    // 2 m and 10 ms hold that with a margin for the integration. Two equal burns: burn 2's
    // centroid is on the next perigee, one period T' after burn 1's, and their centroid
    // offsets differ by ~1e-7 s (the mass differs by 0.1 %).
    void shortBurnAtPerigeeIsKepler()
    {
        const EscapeProblem p = momProblem(23550e3);
        const double rp = p.parkingRadius;
        const double ra = p.parkingApogeeRadius;
        const double vp = std::sqrt(2.0 * kMu * ra / (rp * (rp + ra)));
        const double c = p.specificImpulse * kG0;
        const double a0 = p.thrustToWeight * kG0;
        const double tb = 2.0;
        const double dv = -c * std::log(1.0 - a0 * tb / c);
        const double v1 = vp + dv;
        const double a1 = 1.0 / (2.0 / rp - v1 * v1 / kMu);
        const double ra1 = 2.0 * a1 - rp;
        const double period1 = 2.0 * constants::pi * std::sqrt(a1 * a1 * a1 / kMu);

        const FlownPlan flown = flyPlan(p, burns({tb, tb}));
        QVERIFY(flown.ok());
        const FlownBurn& b = flown.burns[0];
        qInfo("apogee %.3f km (Kepler %.3f km), period %.4f s (Kepler %.4f s)", b.apogeeRadius / 1e3, ra1 / 1e3, b.period, period1);
        QVERIFY2(std::abs(b.apogeeRadius - ra1) < 2.0, qPrintable(QString::number(b.apogeeRadius - ra1)));
        QVERIFY2(std::abs(b.perigeeRadius - rp) < 2.0, qPrintable(QString::number(b.perigeeRadius - rp)));
        QVERIFY2(std::abs(b.period - period1) < 0.01, qPrintable(QString::number(b.period - period1)));
        const double coast = flown.burns[1].ignitionTime - b.ignitionTime;
        QVERIFY2(std::abs(coast - period1) < 0.01, qPrintable(QString::number(coast - period1)));
    }

    // The design from the degenerate ellipse is the circle's (N = 2, time-open), and from
    // the separation orbit it needs the vis-viva impulse sqrt(VE^2 + C3) - v_p.
    void designStartsFromTheEllipse()
    {
        EscapeProblem circle = momProblem(0.0);
        EscapeProblem degenerate = circle;
        degenerate.parkingApogeeRadius = degenerate.parkingRadius;
        const Target target = Target::fromC3(-9.3e6);
        const DesignResult a = designDeparture(circle, target, 2);
        const DesignResult b = designDeparture(degenerate, target, 2);
        QCOMPARE(a.status, Status::Ok);
        QCOMPARE(b.status, Status::Ok);
        // The loss, the optimiser's objective, to 1e-9. The controls sit at the bottom of a
        // valley where the loss is quadratic in them: rounding that differs between the two
        // frames moves them by up to sqrt(1e-12) of their scale, and the times with them.
        QVERIFY2(close(a.gravityLoss, b.gravityLoss, 1e-9), qPrintable(QString::number(a.gravityLoss - b.gravityLoss)));
        QVERIFY2(close(a.totalTime, b.totalTime, 1e-6), qPrintable(QString::number(a.totalTime - b.totalTime)));
        for (std::size_t k = 0; k < a.burns.size(); ++k)
            QVERIFY2(close(a.burns[k].burnTime, b.burns[k].burnTime, 1e-6),
                     qPrintable(QString::number(a.burns[k].burnTime - b.burns[k].burnTime)));

        const EscapeProblem ellipse = momProblem(23550e3);
        const DesignResult e = designDeparture(ellipse, target, 2);
        QCOMPARE(e.status, Status::Ok);
        const double rp = ellipse.parkingRadius;
        const double ra = ellipse.parkingApogeeRadius;
        const double vp = std::sqrt(2.0 * kMu * ra / (rp * (rp + ra)));
        QVERIFY(std::abs(e.totalImpulse - (std::sqrt(2.0 * kMu / rp + target.c3()) - vp)) < 1e-9);
        // Burn 1 starts from the ellipse: the orbit after it keeps an apogee above 23 550 km.
        QVERIFY(e.burns[0].apogeeAltitude && *e.burns[0].apogeeAltitude > 23550e3);
        QVERIFY(e.gravityLoss > 0.0 && e.tangentLoss && e.gravityLoss <= *e.tangentLoss);
    }

    // N = 3 to C3 = -9.3 km^2/s^2 at F/W 0.2 (burns of about 100 s, an eighth of Tb_max):
    // Delta-V_I = sqrt(2 mu/R + C3) - v_p; coast k's period 2 pi sqrt(a^3/mu), 1/a = 2/R -
    // (v_p + x_k)^2/mu; T_s their sum. The degenerate ellipse's schedule is the circle's.
    // verifySchedule flown from the ellipse: the integrated primer-law loss within 2 % of
    // Robbins' (3.1-2), as on the circle for burns this short (docs/truth.md).
    void singletonScheduleFromTheEllipse()
    {
        EscapeProblem p = momProblem(23550e3);
        p.thrustToWeight = 0.2;
        const Target target = Target::fromC3(-9.3e6);
        const ScheduleResult solved = solveForTarget(p, target, 3);
        QVERIFY(solved.ok() && solved.schedule);
        const Schedule& s = *solved.schedule;
        const double rp = p.parkingRadius;
        const double ra = p.parkingApogeeRadius;
        const double vp = std::sqrt(2.0 * kMu * ra / (rp * (rp + ra)));
        QVERIFY(std::abs(s.totalImpulse - (std::sqrt(2.0 * kMu / rp + target.c3()) - vp)) < 1e-9);
        double x = 0.0;
        double ts = 0.0;
        for (std::size_t k = 0; k + 1 < s.burns.size(); ++k) {
            x += s.burns[k].impulse;
            const double v = vp + x;
            const double a = 1.0 / (2.0 / rp - v * v / kMu);
            const double period = 2.0 * constants::pi * std::sqrt(a * a * a / kMu);
            QVERIFY2(close(s.coasts[k].period, period, 1e-12), qPrintable(QString::number(s.coasts[k].period - period)));
            ts += period;
        }
        QVERIFY(close(s.transferTime, ts, 1e-12));

        EscapeProblem circle = p;
        circle.parkingApogeeRadius = 0.0;
        EscapeProblem degenerate = circle;
        degenerate.parkingApogeeRadius = degenerate.parkingRadius;
        const ScheduleResult a = solveForTarget(circle, target, 3);
        const ScheduleResult b = solveForTarget(degenerate, target, 3);
        QVERIFY(a.ok() && b.ok());
        QVERIFY(close(a.schedule->gravityLoss, b.schedule->gravityLoss, 1e-9));
        QVERIFY(close(a.schedule->transferTime, b.schedule->transferTime, 1e-9));

        const VerificationResult flown = verifySchedule(p, s);
        QVERIFY2(flown.ok(), flown.reason.text().c_str());
        qInfo("from the ellipse: integrated %.5f m/s, Robbins %.5f m/s", flown.integratedLoss, s.gravityLoss);
        QVERIFY2(std::abs(flown.integratedLoss - s.gravityLoss) < 0.02 * s.gravityLoss,
                 qPrintable(QString::number(flown.integratedLoss / s.gravityLoss)));
    }

    void theAimedDepartureRefusesTheEllipse()
    {
        const AsymptoteTarget target{Target::fromC3(14.06e6), 0.7, 0.35};
        const DepartureAim aim = aimDeparture(momProblem(23550e3), 3, target, 0.5);
        QCOMPARE(aim.status, Status::NoSolution);
        QVERIFY(aim.solutions.empty() && !aim.planned());
        QVERIFY2(aim.reason.text().find(settingFieldName(Setting::ParkingApogee)) != std::string::npos, aim.reason.text().c_str());
    }

    void apogeeOutOfRangeNamesTheOption()
    {
        EscapeProblem p = momProblem(23550e3);
        p.parkingApogeeRadius = p.parkingRadius - 1.0;
        QVERIFY_THROWS_EXCEPTION(Error, p.validate());
        p.sphereOfInfluence = 9.246e8;
        p.parkingApogeeRadius = p.sphereOfInfluence;
        try {
            p.validate();
            QFAIL("an apogee on the sphere of influence was accepted");
        } catch (const Error& e) {
            // The setting is a piece of the message, for each edge to name as it does.
            auto cli = [](Setting s) { return std::string(s == Setting::ParkingApogee ? "--parking-apogee" : "?"); };
            QVERIFY2(e.message().text(UnitSystem::SI, cli).find("--parking-apogee = ") == 0, e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestEllipticParking)
#include "test_elliptic_parking.moc"
