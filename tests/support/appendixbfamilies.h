#pragma once

#include "perigee/base/problem.h"
#include "perigee/singleton/families.h"

#include <cmath>
#include <stdexcept>
#include <vector>

// The N-burn families of the Appendix B case up to N = 10 (Singleton Figures 4.1-4.4): the data
// tests/core/test_families.cpp checks against the thesis and tests/plots/test_families_chart.cpp
// draws; and a family's upper end worked out without the library.
namespace perigee::familiestest {

inline FamiliesData appendixBFamilies(const std::vector<double>& vinfs)
{
    FamiliesRequest request;
    request.maxBurns = 10;
    request.vinfs = vinfs;
    return computeFamiliesData(appendixBProblem(), request);
}

// The scan's N-burn family, null when the scan has none.
inline const FamilyScanCurve* scanCurve(const FamiliesData& data, int burns)
{
    for (const FamilyScanCurve& c : data.scan)
        if (c.burns == burns)
            return &c;
    return nullptr;
}

// The upper end in V_inf of the time-open N-burn family (N >= 2), worked from Singleton's
// recursion (3.2-19) at lambda = 0 without the library: d_{k+1} = d_k sqrt((r^2 + 2r)/3),
// r = exp(d_k/c), x_k = d_1 + ... + d_k. A larger d_1 makes every x_k larger, so the family ends
// where burn N-1 just reaches escape speed, x_{N-1} = VE - V0 (3.1-12); bisection on d_1 finds
// that point, and there V_inf = sqrt((V0 + x_N)^2 - VE^2) (3.2-14). V0 = circular speed, c =
// exhaust velocity, any consistent units.
inline double timeOpenFamilyMaxVinf(double circularSpeed, double exhaustVelocity, int burns)
{
    if (burns < 2)
        throw std::invalid_argument("the 1-burn family has no upper end");
    const double v0 = circularSpeed;
    const double ve = std::sqrt(2.0) * v0;
    auto totals = [&](double first, int steps) { // x_steps from d_1 = first
        double d = first;
        double x = first;
        for (int k = 1; k < steps; ++k) {
            const double r = std::exp(d / exhaustVelocity);
            d *= std::sqrt((r * r + 2.0 * r) / 3.0);
            x += d;
        }
        return x;
    };
    double lo = 0.0;
    double hi = ve - v0; // x_{N-1} >= d_1 = VE - V0 there
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (totals(mid, burns - 1) < ve - v0 ? lo : hi) = mid;
    }
    const double xN = totals(0.5 * (lo + hi), burns);
    return std::sqrt((v0 + xN) * (v0 + xN) - ve * ve);
}

} // namespace perigee::familiestest
