// Shared cases of the departure tests: Earth, a 407 km parking orbit, F/W 0.2, Isp 450 s.
#pragma once

#include "perigee/base/constants.h"
#include "perigee/base/problem.h"
#include "perigee/departure/departure.h"
#include "perigee/flight/dynamics.h"

namespace departure_cases {

inline constexpr double degree = perigee::constants::pi / 180.0;
inline constexpr double earthMu = 3.986004418e14;     // IERS 2010, as the earth preset
inline constexpr double earthJ2 = 1.08262668e-3;      // as the earth preset (JGM-3 / EGM96)
inline constexpr double earthJ2Radius = 6378.137e3;   // m

inline perigee::EscapeProblem earth407(double fw = 0.2, double isp = 450.0)
{
    return {earthMu, earthJ2Radius + 407.0e3, fw, isp};
}

inline perigee::DepartureOptions withJ2(double tolerance = 1e-10)
{
    perigee::DepartureOptions o;
    o.j2 = earthJ2;
    o.j2ReferenceRadius = earthJ2Radius;
    o.relativeTolerance = tolerance;
    return o;
}

inline perigee::DepartureOptions pointMass(double tolerance = 1e-10)
{
    perigee::DepartureOptions o;
    o.relativeTolerance = tolerance;
    return o;
}

} // namespace departure_cases
