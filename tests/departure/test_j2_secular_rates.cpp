// The zonal field against first-order secular theory (Vallado, Fundamentals of Astrodynamics,
// 4th ed., eqs. 9-41 and 9-42; Brouwer 1959):
//   Omega-dot = -(3/2) n J2 (Re/p)^2 cos i,   omega-dot = (3/4) n J2 (Re/p)^2 (5 cos^2 i - 1).
// Each rate is measured on the integrated coast at the same orbital phase every revolution
// (the ascending node for Omega, the perigee passage for omega), which cancels the
// short-period terms; what remains differs from the secular rate by O(J2) relative (mean vs
// osculating elements), 1e-3, well inside the 1 % asked. Also: the acceleration is minus
// the gradient of the potential (central differences).
#include "departure_cases.h"

#include "perigee/base/error.h"
#include "perigee/flight/dynamics.h"

#include <Eigen/Geometry>
#include <QtTest>
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <functional>
#include <vector>

using namespace perigee;
using namespace departure_cases;
using Eigen::Vector3d;
namespace odeint = boost::numeric::odeint;

namespace {

struct Crossing {
    double time;
    CoastState state;
};

// Integrates the coast (SI, J2 field) and returns every time the function g of the state
// crosses zero from - to +, located with TOMS 748 on the dense output.
std::vector<Crossing> crossings(const ZonalField& field, const CoastState& x0, double duration,
                                const std::function<double(const CoastState&)>& g)
{
    const ZonalCoast rhs{field};
    auto stepper = odeint::make_dense_output(1e-12, 1e-12, odeint::runge_kutta_dopri5<CoastState>());
    // Absolute tolerance in SI metres would be meaningless; integrate in km and km/s instead.
    stepper.initialize(x0, 0.0, 1.0);
    std::vector<Crossing> out;
    double previous = g(x0);
    CoastState probe{};
    while (stepper.current_time() < duration) {
        const auto [t0, t1] = stepper.do_step(rhs);
        const double now = g(stepper.current_state());
        if (previous < 0.0 && now >= 0.0) {
            std::uintmax_t iterations = 100;
            auto f = [&](double t) {
                stepper.calc_state(t, probe);
                return g(probe);
            };
            const auto r = boost::math::tools::toms748_solve(f, t0, t1, previous, now,
                                                             boost::math::tools::eps_tolerance<double>(50), iterations);
            const double tc = 0.5 * (r.first + r.second);
            stepper.calc_state(tc, probe);
            out.push_back({tc, probe});
        }
        previous = now;
    }
    return out;
}

Vector3d pos(const CoastState& x) { return {x[0], x[1], x[2]}; }
Vector3d vel(const CoastState& x) { return {x[3], x[4], x[5]}; }

double nodeOf(const CoastState& x)
{
    const Vector3d h = pos(x).cross(vel(x));
    return std::atan2(h.x(), -h.y());
}

// km units: mu in km^3/s^2, Re in km.
const ZonalField earthKm{earthMu * 1e-9, earthJ2, earthJ2Radius * 1e-3};

} // namespace

class TestJ2SecularRates : public QObject {
    Q_OBJECT
private slots:
    void accelerationIsMinusGradient()
    {
        const ZonalField f{earthMu, earthJ2, earthJ2Radius};
        for (const Vector3d& r : {Vector3d(7.0e6, 1.0e6, 2.0e6), Vector3d(-3.0e6, 4.0e6, -5.5e6), Vector3d(0.0, 0.0, 7.1e6)}) {
            Vector3d grad;
            const double h = 1.0; // m; truncation ~ h^2 U''' ~ 1e-12 relative
            for (int k = 0; k < 3; ++k) {
                Vector3d d = Vector3d::Zero();
                d[k] = h;
                grad[k] = (f.potential(r + d) - f.potential(r - d)) / (2.0 * h);
            }
            QVERIFY((f.acceleration(r) + grad).norm() < 1e-7 * f.acceleration(r).norm());
        }
        // J2 = 0 is the point mass exactly.
        const ZonalField pm{earthMu, 0.0, 0.0};
        const Vector3d r(7.0e6, 1.0e6, 2.0e6);
        QVERIFY((pm.acceleration(r) + earthMu * r / std::pow(r.norm(), 3)).norm() < 1e-15 * pm.acceleration(r).norm());
    }

    // The node on the 407 km, 28.5 deg parking circle over a day, measured at successive
    // ascending-node passages (z crossing - to +).
    void nodeRegressionOnParkingCircle()
    {
        const double radius = earthJ2Radius * 1e-3 + 407.0;
        const double inc = 28.5 * degree;
        const double v = std::sqrt(earthKm.gravitationalParameter / radius);
        const CoastState x0{radius, 0.0, 0.0, 0.0, v * std::cos(inc), v * std::sin(inc)}; // at the node
        const auto nodes = crossings(earthKm, x0, 86400.0, [](const CoastState& x) { return x[2]; });
        QVERIFY(nodes.size() >= 14);
        const Crossing& lastNode = nodes.back();
        const double measured = (nodeOf(lastNode.state) - nodeOf(x0)) / lastNode.time;
        const double n = std::sqrt(earthKm.gravitationalParameter / std::pow(radius, 3));
        const double q = std::pow(earthKm.referenceRadius / radius, 2); // p = a for the circle
        const double expected = -1.5 * n * earthJ2 * q * std::cos(inc);
        QVERIFY2(std::abs(measured / expected - 1.0) < 0.01, qPrintable(QString("measured %1 expected %2 rad/s").arg(measured).arg(expected)));
        QVERIFY(measured < 0.0); // prograde: the node turns backward
    }

