// The design's caps (DesignOptions::maxApogeeAltitude, maxTotalTime, maxBurnTime) against
// numbers from outside the code under test:
// - the test's own re-integration of the designed controls (design_support.h: adaptive
//   Dormand-Prince at 1e-13, its own right-hand side, Kepler coasts) gives the apogee after each
//   burn and the final energy: with the cap binding, the highest intermediate apogee sits on
//   the cap to within 1 km and the last burn still ends on the target C3;
// - a cap that binds can only cost loss: the capped optimum is at or above the uncapped one
//   (a subset of the feasible set), and the uncapped one breaks the cap (so the cap binds);
// - each cap is a number the test chose, so "held" is measured against it, not the code;
// - the sphere of influence, r = a (m/M)^(2/5), recomputed here for Earth;
// - the final orbit as flown: for the lunar transfer (F/W 0.11, C3 = -1.671 km^2/s^2, N = 1)
//   the reported finalOrbit equals the ellipse of the test's re-integration after the last burn
//   (the apsides h^2/(mu (1 -+ e)) of the replayed state, 1 km: the two integrators' difference
//   in the perigee, which the fixed energy passes one for one to the apogee), and its apsides sum
//   to 2a = -2 mu/C3 of the target (the last burn ends on the energy), so the finite burn's
//   perigee rise above R comes off the target ellipse's apogee; the rise is over 1000 km here.
// - an apogee target (Target::fromApogeeRadius, the same lunar ellipse) is met by the flown
//   apogee: the test's re-integration of the design's burn, and the test's own tangent-thrust
//   integration of the burn verifySchedule returns, end with their apogee on the target to
//   within 1 km (the energy cut-off above falls over 1000 km short); the loss is
//   c ln(m0/mf) - Delta-V_I with Delta-V_I the one perigee impulse at R to the target apogee,
//   and the burn's share of it is the whole (the cost-to-go to that apogee ends at 0);
// - towards impulsive thrust (F/W 0.5, 1, 2) the energy cut-off's apogee shortfall and the two
//   cut-offs' loss difference shrink about fourfold per doubling (the perigee rise goes as Tb^2).
// Earth, 407 km, F/W 0.15, Isp 900 s, C3 10 km^2/s^2, N = 3: the uncapped design's burn 2 ends
// on an apogee near 30 000 km altitude, its burns last about 700 s, its total time 11.7 h.
#include "design_support.h"

#include "perigee/base/error.h"
#include "perigee/base/limits.h"

#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

using namespace perigee;
using namespace perigee::designtest;

