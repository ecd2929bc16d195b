#pragma once

#include "fuzz_input.h"

#include "perigee/base/problem.h"

#include <cstdio>
#include <string>

namespace perigee::fuzz {

// An escape problem with every field drawn by FuzzInput::number over (a little past) its
// valid range, so most inputs are valid and the rest probe validate().
inline EscapeProblem fuzzProblem(FuzzInput& in)
{
    EscapeProblem p;
    p.gravitationalParameter = in.number(limits::minGravitationalParameter, limits::maxGravitationalParameter);
    p.parkingRadius = in.number(limits::minParkingRadius, limits::maxParkingRadius);
    p.thrustToWeight = in.number(limits::minThrustToWeight, limits::maxThrustToWeight);
    p.specificImpulse = in.number(limits::minSpecificImpulse, limits::maxSpecificImpulse);
    return p;
}

// A V_inf in units of the problem's escape speed (when that is finite), from 0 to past the limit.
inline double fuzzVinf(FuzzInput& in, const EscapeProblem& p)
{
    const double ve = std::sqrt(2.0 * p.gravitationalParameter / p.parkingRadius);
    const double scale = std::isfinite(ve) && ve > 0.0 ? ve : 1.0;
    const std::uint8_t how = in.byte();
    if (how % 8 == 0)
        return 0.0;
    return scale * in.number(1e-6, 1.1 * limits::maxVinfOverEscapeSpeed, how % 2 == 0);
}

// A target energy C3 [m^2/s^2]: as fuzzVinf squared, except that when bit 0x40 of the selector
// is set, a bound target -mu/R x (1e-9 .. 1.05): past 1 it probes the refusal at the circle's energy.
inline double fuzzTargetC3(FuzzInput& in, const EscapeProblem& p)
{
    const double circle = p.gravitationalParameter / p.parkingRadius;
    const double ve = std::sqrt(2.0 * circle);
    const double scale = std::isfinite(ve) && ve > 0.0 ? ve : 1.0;
    const std::uint8_t how = in.byte();
    if (how % 8 == 0)
        return 0.0;
    if (how & 0x40)
        return -(std::isfinite(circle) ? circle : 1.0) * in.number(1e-9, 1.05, how % 2 == 0);
    const double vinf = scale * in.number(1e-6, 1.1 * limits::maxVinfOverEscapeSpeed, how % 2 == 0);
    return vinf * vinf;
}

template <typename... T>
std::string describe(const T&... values)
{
    std::string out;
    char buffer[40];
    ((std::snprintf(buffer, sizeof buffer, "%.17g ", static_cast<double>(values)), out += buffer), ...);
    return out;
}

} // namespace perigee::fuzz