    // The argument of perigee of a 407 x 20000 km, 28.5 deg ellipse, from the moving node to
    // the perigee position at ten successive perigee passages.
    void apsidalAdvanceOnEllipse()
    {
        const double rp = earthJ2Radius * 1e-3 + 407.0;
        const double ra = earthJ2Radius * 1e-3 + 20000.0;
        const double a = 0.5 * (rp + ra);
        const double e = (ra - rp) / (ra + rp);
        const double mu = earthKm.gravitationalParameter;
        const double inc = 28.5 * degree;
        const double vp = std::sqrt(mu / a * (1.0 + e) / (1.0 - e));
        // Perigee 40 deg past the ascending node.
        const double w = 40.0 * degree;
        const Vector3d q(0.0, std::cos(inc), std::sin(inc));
        const Vector3d r0 = rp * (std::cos(w) * Vector3d::UnitX() + std::sin(w) * q);
        const Vector3d v0 = vp * (-std::sin(w) * Vector3d::UnitX() + std::cos(w) * q);
        const CoastState x0{r0.x(), r0.y(), r0.z(), v0.x(), v0.y(), v0.z()};
        const double period = 2.0 * M_PI * std::sqrt(a * a * a / mu);
        // Starting at perigee, r.v may round to either side of 0: keep the passages after it.
        auto perigees = crossings(earthKm, x0, 10.2 * period, [](const CoastState& x) { return pos(x).dot(vel(x)); });
        std::erase_if(perigees, [&](const Crossing& c) { return c.time < 0.5 * period; });
        QCOMPARE(static_cast<int>(perigees.size()), 10);
        auto argumentOfPerigee = [](const CoastState& x) {
            const Vector3d h = pos(x).cross(vel(x)).normalized();
            const Vector3d node = Vector3d::UnitZ().cross(h).normalized();
            return std::atan2(node.cross(pos(x)).dot(h), node.dot(pos(x)));
        };
        // Least-squares slope of omega against time over the ten passages.
        double st = 0, sw = 0, stt = 0, stw = 0;
        for (const Crossing& c : perigees) {
            const double om = argumentOfPerigee(c.state);
            st += c.time;
            sw += om;
            stt += c.time * c.time;
            stw += c.time * om;
        }
        const double m = static_cast<double>(perigees.size());
        const double measured = (m * stw - st * sw) / (m * stt - st * st);
        const double n = std::sqrt(mu / (a * a * a));
        const double p = a * (1.0 - e * e);
        const double expected = 0.75 * n * earthJ2 * std::pow(earthKm.referenceRadius / p, 2) * (5.0 * std::cos(inc) * std::cos(inc) - 1.0);
        QVERIFY2(std::abs(measured / expected - 1.0) < 0.01, qPrintable(QString("measured %1 expected %2 rad/s").arg(measured).arg(expected)));
        QVERIFY(measured > 0.0); // below 63.4 deg the apse line turns forward
        // The node over the same ten revolutions, from the first passage to the last.
        const double nodeRate = (nodeOf(perigees.back().state) - nodeOf(perigees.front().state)) /
                                (perigees.back().time - perigees.front().time);
        const double expectedNode = -1.5 * n * earthJ2 * std::pow(earthKm.referenceRadius / p, 2) * std::cos(inc);
        QVERIFY(std::abs(nodeRate / expectedNode - 1.0) < 0.01);
    }

    // Energy v^2/2 + U is a constant of the (conservative, time-independent) field; over ten
    // revolutions of the ellipse the integrator keeps it to about (steps) x tolerance.
    void energyConservedByPropagateZonal()
    {
        const ZonalField f{earthMu, earthJ2, earthJ2Radius};
        const double rp = earthJ2Radius + 407.0e3;
        const double ra = earthJ2Radius + 20000.0e3;
        const double a = 0.5 * (rp + ra);
        const double e = (ra - rp) / (ra + rp);
        const double vp = std::sqrt(earthMu / a * (1.0 + e) / (1.0 - e));
        const double inc = 28.5 * degree;
        const OrbitState s0{{rp, 0.0, 0.0}, {0.0, vp * std::cos(inc), vp * std::sin(inc)}};
        const double period = 2.0 * M_PI * std::sqrt(a * a * a / earthMu);
        const OrbitState s1 = propagateZonal(f, s0, 10.0 * period, 1e-11);
        const double e0 = f.energy(s0.position, s0.velocity);
        const double e1 = f.energy(s1.position, s1.velocity);
        QVERIFY2(std::abs(e1 / e0 - 1.0) < 1e-8, qPrintable(QString::number(e1 / e0 - 1.0)));
        // ... and the z-component of the angular momentum (the field is axisymmetric).
        const double hz0 = s0.position.cross(s0.velocity).z();
        const double hz1 = s1.position.cross(s1.velocity).z();
        QVERIFY(std::abs(hz1 / hz0 - 1.0) < 1e-8);
        // While the total angular momentum direction does move (the node regresses).
        QVERIFY(std::abs(s1.position.cross(s1.velocity).normalized().x() - s0.position.cross(s0.velocity).normalized().x()) > 1e-4);
    }
};

QTEST_APPLESS_MAIN(TestJ2SecularRates)
#include "test_j2_secular_rates.moc"
