// Kepler coasts: keplerPropagate against the analytic two-body solution, and the coasts of a
// verified trajectory (observer samples) against conservation of energy and angular momentum.
#include "perigee/base/error.h"
#include "perigee/flight/dynamics.h"
#include "perigee/singleton/verify.h"
#include "thesisschedule.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>

using namespace perigee;
using Eigen::Vector3d;

class TestKeplerCoast : public QObject {
    Q_OBJECT
private slots:
    // Circular orbit: the state is a rotation at n = sqrt(mu/r^3), exactly.
    void circularIsARotation()
    {
        const double mu = 3.986004418e14;
        const double r = 7.0e6;
        const double v = std::sqrt(mu / r);
        const double n = std::sqrt(mu / (r * r * r));
        for (double dt : {10.0, 1234.5, 5.0e4, -777.0}) {
            const OrbitState s = keplerPropagate(mu, {{r, 0, 0}, {0, v, 0}}, dt);
            const Vector3d expected(r * std::cos(n * dt), r * std::sin(n * dt), 0.0);
            QVERIFY((s.position - expected).norm() < 1e-6); // m: 1e-13 of r
            QVERIFY((s.velocity - Vector3d(-v * std::sin(n * dt), v * std::cos(n * dt), 0.0)).norm() < 1e-9);
        }
    }

    // Ellipse from perigee: after half a period it is at apogee, r_a = a(1+e), speed
    // v_a = sqrt(mu/a (1-e)/(1+e)), both from the vis-viva equation; after a full period it
    // is back at perigee. At a given mean anomaly M the radius is a(1 - e cos E) with
    // E - e sin E = M, solved here by plain bisection (independent of the code's Halley).
    void ellipseAgainstAnalytic()
    {
        const double mu = 3.986004418e14;
        const double rp = 6.6e6;
        const double e = 0.35;
        const double a = rp / (1.0 - e);
        const double vp = std::sqrt(mu / a * (1.0 + e) / (1.0 - e));
        const double period = 2.0 * M_PI * std::sqrt(a * a * a / mu);
        const OrbitState p{{0, rp, 0}, {-vp, 0, 0}}; // perigee on +y, moving counter-clockwise
        const OrbitState apo = keplerPropagate(mu, p, 0.5 * period);
        QVERIFY(std::abs(apo.position.norm() - a * (1.0 + e)) < 1e-5);
        QVERIFY(std::abs(apo.velocity.norm() - std::sqrt(mu / a * (1.0 - e) / (1.0 + e))) < 1e-8);
        QVERIFY((keplerPropagate(mu, p, 3.0 * period).position - p.position).norm() < 1e-4);
        for (double fraction : {0.1, 0.37, 0.81}) {
            const double meanAnomaly = 2.0 * M_PI * fraction;
            double lo = 0.0;
            double hi = 2.0 * M_PI;
            for (int i = 0; i < 200; ++i) {
                const double mid = 0.5 * (lo + hi);
                (mid - e * std::sin(mid) < meanAnomaly ? lo : hi) = mid;
            }
            const double radius = a * (1.0 - e * std::cos(0.5 * (lo + hi)));
            QVERIFY(std::abs(keplerPropagate(mu, p, fraction * period).position.norm() - radius) < 1e-5);
        }
    }

    // A 3-D inclined orbit: energy and angular momentum after 1000 revolutions (constants of
    // the motion) to 1e-12 relative; Kepler's solution has no truncation error to accumulate.
    void conservesOverManyRevolutions()
    {
        const double mu = 1.0;
        const OrbitState s0{{1.0, 0.1, 0.2}, {-0.1, 1.1, 0.3}};
        const double e0 = 0.5 * s0.velocity.squaredNorm() - mu / s0.position.norm();
        const Vector3d h0 = s0.position.cross(s0.velocity);
        const double a = -mu / (2.0 * e0);
        const double period = 2.0 * M_PI * std::sqrt(a * a * a / mu);
        const OrbitState s = keplerPropagate(mu, s0, 1000.37 * period);
        const double e1 = 0.5 * s.velocity.squaredNorm() - mu / s.position.norm();
        QVERIFY(std::abs(e1 - e0) < 1e-12 * std::abs(e0));
        QVERIFY((s.position.cross(s.velocity) - h0).norm() < 1e-12 * h0.norm());
    }

