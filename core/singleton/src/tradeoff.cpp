#include "perigee/singleton/tradeoff.h"

#include "perigee/base/error.h"
#include "perigee/base/limits.h"
#include "perigee/singleton/solver.h"
#include "curve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace perigee {

namespace {

// Loss of a curve at transfer time t by linear interpolation between its short-burn points
// (ordered by T_s); empty outside the span they cover or across a gap of long burns.
std::optional<double> lossAt(const TradeoffCurve& curve, double t)
{
    const auto& p = curve.points;
    // Points are ordered by T_s: the segment holding t by binary search.
    const auto after = std::lower_bound(p.begin(), p.end(), t, [](const TradeoffPoint& q, double v) { return q.transferTime < v; });
    if (after == p.end())
        return std::nullopt;
    if (after->transferTime == t)
        return after->feasible() ? std::optional<double>(after->gravityLoss) : std::nullopt;
    if (after == p.begin())
        return std::nullopt;
    const auto& a = *(after - 1);
    const auto& b = *after;
    if (!a.feasible() || !b.feasible())
        return std::nullopt;
    const double w = (t - a.transferTime) / (b.transferTime - a.transferTime);
    return a.gravityLoss + w * (b.gravityLoss - a.gravityLoss);
}

// Lower end of a curve (short T_s, lambda > 0): where the longest burn reaches 1.2 Tb_max, so
// the short-burn limit's crossing is drawn, or a twentieth of the time-open d_1.
double lowerEnd(detail::CurveTracer& t, double tbMax, double d1Open)
{
    const double lowLimit = 1.2 * tbMax;
    auto longest = [&](double d1) {
        const detail::CurvePoint p = t.at(d1);
        return p.valid ? p.summary.longestBurnTime : std::numeric_limits<double>::infinity();
    };
    double lo = 0.05 * d1Open;
    if (longest(d1Open) >= lowLimit) {
        lo = 0.8 * d1Open;
    } else {
        if (longest(lo) > lowLimit)
            lo = detail::bisectEdge([&](double d1) { return longest(d1) <= lowLimit; }, d1Open, lo, 24);
    }
    return lo;
}

// Upper end: T_s = timeHigh on [from, end], where T_s grows with d_1 (to infinity at the
// curve's end, just inside which the curve is still smooth, which brackets the root cleanly);
// `from` when T_s is already past timeHigh there, `end` when it never gets there.
double upperEnd(detail::CurveTracer& t, double from, double end, double timeHigh)
{
    auto g = [&](double d1) {
        const detail::CurvePoint p = t.at(d1);
        return p.valid ? std::log(p.summary.transferTime / timeHigh) : 50.0;
    };
    int evaluations = 0;
    const double gFrom = g(from);
    double hiEnd = end;
    double gEnd = g(hiEnd);
    if (!(gEnd < 50.0)) {
        hiEnd = t.k.gap;
        gEnd = 50.0;
    }
    double hi = from;
    if (gFrom < 0.0 && gEnd > 0.0) {
        hi = detail::refineRoot(g, from, hiEnd, gFrom, gEnd, evaluations, 30);
        if (!t.at(hi).valid) // a root on the discontinuity past the curve's end: step back inside
            hi = detail::bisectEdge([&](double d1) { return t.at(d1).valid; }, from, hi, 50);
    } else if (gFrom < 0.0) {
        hi = end;
    }
    return hi;
}

// The longest T_s a curve is drawn to: its N-1 coasts (perigee to perigee, each the period of
// its orbit) at most the period of the orbit from the parking radius to the apogee cap. A
// schedule past it has an intermediate apogee over the cap, which is the design's default
// (--max-apogee), else the sphere of influence, else 30 R (Earth's 200 000 km from low orbit).
double transferTimeCap(const EscapeProblem& problem, int burns)
{
    const double cap = problem.defaultMaxApogeeAltitude > 0.0 ? problem.bodyRadius + problem.defaultMaxApogeeAltitude
                       : problem.sphereOfInfluence > 0.0    ? problem.sphereOfInfluence
                                                            : 30.0 * problem.parkingRadius;
    const double a = 0.5 * (problem.parkingRadius + std::max(cap, problem.parkingRadius));
    return (burns - 1) * 2.0 * constants::pi * std::sqrt(a * a * a / problem.gravitationalParameter);
}

// pointsPerCurve points uniformly in d_1 over [lo, hi], each with its lambda and summary.
void samplePoints(detail::CurveTracer& t, double lo, double hi, double timeHigh, int pointsPerCurve, TradeoffCurve& curve)
{
    const double tbMax = t.problem.maxBurnTime();
    curve.points.reserve(static_cast<std::size_t>(pointsPerCurve));
    for (int i = 0; i < pointsPerCurve; ++i) {
        const double d1 = lo + (hi - lo) * i / (pointsPerCurve - 1);
        const detail::CurvePoint p = t.at(d1);
        // Past timeHigh only where d_1 does not parametrise the curve: with an extreme mass
        // ratio the curve can fold back in d_1 (an S: three lambdas at one d_1), and the warm
        // trace, unable to turn, goes on along the far branch. Its points are true schedules,
        // and T_s still grows along them, but the curve ends at timeHigh.
        if (!p.valid || p.summary.transferTime > 1.001 * timeHigh)
            continue;
        TradeoffPoint pt;
        pt.lambda = p.lambda;
        pt.firstImpulse = d1;
        pt.transferTime = p.summary.transferTime;
        pt.gravityLoss = p.summary.gravityLoss;
        pt.longestBurnTime = p.summary.longestBurnTime;
        pt.shortBurnOk = p.summary.longestBurnTime < tbMax;
        pt.massOk = p.summary.lastBurnStartMass >= limits::minLastBurnMassFraction;
        curve.points.push_back(pt);
    }
}

// Ok, or why the sampled curve has nothing to offer.
void setCurveStatus(TradeoffCurve& curve, double timeHigh)
{
    if (curve.points.empty()) {
        curve.status = Status::NoSolution;
        curve.reason = "no point of the " + Reason(count(curve.burns)) + "-burn curve could be solved with T_s up to " +
                       decimals(timeHigh, Quantity::Hours, 1) + " (past it, an orbit between burns passes the apogee cap)";
        return;
    }
    curve.status = Status::Ok;
    if (std::none_of(curve.points.begin(), curve.points.end(), [](const auto& p) { return p.shortBurnOk; })) {
        curve.status = Status::Infeasible;
        curve.reason = "every schedule of the " + Reason(count(curve.burns)) + "-burn curve has a burn over Tb_max";
    } else if (std::none_of(curve.points.begin(), curve.points.end(), [](const auto& p) { return p.feasible(); })) {
        curve.status = Status::Infeasible;
        curve.reason = "every short-burn schedule of the " + Reason(count(curve.burns)) +
                       "-burn curve starts its last burn on less than " + ratio(limits::minLastBurnMassFraction, 3) +
                       " of the initial mass (a vehicle over 99 % propellant): a higher Isp (" + Setting::SpecificImpulse + ") or a lower target";
    }
}

// The d_1 span a curve is sampled over: anchored on the time-open schedule (lambda = 0, the
// curve's least loss) when it reaches the target, else the whole curve where the family does.
struct SampleSpan {
    double lo = 0.0;
    double hi = 0.0;
    double timeHigh = 0.0;
};

std::optional<SampleSpan> sampleSpan(detail::CurveTracer& t, const EscapeProblem& problem, int burns,
                                     const ScheduleResult& open, TradeoffCurve& curve)
{
    const double cap = transferTimeCap(problem, burns);
    SampleSpan out;
    if (open.schedule) {
        const double d1Open = open.schedule->burns.front().impulse;
        out.timeHigh = std::min(2.0 * open.schedule->transferTime, cap);
        out.lo = lowerEnd(t, problem.maxBurnTime(), d1Open);
        int evaluations = 0;
        const double rightEdge = detail::timeOpenRightEdge(t.k, burns, evaluations) * (1.0 - 1e-9);
        out.hi = open.schedule->transferTime < out.timeHigh ? upperEnd(t, d1Open, rightEdge, out.timeHigh)
                                                            : upperEnd(t, out.lo, d1Open, out.timeHigh);
        return out;
    }
    const detail::CurveSpan span = detail::curveSpan(t);
    if (!span.exists) {
        curve.status = Status::OutOfRange;
        curve.reason = "no " + Reason(count(burns)) + "-burn schedule reaches the target at any lambda";
        return std::nullopt;
    }
    out.timeHigh = cap;
    out.lo = span.lo;
    out.hi = upperEnd(t, span.lo, span.hi, cap);
    return out;
}

TradeoffCurve traceCurve(const EscapeProblem& problem, const Target& goal, int burns, int pointsPerCurve)
{
    TradeoffCurve curve;
    curve.burns = burns;
    if (burns == 1) {
        curve.status = Status::NoSolution;
        curve.reason = "a 1-burn departure has no coast: T_s = 0 for every schedule";
        return curve;
    }
    const ScheduleResult open = solveForTarget(problem, goal, burns, 0.0);
    detail::CurveTracer t(problem, goal, burns);
    const std::optional<SampleSpan> span = sampleSpan(t, problem, burns, open, curve);
    if (!span)
        return curve;
    samplePoints(t, span->lo, span->hi, span->timeHigh, pointsPerCurve, curve);
    setCurveStatus(curve, span->timeHigh);
    return curve;
}

} // namespace

