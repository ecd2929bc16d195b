#pragma once
// The scaled units every integrated flight uses: lengths in a reference radius R (the parking
// radius), time in sqrt(R^3/mu) = 1/omega_s, speeds in R omega_s = V0 (Singleton 2.2-2), so
// mu = 1 and one integrator tolerance suits every component.
#include <cmath>

namespace perigee {

struct ScaledUnits {
    double length = 1.0; // m
    double time = 1.0;   // s
    double speed = 1.0;  // m/s

    // R and sqrt(R^3/mu), mu in m^3/s^2.
    static ScaledUnits of(double gravitationalParameter, double length)
    {
        ScaledUnits s;
        s.length = length;
        s.time = std::sqrt(length * length * length / gravitationalParameter);
        s.speed = length / s.time;
        return s;
    }
};

} // namespace perigee
