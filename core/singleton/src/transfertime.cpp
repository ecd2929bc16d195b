#include "perigee/singleton/solver.h"

#include "perigee/base/error.h"
#include "curve.h"
#include "solving.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

// The target-constrained N-curve of Appendix C.4 (d_1 free, lambda following): its transfer
// times, its lambda range, and the time-fixed schedule on it.
namespace perigee {

using namespace detail;

CurveSpan detail::curveSpan(CurveTracer& t)
{
    CurveSpan span;
    const double floor = 1e-4 * t.k.gap;
    const int points = 48;
    double firstValid = -1.0;
    double lastValid = -1.0;
    double afterLast = t.k.gap;
    for (int i = 0; i <= points; ++i) {
        const double d1 = floor + (t.k.gap - floor) * i / points;
        if (t.at(d1).valid) {
            if (firstValid < 0.0)
                firstValid = d1;
            lastValid = d1;
        } else if (lastValid >= 0.0 && afterLast >= t.k.gap) {
            afterLast = d1;
        }
    }
    if (firstValid < 0.0)
        return span;
    span.exists = true;
    span.lo = firstValid;
    auto valid = [&](double d1) {
        return t.at(d1).valid;
    };
    span.hi = afterLast > lastValid ? bisectEdge(valid, lastValid, afterLast, 50) : lastValid;
    return span;
}

TransferTimeRange transferTimeRange(const EscapeProblem& problem, const Target& goal, int burns)
{
    validateTargetBurns(problem, goal, burns);
    TransferTimeRange out;
    out.burns = burns;
    if (burns == 1)
        return out;
    CurveTracer t(problem, goal, burns);
    const CurveSpan span = curveSpan(t);
    if (!span.exists)
        return out;
    out.exists = true;
    out.firstImpulseMin = span.lo;
    out.firstImpulseMax = span.hi;
    const CurvePoint first = t.at(span.lo);
    out.minTransferTime = first.summary.transferTime;
    // Short-burn part: sampled along the curve (T_s grows with d_1), edges bisected.
    const double tbMax = problem.maxBurnTime();
    const int samples = 120;
    double prevX = span.lo;
    bool prevShort = false;
    double shortMin = inf;
    double shortMax = -inf;
    bool shortAtEnd = false;
    auto isShort = [&](double d1) {
        const CurvePoint p = t.at(d1);
        return p.valid && p.summary.longestBurnTime < tbMax;
    };
    auto timeAt = [&](double d1) {
        return t.at(d1).summary.transferTime;
    };
    for (int i = 0; i <= samples; ++i) {
        // Denser toward the far end, where T_s rises steeply.
        const double u = static_cast<double>(i) / samples;
        const double x = span.lo + (span.hi - span.lo) * (1.0 - (1.0 - u) * (1.0 - u));
        const CurvePoint p = t.at(x);
        const bool s = p.valid && p.summary.longestBurnTime < tbMax;
        if (i > 0 && s != prevShort) {
            const double e = s ? bisectEdge(isShort, x, prevX, 40) : bisectEdge(isShort, prevX, x, 40);
            shortMin = std::min(shortMin, timeAt(e));
            shortMax = std::max(shortMax, timeAt(e));
        }
        if (s) {
            shortMin = std::min(shortMin, p.summary.transferTime);
            shortMax = std::max(shortMax, p.summary.transferTime);
        }
        shortAtEnd = s;
        prevShort = s;
        prevX = x;
    }
    if (shortMax >= shortMin) {
        out.minTransferTimeShortBurn = shortMin;
        if (!shortAtEnd)
            out.maxTransferTimeShortBurn = shortMax;
    }
    return out;
}

LambdaDomain lambdaDomain(const EscapeProblem& problem, const Target& goal, int burns)
{
    validateTargetBurns(problem, goal, burns);
    LambdaDomain out;
    out.burns = burns;
    if (burns == 1) {
        // d_1 is the whole impulse: no coast, lambda has no effect (solveForTarget's N = 1).
        out.exists = true;
        out.foldFirstImpulse = requiredImpulse(problem, goal);
        return out;
    }
    CurveTracer t(problem, goal, burns);
    const CurveSpan span = curveSpan(t);
    if (!span.exists)
        return out;
    // lambda along the curve on a grid denser toward both ends (where it changes fastest), then
    // the least and the largest refined by Brent (Boost.Math) between the grid's neighbours.
    const int points = 96;
    std::vector<double> xs, lambdas;
    for (int i = 0; i <= points; ++i) {
        const double u = 0.5 - 0.5 * std::cos(std::numbers::pi * i / points);
        const double d1 = span.lo + (span.hi - span.lo) * u;
        const CurvePoint p = t.at(d1);
        if (!p.valid)
            continue;
        xs.push_back(d1);
        lambdas.push_back(p.lambda);
    }
    if (xs.empty())
        return out;
    out.exists = true;
    auto lambdaAt = [&](double d1) {
        const CurvePoint p = t.at(d1);
        return p.valid ? p.lambda : inf;
    };
    const auto last = static_cast<std::ptrdiff_t>(xs.size()) - 1;
    const auto lowest = std::min_element(lambdas.begin(), lambdas.end()) - lambdas.begin();
    out.minLambda = lambdas[static_cast<std::size_t>(lowest)];
    out.foldFirstImpulse = xs[static_cast<std::size_t>(lowest)];
    if (lowest > 0 && lowest < last) {
        int evaluations = 0;
        const auto [d1, negLambda] = maximize([&](double x) { return -lambdaAt(x); }, xs[static_cast<std::size_t>(lowest - 1)],
                                              xs[static_cast<std::size_t>(lowest + 1)], evaluations);
        if (-negLambda <= out.minLambda) {
            out.minLambda = -negLambda;
            out.foldFirstImpulse = d1;
        }
        out.foldInside = true;
    }
    const auto highest = std::max_element(lambdas.begin(), lambdas.end()) - lambdas.begin();
    out.maxLambda = lambdas[static_cast<std::size_t>(highest)];
    if (highest > 0 && highest < last) {
        int evaluations = 0;
        const auto [d1, top] = maximize([&](double x) {
            const double l = lambdaAt(x);
            return std::isfinite(l) ? l : -inf;
        }, xs[static_cast<std::size_t>(highest - 1)], xs[static_cast<std::size_t>(highest + 1)], evaluations);
        (void)d1;
        out.maxLambda = std::max(out.maxLambda, top);
    }
    out.openAbove = highest == 0 && xs.front() <= 1e-4 * t.k.gap * (1.0 + 1e-12);
    return out;
}

ScheduleResult solveForTransferTime(const EscapeProblem& problem, const Target& goal, int burns, double transferTime)
{
    validateTargetBurns(problem, goal, burns);
    requirePositive("transfer time", transferTime, limits::maxTransferTime, Quantity::Time);
    ScheduleResult out;
    if (burns == 1) {
        out.status = Status::OutOfRange;
        out.reason = "a 1-burn departure has no coast: its transfer time is 0, not " + hoursText(transferTime);
        return out;
    }
    CurveTracer t(problem, goal, burns);
    // Along the curve T_s(d_1) increases (tests/core checks it), from its d_1 -> 0 limit to
    // infinity as x_{N-1} -> VE - V0. Solve log(T_s/T_sd) = 0 in d_1 by TOMS 748; past the
    // curve's far end (no lambda keeps N burns) the function is continued as positive.
    auto f = [&](double d1) {
        const CurvePoint p = t.at(d1);
        if (!p.valid)
            return 50.0;
        return std::log(p.summary.transferTime / transferTime);
    };
    const double lo = 1e-4 * t.k.gap;
    int edgeEvaluations = 0;
    double hi = timeOpenRightEdge(t.k, burns, edgeEvaluations) * (1.0 - 1e-9);
    const double flo = f(lo);
    double fhi = f(hi);
    if (!(fhi < 50.0)) { // not smooth up to the time-open edge: continue to VE - V0
        hi = t.k.gap;
        fhi = 50.0;
    }
    double d1 = 0.0;
    bool found = false;
    // The point that met T_s is kept: evaluating t.at(d1) again starts lambdaRoot from a warm
    // guess that can miss the root, leaving an invalid point with lambda = 0.
    CurvePoint root;
    if (flo < 50.0 && (flo <= 0.0) && fhi >= 0.0) {
        d1 = refineRoot(f, lo, hi, flo, fhi, t.evaluations, 44);
        root = t.at(d1);
        found = root.valid && std::abs(root.summary.transferTime - transferTime) <= 1e-7 * transferTime;
    }
    out.iterations = t.evaluations;
    if (!found) {
        out.status = Status::OutOfRange;
        if (!(flo < 50.0)) {
            out.reason = "no " + burnsText(burns) + " schedule reaches " + targetText(goal) +
                         " for any " + Symbol::Lambda + " from a small first impulse";
        } else {
            // T_s grows with d_1 from the d_1 -> 0 end to infinity: only too short a T_s misses.
            const CurvePoint p = t.at(lo);
            out.reason = "no " + burnsText(burns) + " schedule to " + targetText(goal) + " takes T_s = " +
                         hoursText(transferTime) + ": its transfer times run from " +
                         hoursText(p.summary.transferTime) + " (first impulse -> 0) upward";
            if (const auto orbit = finalOrbit(problem, goal))
                // Every coast is an ellipse below the target's, so T_s < (N - 1) P_target.
                out.reason += ", below " + hoursText((burns - 1) * orbit->period) + " = " + count(burns - 1) +
                              " periods of the target orbit";
        }
        return out;
    }
    out.candidates.push_back(makeCandidate(problem, t.k, goal, d1, root.lambda, burns));
    choose(out);
    return out;
}

} // namespace perigee
