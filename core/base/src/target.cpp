#include "perigee/base/target.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"

#include <cmath>

namespace perigee {

Target Target::fromApogeeRadius(const EscapeProblem& problem, double apogeeRadius)
{
    problem.validate();
    requireInRange("apogee radius", apogeeRadius, problem.parkingRadius, limits::maxApogeeRadius, Quantity::Distance);
    const double a = 0.5 * (problem.parkingRadius + apogeeRadius);
    return Target(-problem.gravitationalParameter / a, apogeeRadius); // vis-viva: v^2 - 2 mu/r = -mu/a
}

std::optional<double> Target::vinf() const
{
    if (m_c3 < 0.0)
        return std::nullopt;
    return std::sqrt(m_c3);
}

double minTargetC3(const EscapeProblem& problem) { return problem.parkingC3(); }

double maxTargetC3(const EscapeProblem& problem)
{
    const double v = limits::maxVinfOverEscapeSpeed * problem.escapeSpeed();
    return v * v;
}

void validateTarget(const EscapeProblem& problem, const Target& target)
{
    requireAbove("C3", target.c3(), minTargetC3(problem), maxTargetC3(problem), Quantity::C3);
}

Target vinfTarget(const EscapeProblem& problem, double vinf)
{
    problem.validate();
    requireInRange(Symbol::Vinf, vinf, limits::minVinf, limits::maxVinfOverEscapeSpeed * problem.escapeSpeed(), Quantity::Speed);
    return Target::fromVinf(vinf);
}

std::optional<FinalOrbit> finalOrbit(const EscapeProblem& problem, const Target& target)
{
    if (!target.isBound())
        return std::nullopt;
    const double mu = problem.gravitationalParameter;
    FinalOrbit orbit;
    orbit.semiMajorAxis = -mu / target.c3();
    orbit.perigeeRadius = problem.parkingRadius;
    orbit.apogeeRadius = 2.0 * orbit.semiMajorAxis - problem.parkingRadius;
    orbit.period = 2.0 * constants::pi * std::sqrt(orbit.semiMajorAxis * orbit.semiMajorAxis * orbit.semiMajorAxis / mu);
    return orbit;
}

double c3FromTotalImpulse(const EscapeProblem& problem, double totalImpulse)
{
    const double vp = problem.parkingPerigeeSpeed() + totalImpulse;
    const double ve = problem.escapeSpeed();
    // Above escape the square of Singleton's (3.2-14) V_inf, so that C3 = V_inf^2 holds to the
    // last bit and every escape result is what Target::fromVinf asked for.
    if (vp > ve) {
        const double vinf = std::sqrt((vp - ve) * (vp + ve));
        return vinf * vinf;
    }
    return (vp - ve) * (vp + ve);
}

} // namespace perigee