TradeoffFamily traceTradeoff(const EscapeProblem& problem, const Target& goal, int minBurns, int maxBurns, int pointsPerCurve)
{
    problem.validate();
    validateTarget(problem, goal);
    requireInRange("minimum number of burns", minBurns, limits::minBurns, limits::maxBurns);
    requireInRange("maximum number of burns", maxBurns, minBurns, limits::maxBurns);
    requireInRange("points per curve", pointsPerCurve, limits::minCurvePoints, limits::maxCurvePoints);
    TradeoffFamily family;
    family.vinf = goal.vinf().value_or(0.0);
    family.c3 = goal.c3();
    for (int n = minBurns; n <= maxBurns; ++n)
        family.curves.push_back(traceCurve(problem, goal, n, pointsPerCurve));
    // Lower envelope: a short-burn point is on it when no other curve has less loss at its T_s.
    for (auto& curve : family.curves)
        for (auto& p : curve.points) {
            if (!p.feasible())
                continue;
            bool lowest = true;
            for (const auto& other : family.curves) {
                if (&other == &curve)
                    continue;
                const auto loss = lossAt(other, p.transferTime);
                if (loss && *loss < p.gravityLoss) {
                    lowest = false;
                    break;
                }
            }
            p.onEnvelope = lowest;
        }
    return family;
}