namespace {

constexpr double km = 1000.0;
constexpr double c3 = 10.0e6; // m^2/s^2

EscapeProblem mars() { return earth407(0.15); }

const DesignResult& uncapped()
{
    static const DesignResult r = designDeparture(mars(), Target::fromC3(c3), 3);
    return r;
}

bool active(const DesignResult& r, const std::string& name)
{
    return std::find(r.activeConstraints.begin(), r.activeConstraints.end(), name) != r.activeConstraints.end();
}

// The lunar ellipse of C3 = -1.671 km^2/s^2 with its perigee at R: r_a = 2a - R, a = -mu/C3.
double lunarApogeeRadius(const EscapeProblem& p) { return 2.0 * p.gravitationalParameter / 1.671e6 - p.parkingRadius; }

// The one tangential impulse at R that raises the circle's apogee to rA (vis-viva at R).
double impulseToApogee(const EscapeProblem& p, double rA)
{
    const double mu = p.gravitationalParameter;
    const double r = p.parkingRadius;
    return std::sqrt(2.0 * mu * rA / (r * (r + rA))) - std::sqrt(mu / r);
}

// The test's own flight of one tangent-steered burn of `duration` from the parking circle at
// (R, 0), (0, V0) (verifySchedule's start): Dormand-Prince at 1e-13; its osculating apogee
// h^2/(mu (1 - e)) and final mass fraction.
std::pair<double, double> tangentBurnApogee(const EscapeProblem& p, double duration)
{
    namespace odeint = boost::numeric::odeint;
    using S = std::array<double, 5>;
    const double mu = p.gravitationalParameter;
    const double a0 = p.initialAcceleration();
    const double c = p.exhaustVelocity();
    S x{p.parkingRadius, 0.0, 0.0, p.circularSpeed(), 1.0};
    auto rhs = [&](const S& s, S& ds, double) {
        const double r = std::hypot(s[0], s[1]);
        const double v = std::hypot(s[2], s[3]);
        const double acc = a0 / s[4];
        ds = {s[2], s[3], -mu * s[0] / (r * r * r) + acc * s[2] / v, -mu * s[1] / (r * r * r) + acc * s[3] / v, -a0 / c};
    };
    odeint::integrate_adaptive(odeint::make_controlled(1e-13, 1e-13, odeint::runge_kutta_dopri5<S>()), rhs, x, 0.0, duration,
                               duration / 200.0);
    const double r = std::hypot(x[0], x[1]);
    const double h = x[0] * x[3] - x[1] * x[2];
    const double energy = 0.5 * (x[2] * x[2] + x[3] * x[3]) - mu / r;
    const double e = std::sqrt(1.0 + 2.0 * energy * h * h / (mu * mu));
    return {h * h / (mu * (1.0 - e)), x[4]};
}

double highestIntermediateApogee(const Replay& x)
{
    double highest = 0.0;
    for (std::size_t k = 0; k + 1 < x.apogeeRadiusAfter.size(); ++k)
        highest = std::max(highest, x.apogeeRadiusAfter[k]);
    return highest;
}

} // namespace

class TestDesignCaps : public QObject {
    Q_OBJECT
private slots:
    void apogeeCapBindsOnTheFlownTrajectory()
    {
        const EscapeProblem p = mars();
        const double cap = 15000.0 * km; // altitude
        QVERIFY(uncapped().ok());
        QVERIFY(highestIntermediateApogee(replay(p, uncapped())) > p.bodyRadius + cap + 1000.0 * km);
        DesignOptions options;
        options.maxApogeeAltitude = cap;
        const DesignResult r = designDeparture(p, Target::fromC3(c3), 3, options);
        QVERIFY2(r.ok(), r.reason.text().c_str());
        QVERIFY(active(r, "max_apogee"));
        QCOMPARE(*r.maxApogeeAltitude, cap);
        const Replay x = replay(p, r);
        QVERIFY2(std::abs(highestIntermediateApogee(x) - (p.bodyRadius + cap)) < 1.0 * km,
                 qPrintable(QString("replayed apogee %1 km altitude").arg((highestIntermediateApogee(x) - p.bodyRadius) / km)));
        QVERIFY2(std::abs(2.0 * x.finalEnergy - c3) < 1e-6 * c3, qPrintable(QString("replayed C3 %1").arg(2.0 * x.finalEnergy)));
        QVERIFY(r.gravityLoss >= uncapped().gravityLoss * (1.0 - 1e-9));
        QVERIFY(r.kktResidual <= limits::maxDesignKktResidual);
    }

    void finalOrbitIsTheFlownOne()
    {
        const EscapeProblem p = earth407(0.11);
        const double lunar = -1.671e6;
        const DesignResult r = designDeparture(p, Target::fromC3(lunar), 1);
        QVERIFY2(r.ok(), r.reason.text().c_str());
        QVERIFY(r.finalOrbit);
        const Replay x = replay(p, r);
        const FinalOrbit& f = *r.finalOrbit;
        QVERIFY2(std::abs(f.perigeeRadius - x.perigeeRadiusAfter.back()) < 1.0 * km,
                 qPrintable(QString("perigee %1 km, replayed %2 km").arg(f.perigeeRadius / km).arg(x.perigeeRadiusAfter.back() / km)));
        QVERIFY2(std::abs(f.apogeeRadius - x.apogeeRadiusAfter.back()) < 1.0 * km,
                 qPrintable(QString("apogee %1 km, replayed %2 km").arg(f.apogeeRadius / km).arg(x.apogeeRadiusAfter.back() / km)));
        const double mu = p.gravitationalParameter;
        const double a = -mu / lunar;
        QVERIFY(std::abs(f.perigeeRadius + f.apogeeRadius - 2.0 * a) < 1e-9 * a);
        QVERIFY(std::abs(f.period - 2.0 * constants::pi * std::sqrt(a * a * a / mu)) < 1e-9 * f.period);
        QVERIFY(f.perigeeRadius > p.parkingRadius + 1000.0 * km);
    }

