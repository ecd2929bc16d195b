#pragma once

// Internal to core: the root-finding helpers of the solvers (the TOMS 748 brackets of
// perigee/flight/roots.h, edge bisection, the time-open roots and the lambda root of one curve
// point).

#include "recursion.h"

#include "perigee/flight/roots.h"
#include "perigee/singleton/solver.h"

#include <boost/math/tools/toms748_solve.hpp>

#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>

namespace perigee::detail {

// Smallest first impulse considered: d_1 -> 0 is a degenerate limit (a burn of no impulse).
inline double firstImpulseFloor(const Kernel& k) { return 1e-9 * k.gap; }

// The time-open (lambda = 0) bracket of x_N(d_1) = target, run past escape so the function
// is continuous and increasing in d_1 ((3.2-21): each impulse grows with the one before).
// Either an end already solves it (`settled`) or f(lo) < 0 < f(hi).
struct TimeOpenBracket {
    double lo = 0.0, hi = 0.0, flo = 0.0, fhi = 0.0;
    std::optional<double> settled;
};

template <class F>
TimeOpenBracket timeOpenBracket(const Kernel& k, double target, F&& f, int& evaluations)
{
    TimeOpenBracket b;
    b.lo = firstImpulseFloor(k);
    b.hi = std::max(target, b.lo * 2.0); // x_N >= d_1
    b.flo = f(b.lo);
    b.fhi = f(b.hi);
    evaluations += 2;
    if (b.flo >= 0.0)
        b.settled = b.lo;
    else if (b.fhi <= 0.0)
        b.settled = b.hi;
    return b;
}

// Time-open root of x_N(d_1) = target; the floor when even the smallest d_1 overshoots.
inline double timeOpenFirstImpulse(const Kernel& k, double target, int burns, int& evaluations, int bits = 46)
{
    auto f = [&](double d1) { return k.run(d1, 0.0, burns, nullptr, false).total - target; };
    const TimeOpenBracket b = timeOpenBracket(k, target, f, evaluations);
    return b.settled ? *b.settled : refineRoot(f, b.lo, b.hi, b.flo, b.fhi, evaluations, bits);
}

// A lower bound on the time-open root, to a relative 2^-bits: the lambda < 0 scan's start.
inline double timeOpenFirstImpulseBelow(const Kernel& k, double target, int burns, int& evaluations, int bits)
{
    auto f = [&](double d1) { return k.run(d1, 0.0, burns, nullptr, false).total - target; };
    const TimeOpenBracket b = timeOpenBracket(k, target, f, evaluations);
    return b.settled ? *b.settled : refineBracket(f, b.lo, b.hi, b.flo, b.fhi, evaluations, bits).first;
}

// Right edge of the time-open N family: x_{N-1}(d_1) = VE - V0 (an (N-1)-burn parabolic
// escape), Singleton section 4.1. N >= 2.
inline double timeOpenRightEdge(const Kernel& k, int burns, int& evaluations, int bits = 46)
{
    if (burns == 2)
        return k.gap;
    return timeOpenFirstImpulse(k, k.gap, burns - 1, evaluations, bits);
}

// A root candidate d_1 is a solution when the forced run completes N steps with
// x_{N-1} <= VE - V0 < x_N = target (to rounding).
inline bool isSolution(const Kernel& k, double d1, double lambda, int burns, double target)
{
    const Run r = k.run(d1, lambda, burns);
    if (r.end != RunEnd::Completed || r.totalBefore > k.gap)
        return false;
    return std::abs(r.total - target) <= 1e-9 * target + 1e-9;
}

// Bisection of a predicate that is true at `in` and false at `out`; returns the last `in`.
template <class P>
double bisectEdge(P&& inside, double in, double out, int iterations = 60)
{
    for (int i = 0; i < iterations; ++i) {
        const double mid = 0.5 * (in + out);
        if (mid == in || mid == out)
            break;
        (inside(mid) ? in : out) = mid;
    }
    return in;
}

// lambda at which the run from d1 reaches the target total impulse in exactly N burns, the
// first met expanding from `guess` by `step` (x3 a try) toward the sign change, then TOMS 748.
// Each radicand of (3.2-19) grows with lambda directly, but for lambda < 0 also falls through
// dT/dx(x_k), which grows with x_k: the excess need not be monotone in lambda, and a d_1 can
// have several roots (one curve's branches). A step small against |guess| keeps a warm trace
// on its own branch; from guess = 0 it finds the root nearest the time-open schedule.
inline std::optional<double> lambdaRoot(const Kernel& k, double d1, double target, int burns, double guess, double step,
                                 int& evaluations)
{
    auto f = [&](double lambda) { return k.excess(k.run(d1, lambda, burns), target); };
    double a = guess;
    double fa = f(a);
    ++evaluations;
    if (fa == 0.0)
        return a;
    const double dir = fa < 0.0 ? 1.0 : -1.0;
    double b = a;
    double fb = fa;
    for (int i = 0; i < 800; ++i) { // 3^800 spans any step from DBL_MIN to the lambda limit
        b = a + dir * step;
        if (!(std::abs(b) <= limits::maxLambdaMagnitude))
            return std::nullopt;
        fb = f(b);
        ++evaluations;
        if ((fb < 0.0) != (fa < 0.0) || fb == 0.0)
            break;
        a = b;
        fa = fb;
        step *= 3.0;
    }
    if ((fb < 0.0) == (fa < 0.0) && fb != 0.0)
        return std::nullopt;
    const double lambda = dir > 0 ? refineRoot(f, a, b, fa, fb, evaluations) : refineRoot(f, b, a, fb, fa, evaluations);
    if (!isSolution(k, d1, lambda, burns, target))
        return std::nullopt;
    return lambda;
}

} // namespace perigee::detail
