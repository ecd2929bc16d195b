#include "perigee/astro/kepler.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/base/limits.h"

#include <Eigen/Geometry>
#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>

namespace perigee {

using Eigen::Vector3d;

namespace kepler {

double specificEnergy(double mu, const Vector3d& r, const Vector3d& v) { return 0.5 * v.squaredNorm() - mu / r.norm(); }

Osculating osculate(double mu, const Vector3d& r, const Vector3d& v)
{
    Osculating o;
    o.energy = specificEnergy(mu, r, v);
    o.angularMomentum = r.cross(v);
    o.eccentricity = v.cross(o.angularMomentum) / mu - r.normalized();
    // r_p = p/(1+e), valid for every conic.
    o.perigeeRadius = o.angularMomentum.squaredNorm() / (mu * (1.0 + o.eccentricity.norm()));
    return o;
}

std::optional<FinalOrbit> boundOrbitOf(double mu, const OrbitState& state)
{
    const Osculating o = osculate(mu, state.position, state.velocity);
    if (!(o.energy < 0.0))
        return std::nullopt;
    FinalOrbit orbit;
    orbit.semiMajorAxis = -mu / (2.0 * o.energy);
    orbit.perigeeRadius = o.perigeeRadius;
    orbit.apogeeRadius = 2.0 * orbit.semiMajorAxis - o.perigeeRadius;
    orbit.period = 2.0 * constants::pi * std::sqrt(orbit.semiMajorAxis * orbit.semiMajorAxis * orbit.semiMajorAxis / mu);
    return orbit;
}

// e sin E0 = r.v / sqrt(mu a), e cos E0 = 1 - r/a, M0 = E0 - e sin E0 in (-pi, pi].
double timeToNextPerigee(double mu, double energy, double radius, double rDotV)
{
    const double a = -mu / (2.0 * energy);
    const double n = std::sqrt(mu / (a * a * a));
    const double eSinE = rDotV / std::sqrt(mu * a);
    const double eCosE = 1.0 - radius / a;
    const double meanAnomaly = std::atan2(eSinE, eCosE) - eSinE;
    return (2.0 * constants::pi - meanAnomaly) / n;
}

EllipseGeometry ellipseOf(double mu, const OrbitState& state)
{
    EllipseGeometry g;
    g.radius0 = state.position.norm();
    g.a = -mu / (2.0 * specificEnergy(mu, state.position, state.velocity));
    g.n = std::sqrt(mu / (g.a * g.a * g.a));
    g.eSinE0 = state.position.dot(state.velocity) / std::sqrt(mu * g.a);
    g.eCosE0 = 1.0 - g.radius0 / g.a;
    return g;
}

double anomalyTime(const EllipseGeometry& g, double dE)
{
    return (dE + g.eSinE0 * (1.0 - std::cos(dE)) - g.eCosE0 * std::sin(dE)) / g.n;
}

OrbitState ellipseAt(double mu, const OrbitState& state, const EllipseGeometry& g, double dE, double dt)
{
    const double s = std::sin(dE);
    const double c = std::cos(dE);
    const double radius = g.a + (g.radius0 - g.a) * c + g.eSinE0 * g.a * s;
    const double f = 1.0 - g.a / g.radius0 * (1.0 - c);
    const double gg = dt - (dE - s) / g.n;
    const double fDot = -std::sqrt(mu * g.a) * s / (radius * g.radius0);
    const double gDot = 1.0 - g.a / radius * (1.0 - c);
    return {f * state.position + gg * state.velocity, fDot * state.position + gDot * state.velocity};
}

// Solves the difference form for dE given dt: its root lies within 2e of n dt and its
// derivative r/a is positive (Boost.Math Halley).
double anomalyChange(const EllipseGeometry& g, double dt)
{
    const double meanMotion = g.n * dt;
    auto equation = [&](double x) {
        const double s = std::sin(x);
        const double c = std::cos(x);
        return std::make_tuple(x + g.eSinE0 * (1.0 - c) - g.eCosE0 * s - meanMotion, 1.0 + g.eSinE0 * s - g.eCosE0 * c,
                               g.eSinE0 * c + g.eCosE0 * s);
    };
    const double margin = 2.0 * std::hypot(g.eSinE0, g.eCosE0) + 1e-12 * (1.0 + std::abs(meanMotion));
    std::uintmax_t iterations = 50;
    return boost::math::tools::halley_iterate(equation, meanMotion, meanMotion - margin, meanMotion + margin,
                                              std::numeric_limits<double>::digits - 4, iterations);
}

// The departure hyperbola dt after (r, v) (energy > 0, e > 1), by the hyperbolic anomaly:
// e sinh F - F = n (t - t_p), e cosh F = 1 - r/a, e sinh F = r.v / sqrt(-mu a) (a < 0).
OrbitState hyperbolaPropagate(double mu, const Vector3d& r0, const Vector3d& v0, double dt)
{
    const Osculating o = osculate(mu, r0, v0);
    const double a = -mu / (2.0 * o.energy); // negative
    const double e = o.eccentricity.norm();
    const double n = std::sqrt(mu / -(a * a * a));
    const double f0 = std::asinh(r0.dot(v0) / (std::sqrt(-mu * a) * e));
    const double target = e * std::sinh(f0) - f0 + n * dt;
    auto equation = [&](double f) {
        return std::make_tuple(e * std::sinh(f) - f - target, e * std::cosh(f) - 1.0, e * std::sinh(f));
    };
    // |F| <= asinh(|M|/(e-1)) since e sinh F - F >= (e-1) sinh F for F >= 0.
    const double bound = std::asinh(std::abs(target) / (e - 1.0)) + 1.0;
    std::uintmax_t iterations = 100;
    const double f = boost::math::tools::halley_iterate(equation, std::asinh(target / e), -bound, bound,
                                                        std::numeric_limits<double>::digits - 4, iterations);
    const Vector3d p = o.eccentricity / e;
    const Vector3d q = o.angularMomentum.normalized().cross(p);
    const double b = -a * std::sqrt(e * e - 1.0);
    const double radius = -a * (e * std::cosh(f) - 1.0);
    return {-a * (e - std::cosh(f)) * p + b * std::sinh(f) * q,
            std::sqrt(-mu * a) / radius * (-std::sinh(f) * p + std::sqrt(e * e - 1.0) * std::cosh(f) * q)};
}

} // namespace kepler

OrbitState keplerPropagate(double mu, const OrbitState& state, double dt)
{
    requirePositive("mu", mu, limits::maxFinite, Quantity::GravitationalParameter);
    if (!(kepler::specificEnergy(mu, state.position, state.velocity) < 0.0) || !std::isfinite(dt))
        throw Error("keplerPropagate: the orbit must be elliptic (specific energy < 0) and dt finite");
    const kepler::EllipseGeometry g = kepler::ellipseOf(mu, state);
    return kepler::ellipseAt(mu, state, g, kepler::anomalyChange(g, dt), dt);
}

} // namespace perigee