    void designMeetsAnApogeeTargetAsFlown()
    {
        const EscapeProblem p = earth407(0.11);
        const double rA = lunarApogeeRadius(p);
        const Target target = Target::fromApogeeRadius(p, rA);
        const double dvi = impulseToApogee(p, rA);

        const DesignResult r = designDeparture(p, target, 1);
        QVERIFY2(r.ok(), r.reason.text().c_str());
        const Replay x = replay(p, r);
        QVERIFY2(std::abs(x.apogeeRadiusAfter.back() - rA) < 1.0 * km,
                 qPrintable(QString("design: replayed apogee %1 km from the target").arg((x.apogeeRadiusAfter.back() - rA) / km)));
        QVERIFY(x.perigeeRadiusAfter.back() > p.parkingRadius + 1000.0 * km);
        const double c = p.exhaustVelocity();
        QVERIFY(std::abs(r.totalImpulse - dvi) < 1e-6);
        QVERIFY(std::abs(r.gravityLoss - (-c * std::log(x.finalMass) - dvi)) < 1e-6 * r.gravityLoss);
        QVERIFY2(std::abs(r.burns.front().gravityLoss - r.gravityLoss) < 1e-6,
                 qPrintable(QString("burn %1, total %2 m/s").arg(r.burns.front().gravityLoss).arg(r.gravityLoss)));
    }

    void verifyMeetsAnApogeeTargetAsFlown()
    {
        const EscapeProblem p = earth407(0.11);
        const double rA = lunarApogeeRadius(p);
        const Target target = Target::fromApogeeRadius(p, rA);
        const double dvi = impulseToApogee(p, rA);
        const double c = p.exhaustVelocity();
        PropagationOptions o;
        o.steering = SteeringLaw::Tangent;
        const VerificationResult v = verifySchedule(p, evaluateSchedule(p, std::vector<double>{dvi}), target, o);
        QVERIFY2(v.ok(), v.reason.text().c_str());
        const auto [apogee, finalMass] = tangentBurnApogee(p, v.burns.front().burnTime);
        QVERIFY2(std::abs(apogee - rA) < 1.0 * km, qPrintable(QString("verify: flown apogee %1 km from the target").arg((apogee - rA) / km)));
        QVERIFY(std::abs(v.integratedLoss - (-c * std::log(finalMass) - dvi)) < 1e-6 * v.integratedLoss);
    }

    void apogeeCutOffTendsToTheEnergyCutOff()
    {
        double previousShortfall = 0.0;
        double previousDifference = 0.0;
        for (const double fw : {0.5, 1.0, 2.0}) {
            const EscapeProblem p = earth407(fw);
            const double rA = lunarApogeeRadius(p);
            const DesignResult onApogee = designDeparture(p, Target::fromApogeeRadius(p, rA), 1);
            const DesignResult onEnergy = designDeparture(p, Target::fromC3(-1.671e6), 1);
            QVERIFY(onApogee.ok() && onEnergy.ok());
            const double shortfall = rA - replay(p, onEnergy).apogeeRadiusAfter.back();
            const double difference = onApogee.gravityLoss - onEnergy.gravityLoss;
            qInfo("F/W %.1f: the energy cut-off's apogee %.3f km short, the apogee cut-off loses %.5f m/s more", fw,
                  shortfall / km, difference);
            QVERIFY(shortfall > 0.0 && difference > 0.0);
            if (previousShortfall > 0.0) {
                QVERIFY(shortfall < previousShortfall / 3.0);
                QVERIFY(difference < previousDifference / 3.0);
            }
            previousShortfall = shortfall;
            previousDifference = difference;
        }
    }