BestResult bestForTransferTime(const EscapeProblem& problem, const Target& goal, double transferTime, int minBurns, int maxBurns)
{
    problem.validate();
    validateTarget(problem, goal);
    requirePositive("transfer time", transferTime, limits::maxTransferTime, Quantity::Time);
    requireInRange("minimum number of burns", minBurns, limits::minBurns, limits::maxBurns);
    requireInRange("maximum number of burns", maxBurns, minBurns, limits::maxBurns);
    BestResult out;
    int best = -1;
    bool anyInfeasible = false;
    for (int n = minBurns; n <= maxBurns; ++n) {
        ScheduleResult r = solveForTransferTime(problem, goal, n, transferTime);
        BestCandidate c;
        c.burns = n;
        c.status = r.status;
        c.reason = r.reason;
        if (r.schedule) {
            c.gravityLoss = r.schedule->gravityLoss;
            c.lambda = r.schedule->lambda;
        }
        anyInfeasible = anyInfeasible || r.status == Status::Infeasible;
        if (r.ok() && (best < 0 || c.gravityLoss < out.candidates[static_cast<std::size_t>(best)].gravityLoss)) {
            best = static_cast<int>(out.candidates.size());
            out.best = std::move(r);
        }
        out.candidates.push_back(std::move(c));
    }
    if (best >= 0) {
        out.status = Status::Ok;
        out.burns = out.candidates[static_cast<std::size_t>(best)].burns;
        return out;
    }
    out.status = anyInfeasible ? Status::Infeasible : Status::OutOfRange;
    out.reason = "no N from " + Reason(count(minBurns)) + " to " + count(maxBurns) + " reaches the target with T_s = " +
                 decimals(transferTime, Quantity::Hours, 3) + (anyInfeasible ? " and every burn short" : "") +
                 "; see each candidate's reason";
    return out;
}

} // namespace perigee
