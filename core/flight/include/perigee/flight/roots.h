#pragma once
// Root brackets shared by the solvers and the departure's aim (here, below both, beside the
// flights' event roots): an outward search for the bracket of an increasing function, and
// TOMS 748 (Boost.Math) on a bracket.

#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace perigee::detail {

// TOMS 748 on [a, b] with f(a), f(b) of opposite signs (or one zero). Returns the final bracket
// (a bound on the root from either side); `evaluations` counts calls.
template <class F>
std::pair<double, double> refineBracket(F&& f, double a, double b, double fa, double fb, int& evaluations, int bits,
                                        std::uintmax_t maxIterations = 200)
{
    if (fa == 0.0)
        return {a, a};
    if (fb == 0.0)
        return {b, b};
    auto counted = [&](double x) {
        ++evaluations;
        return f(x);
    };
    return boost::math::tools::toms748_solve(counted, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(bits),
                                             maxIterations);
}

// As refineBracket, but returns the midpoint of the final bracket.
template <class F>
double refineRoot(F&& f, double a, double b, double fa, double fb, int& evaluations, int bits = 46)
{
    if (fa == 0.0)
        return a;
    if (fb == 0.0)
        return b;
    const auto bracket = refineBracket(f, a, b, fa, fb, evaluations, bits);
    return 0.5 * (bracket.first + bracket.second);
}

// A bracket [lo, hi] of an increasing function g, g(lo) <= 0 <= g(hi).
struct Bracket {
    double lo = 0.0, hi = 0.0, glo = 0.0, ghi = 0.0;
    bool found = false;  // g(lo) <= 0 <= g(hi) with lo < hi, or g(lo) == 0 (lo == hi)
    bool finite() const { return std::isfinite(glo) && std::isfinite(ghi); }
};

// Searches outward from x0 for the bracket of an increasing g within [lower, upper]: downward
// while g > 0, upward while g < 0, the far end moving by `step`, growing by `growth` each try
// (clamped to the bounds); the last point passed becomes the near end. Stops at a bracket, at
// a bound, or at a g that is not finite (found false).
template <class G>
Bracket expandBracket(G&& g, double x0, double lower, double upper, double step, double growth)
{
    Bracket b;
    b.lo = b.hi = x0;
    b.glo = g(x0);
    b.ghi = b.glo;
    b.found = b.glo == 0.0;
    while (!b.found && b.finite()) {
        if (b.glo > 0.0) {
            if (b.lo <= lower)
                break;
            b.hi = b.lo;
            b.ghi = b.glo;
            b.lo = std::max(lower, b.lo - step);
            b.glo = g(b.lo);
        } else {
            if (b.hi >= upper)
                break;
            b.lo = b.hi;
            b.glo = b.ghi;
            b.hi = std::min(upper, b.hi + step);
            b.ghi = g(b.hi);
        }
        step *= growth;
        b.found = (b.glo <= 0.0 && b.ghi >= 0.0) && b.finite() && b.lo != b.hi;
    }
    return b;
}

} // namespace perigee::detail