    void timeAndBurnCapsHold()
    {
        const EscapeProblem p = mars();
        double longest = 0.0;
        for (const DesignedBurn& b : uncapped().burns)
            longest = std::max(longest, b.burnTime);
        DesignOptions options;
        options.maxBurnTime = 0.97 * longest;
        options.maxTotalTime = 0.95 * uncapped().totalTime;
        const DesignResult r = designDeparture(p, Target::fromC3(c3), 3, options);
        QVERIFY2(r.ok(), r.reason.text().c_str());
        for (const DesignedBurn& b : r.burns)
            QVERIFY2(b.burnTime <= *options.maxBurnTime * (1.0 + limits::designConstraintTolerance), qPrintable(QString::number(b.burnTime)));
        QVERIFY(r.totalTime <= *options.maxTotalTime * (1.0 + limits::designConstraintTolerance));
        QVERIFY(active(r, "max_total_time"));
        QVERIFY(r.gravityLoss >= uncapped().gravityLoss * (1.0 - 1e-9));
        const Replay x = replay(p, r);
        QVERIFY(std::abs(2.0 * x.finalEnergy - c3) < 1e-6 * c3);
    }

    void tooFewCappedBurnsAreInfeasible()
    {
        // N burns of at most T fire for N T: below the rocket equation's time for Delta-V_I,
        // (c/a0)(1 - exp(-Delta-V_I/c)), no design exists.
        const EscapeProblem p = mars();
        const double dvi = std::sqrt(2.0 * p.gravitationalParameter / p.parkingRadius + c3) - p.circularSpeed();
        const double rocketTime = p.exhaustVelocity() / p.initialAcceleration() * -std::expm1(-dvi / p.exhaustVelocity());
        DesignOptions options;
        options.maxBurnTime = 0.99 * rocketTime / 3.0;
        const DesignResult r = designDeparture(p, Target::fromC3(c3), 3, options);
        QCOMPARE(r.status, Status::Infeasible);
    }

    void earthsSphereAndDefaultCap()
    {
        // Laplace: a (m/M)^(2/5), a = 1.00000261 au, GM_sun 1.32712440041e20.
        const CentralBody* earth = findBody("earth");
        QVERIFY(earth);
        const double sphere = 1.00000261 * 1.495978707e11 * std::pow(3.986004418e14 / 1.32712440041e20, 0.4);
        QVERIFY(std::abs(earth->sphereOfInfluence - sphere) < 1.0);
        QVERIFY(std::abs(sphere - 924.6e6) < 0.5e6); // about 925 000 km
        QCOMPARE(earth->defaultMaxApogeeAltitude, 200000.0 * km);
        for (const CentralBody& b : centralBodies())
            QVERIFY2(b.defaultMaxApogeeAltitude > 0.0 && b.radius + b.defaultMaxApogeeAltitude < b.sphereOfInfluence, b.key.c_str());
    }

    void capsOutOfRangeThrow()
    {
        EscapeProblem p = mars();
        p.sphereOfInfluence = findBody("earth")->sphereOfInfluence;
        DesignOptions beyond;
        beyond.maxApogeeAltitude = p.sphereOfInfluence; // an altitude: past the sphere by R
        QVERIFY_THROWS_EXCEPTION(Error, designDeparture(p, Target::fromC3(c3), 2, beyond));
        DesignOptions both;
        both.totalTime = 20.0 * 3600.0;
        both.maxTotalTime = 30.0 * 3600.0;
        QVERIFY_THROWS_EXCEPTION(Error, designDeparture(p, Target::fromC3(c3), 2, both));
        // Without a cap the sphere of influence applies.
        const DesignResult r = designDeparture(p, Target::fromC3(c3), 1);
        QCOMPARE(*r.maxApogeeAltitude, p.sphereOfInfluence - p.bodyRadius);
    }
};

QTEST_APPLESS_MAIN(TestDesignCaps)
#include "test_design_caps.moc"