    // The coasts of the thesis's 5-burn trajectory and its departure hyperbola, sampled
    // through the observer: every sample of one coast has the energy and angular momentum of
    // the coast's first sample, and the velocities are the time derivative of the positions
    // (|d/dt (mu r/r^3)| <= 3 mu |v|/r^3 bounds the difference formula's error; checked to
    // twice that). Coast samples are uniform in eccentric anomaly, so unequally spaced.
    void verifiedCoastsConserve()
    {
        const EscapeProblem problem = appendixBProblem();
        const Schedule schedule = truthtest::thesisFiveBurnSchedule();
        std::vector<TrajectorySample> samples;
        const VerificationResult r =
            verifySchedule(problem, schedule, {}, [&](const TrajectorySample& s) { samples.push_back(s); });
        QVERIFY(r.ok());
        const double mu = problem.gravitationalParameter;
        int coasts = 0;
        double energy = 0.0;
        Vector3d h = Vector3d::Zero();
        bool inCoast = false;
        int checked = 0;
        for (std::size_t i = 0; i < samples.size(); ++i) {
            const TrajectorySample& s = samples[i];
            if (s.thrusting) {
                inCoast = false;
                continue;
            }
            const double e = 0.5 * s.velocity.squaredNorm() - mu / s.position.norm();
            const Vector3d hs = s.position.cross(s.velocity);
            if (!inCoast) {
                inCoast = true;
                ++coasts;
                energy = e;
                h = hs;
                continue;
            }
            QVERIFY(std::abs(e - energy) < 1e-12 * std::abs(energy));
            QVERIFY((hs - h).norm() < 1e-12 * h.norm());
            if (i + 1 < samples.size() && !samples[i + 1].thrusting && !samples[i - 1].thrusting) {
                // Three-point derivative on unequal spacings h1, h2 (exact for quadratics):
                // error (h1 h2/6)|d3r/dt3| <= (h1 h2/6) 3 mu |v|/r^3.
                const double h1 = s.time - samples[i - 1].time;
                const double h2 = samples[i + 1].time - s.time;
                const Vector3d rate = (h1 * h1 * samples[i + 1].position - h2 * h2 * samples[i - 1].position -
                                       (h1 * h1 - h2 * h2) * s.position) / (h1 * h2 * (h1 + h2));
                const double bound = h1 * h2 / 6.0 * 3.0 * mu * s.velocity.norm() / std::pow(s.position.norm(), 3);
                QVERIFY((rate - s.velocity).norm() < 2.0 * bound + 1e-9 * s.velocity.norm());
            }
            ++checked;
        }
        QCOMPARE(coasts, schedule.burnCount()); // N - 1 coasts and the departure
        QVERIFY(energy > 0.0);                  // the last one is the hyperbola
        QVERIFY(std::abs(std::sqrt(2.0 * energy) - schedule.vinf) < 1e-6);
        QVERIFY(checked > 100);
    }

    void rejectsNonElliptic()
    {
        QVERIFY_THROWS_EXCEPTION(perigee::Error, keplerPropagate(1.0, {{1, 0, 0}, {0, 1.5, 0}}, 1.0));
        QVERIFY_THROWS_EXCEPTION(perigee::Error, keplerPropagate(-1.0, {{1, 0, 0}, {0, 1, 0}}, 1.0));
    }
};

QTEST_APPLESS_MAIN(TestKeplerCoast)
#include "test_kepler_coast.moc"
