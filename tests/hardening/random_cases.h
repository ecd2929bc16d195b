#pragma once

// Random escape problems across the parameter space of the design tests, from a fixed seed
// (std::mt19937_64), so every run draws the same cases and a failure names its case index.
//   mu             log-uniform, Moon 4.9028e12 .. Jupiter 1.26687e17 m^3/s^2 (JPL DE440 GM values)
//   parking radius log-uniform, 1.8e6 m (Moon, 100 km up) .. 7.5e7 m (Jupiter, ~3500 km up)
//   F/W            log-uniform 0.001 .. 10
//   Isp            log-uniform 200 .. 10 000 s
// The number of cases is the test's default times PERIGEE_PROPERTY_SCALE when set (e.g. 10 for
// a long run, 0.25 for the sanitizer build; see scripts/test).

#include "perigee/base/problem.h"

#include <QtGlobal>

#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>

namespace perigee::hardening {

inline int caseCount(int defaultCount)
{
    if (const char* env = std::getenv("PERIGEE_PROPERTY_SCALE")) {
        const double scale = std::atof(env);
        if (scale > 0.0)
            return std::max(1, static_cast<int>(std::lround(scale * defaultCount)));
    }
    return defaultCount;
}

class CaseGenerator {
public:
    explicit CaseGenerator(std::uint64_t seed) : m_rng(seed) {}

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(m_rng); }
    double logUniform(double lo, double hi) { return lo * std::pow(hi / lo, uniform(0.0, 1.0)); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(m_rng); }
    bool chance(double p) { return uniform(0.0, 1.0) < p; }

    EscapeProblem problem()
    {
        EscapeProblem p;
        p.gravitationalParameter = logUniform(4.9028e12, 1.26687e17);
        p.parkingRadius = logUniform(1.8e6, 7.5e7);
        p.thrustToWeight = logUniform(1e-3, 10.0);
        p.specificImpulse = logUniform(200.0, 1e4);
        return p;
    }

    // V_inf from 0 to past V_inf,max of (3.1-23) (capped at 3 VE when V_inf,max is unbounded or
    // larger), 5% exactly 0.
    double vinf(double vinfMax, double escapeSpeed)
    {
        if (chance(0.05))
            return 0.0;
        const double top = std::isfinite(vinfMax) ? std::min(1.3 * vinfMax, 3.0 * escapeSpeed) : 3.0 * escapeSpeed;
        return uniform(0.0, top);
    }

    // A target energy C3 [m^2/s^2]: half bound, from just above the parking circle's -mu/R
    // (log-uniform in the distance from it) to just below 0, 5% exactly 0; half escape,
    // V_inf^2 with V_inf drawn as vinf().
    double targetC3(const EscapeProblem& p, double vinfMax)
    {
        if (chance(0.05))
            return 0.0;
        if (chance(0.5)) {
            const double circle = p.gravitationalParameter / p.parkingRadius;
            return -circle * (1.0 - logUniform(1e-6, 1.0 - 1e-9));
        }
        const double v = vinf(vinfMax, std::sqrt(2.0 * p.gravitationalParameter / p.parkingRadius));
        return v * v;
    }

    std::mt19937_64& engine() { return m_rng; }

private:
    std::mt19937_64 m_rng;
};

inline std::string describe(const EscapeProblem& p, double vinf, int burns)
{
    std::ostringstream os;
    os.precision(17);
    os << "mu=" << p.gravitationalParameter << " R=" << p.parkingRadius << " F/W=" << p.thrustToWeight
       << " Isp=" << p.specificImpulse << " vinf=" << vinf << " N=" << burns;
    return os.str();
}

} // namespace perigee::hardening
