#include "perigee/singleton/solver.h"

#include "perigee/base/error.h"
#include "curve.h"
#include "solving.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace perigee {

namespace detail {

void validateTargetBurns(const EscapeProblem& p, const Target& target, int burns)
{
    p.validate();
    validateTarget(p, target);
    requireInRange("number of burns", burns, limits::minBurns, limits::maxBurns);
}

void validateLambda(double lambda)
{
    requireInRange(Symbol::Lambda, lambda, -limits::maxLambdaMagnitude, limits::maxLambdaMagnitude, Quantity::Lambda);
}

Amount speedAmount(double v) { return decimals(v, Quantity::Speed, 1); }

Reason targetText(const Target& target)
{
    if (const auto v = target.vinf(); v && !target.isBound())
        return Reason(Symbol::Vinf) + " = " + speedAmount(*v);
    return "C3 = " + Reason(significant(target.c3(), Quantity::C3, 4));
}

Reason lambdaText(double lambda) { return significant(lambda, Quantity::Lambda, 6); }

Reason hoursText(double seconds) { return decimals(seconds, Quantity::Hours, 3); }

Reason burnsText(int burns) { return Reason(count(burns)) + "-burn"; }

ScheduleCandidate makeCandidate(const EscapeProblem& p, const Kernel& k, const Target& goal, double d1, double lambda,
                                int burns)
{
    std::vector<double> impulses(static_cast<std::size_t>(burns));
    k.run(d1, lambda, burns, impulses.data());
    ScheduleCandidate c;
    c.firstImpulse = d1;
    c.schedule = evaluateSchedule(p, impulses, lambda);
    // A bound or parabolic target is reported as asked: the total reached differs from it by the
    // root's tolerance, which at C3 = 0 would flip the sign of a C3 read off the total.
    if (goal.c3() <= 0.0) {
        c.schedule.c3 = goal.c3();
        c.schedule.vinf = 0.0;
    }
    return c;
}

namespace {

Reason shortBurnReason(const Schedule& s)
{
    if (s.shortBurnOk)
        return lastBurnMassReason(s);
    int worst = 0;
    for (const auto& b : s.burns)
        if (!b.shortBurnOk && (worst == 0 || b.burnTime > s.burns[static_cast<std::size_t>(worst - 1)].burnTime))
            worst = b.index;
    if (worst == 0)
        return {};
    const Burn& b = s.burns[static_cast<std::size_t>(worst - 1)];
    const Reason mass = lastBurnMassReason(s);
    return "burn " + Reason(count(worst)) + " would last " + decimals(b.burnTime, Quantity::Time, 0) + ", over Tb_max = " +
           decimals(s.maxBurnTime, Quantity::Time, 1) + " (the short-burn limit, Singleton 3.1-11)" +
           (mass.empty() ? Reason() : "; " + mass);
}

} // namespace

void choose(ScheduleResult& out)
{
    auto& cs = out.candidates;
    if (cs.empty())
        return;
    std::sort(cs.begin(), cs.end(), [](const auto& a, const auto& b) { return a.firstImpulse < b.firstImpulse; });
    int best = -1;
    int shortCount = 0;
    for (std::size_t i = 0; i < cs.size(); ++i) {
        if (!cs[i].schedule.feasible())
            continue;
        ++shortCount;
        if (best < 0 || cs[i].schedule.gravityLoss < cs[static_cast<std::size_t>(best)].schedule.gravityLoss)
            best = static_cast<int>(i);
    }
    const bool feasible = best >= 0;
    if (!feasible)
        for (std::size_t i = 0; i < cs.size(); ++i)
            if (best < 0 || cs[i].schedule.gravityLoss < cs[static_cast<std::size_t>(best)].schedule.gravityLoss)
                best = static_cast<int>(i);
    const auto n = cs.size();
    for (std::size_t i = 0; i < n; ++i) {
        auto& c = cs[i];
        c.chosen = static_cast<int>(i) == best;
        const Reason loss = "gravity loss " + Reason(decimals(c.schedule.gravityLoss, Quantity::Speed, 3));
        if (n == 1) {
            c.note = "the only solution; " + loss;
        } else if (c.chosen) {
            c.note = feasible && shortCount < static_cast<int>(n)
                         ? "least gravity loss of the " + Reason(count(shortCount)) + " of " + count(static_cast<long long>(n)) +
                               " solutions that respect the short-burn limit; " + loss
                         : "least gravity loss of " + Reason(count(static_cast<long long>(n))) + " solutions; " + loss;
        } else {
            c.note = Reason(feasible && !c.schedule.shortBurnOk ? "breaks the short-burn limit; "
                            : feasible && !c.schedule.massOk ? "starts its last burn on too little mass; "
                                                             : "more gravity loss; ") +
                     loss;
        }
    }
    const auto& chosen = cs[static_cast<std::size_t>(best)];
    out.schedule = chosen.schedule;
    if (feasible) {
        out.status = Status::Ok;
        out.reason.clear();
    } else {
        out.status = Status::Infeasible;
        out.reason = shortBurnReason(chosen.schedule);
    }
}

} // namespace detail

using namespace detail;

namespace {

// All roots of the continued excess x_N(d_1) - target on a grid over [lo, hi]: each sign
// change refined by TOMS 748, and each interior local maximum below zero checked by Brent for
// a pair of roots the grid straddles (the fold). Returns candidate first impulses.
void scanRoots(const Kernel& k, double lambda, int burns, double target, double lo, double hi, int points,
               std::vector<double>& roots, int& evaluations)
{
    if (!(hi > lo) || points < 2)
        return;
    auto f = [&](double d1) { return k.excess(k.run(d1, lambda, burns), target); };
    std::vector<double> xs(static_cast<std::size_t>(points));
    std::vector<double> fs(static_cast<std::size_t>(points));
    std::vector<char> completed(static_cast<std::size_t>(points));
    for (int i = 0; i < points; i += 4) {
        double batch[4];
        Run runs[4];
        for (int j = 0; j < 4; ++j)
            batch[j] = lo + (hi - lo) * std::min(i + j, points - 1) / (points - 1);
        k.run4(batch, lambda, burns, runs);
        for (int j = 0; j < 4 && i + j < points; ++j) {
            const auto u = static_cast<std::size_t>(i + j);
            xs[u] = batch[j];
            fs[u] = k.excess(runs[j], target);
            completed[u] = runs[j].end == RunEnd::Completed;
        }
    }
    evaluations += points;
    auto bracket = [&](double a, double b, double fa, double fb) {
        if ((fa < 0.0) == (fb < 0.0) && fa != 0.0 && fb != 0.0)
            return;
        const double x = refineRoot(f, a, b, fa, fb, evaluations);
        if (isSolution(k, x, lambda, burns, target))
            roots.push_back(x);
    };
    for (int i = 0; i + 1 < points; ++i) {
        const auto u = static_cast<std::size_t>(i);
        if (fs[u] == 0.0) {
            if (isSolution(k, xs[u], lambda, burns, target))
                roots.push_back(xs[u]);
            continue;
        }
        // Between two stopped runs the continued excess jumps (a stop of one kind to the
        // other) and no schedule of exactly N burns lies there.
        if (completed[u] || completed[u + 1])
            bracket(xs[u], xs[u + 1], fs[u], fs[u + 1]);
        // A local maximum below zero at grid point u+1 may hide two roots (a tangency, the fold).
        // Brent runs only where a parabola through the three samples could reach zero, judged
        // generously (twice the samples' own rise), so a hump the grid barely resolves is kept.
        if (i + 2 < points && fs[u + 1] < 0.0 && fs[u + 1] > fs[u] && fs[u + 1] >= fs[u + 2] && fs[u] < 0.0 &&
            fs[u + 2] < 0.0 && completed[u + 1] && fs[u + 1] + 2.0 * ((fs[u + 1] - fs[u]) + (fs[u + 1] - fs[u + 2])) >= 0.0) {
            const auto [xm, fm] = maximize(f, xs[u], xs[u + 2], evaluations);
            if (fm >= 0.0) {
                bracket(xs[u], xm, fs[u], fm);
                if (fm > 0.0)
                    bracket(xm, xs[u + 2], fm, fs[u + 2]);
            }
        }
    }
    if (fs.back() == 0.0 && isSolution(k, xs.back(), lambda, burns, target))
        roots.push_back(xs.back());
}

void dedupe(std::vector<double>& roots)
{
    std::sort(roots.begin(), roots.end());
    roots.erase(std::unique(roots.begin(), roots.end(),
                            [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), 1.0); }),
                roots.end());
}

// d_1 values of exactly-N-burn schedules with multiplier lambda reaching total impulse target.
std::vector<double> firstImpulseRoots(const Kernel& k, double lambda, int burns, double target, int& evaluations)
{
    std::vector<double> roots;
    if (burns == 1) {
        roots.push_back(target); // d_1 = Delta-V_I: the target is reached by the one burn
        return roots;
    }
    const double floor = firstImpulseFloor(k);
    if (lambda >= 0.0) {
        // For lambda >= 0 every term of (3.2-19) grows with d_k and x_k, so each x_k grows with
        // d_1: the excess is increasing (early escape continues it as positive) and has at most
        // one root. It lies at or below the time-open root, since x_N(lambda) >= x_N(0).
        const double hi = lambda == 0.0 ? std::min(k.gap, std::max(target, 2.0 * floor))
                                        : std::min(k.gap, timeOpenFirstImpulse(k, target, burns, evaluations));
        auto f = [&](double d1) { return k.excess(k.run(d1, lambda, burns, nullptr, lambda != 0.0), target); };
        const double flo = f(floor);
        const double fhi = f(hi);
        evaluations += 2;
        if ((flo < 0.0) != (fhi < 0.0) || flo == 0.0 || fhi == 0.0) {
            const double x = refineRoot(f, floor, hi, flo, fhi, evaluations);
            if (isSolution(k, x, lambda, burns, target))
                roots.push_back(x);
        }
        return roots;
    }
    // lambda < 0: the multiplier term only lowers each radicand, and the time-open step is
    // increasing, so x_N(lambda; d_1) <= x_N(0; d_1): every root lies above the time-open root.
    // The excess is not monotone here (the fold): scan densely up to the time-open right
    // edge, where the roots were all found in the thesis's cases, and coarsely beyond to VE - V0.
    // Both bounds only place the scan: a few bits suffice (the lower one taken from below).
    const double lo = detail::timeOpenFirstImpulseBelow(k, target, burns, evaluations, 16);
    const double edge = std::max(lo, timeOpenRightEdge(k, burns, evaluations, 16));
    if (edge > lo)
        scanRoots(k, lambda, burns, target, lo, edge, 40, roots, evaluations);
    if (k.gap > edge)
        scanRoots(k, lambda, burns, target, edge, k.gap, 12, roots, evaluations);
    dedupe(roots);
    return roots;
}

} // namespace

bool reachesTarget(const FamilyRange& range, const Target& target)
{
    if (!target.isBound())
        return range.exists && target.c3() >= range.minC3 && target.c3() <= range.maxC3;
    return range.reachesBound && target.c3() >= range.minC3 && target.c3() <= range.maxC3;
}

bool shortBurnAt(const FamilyRange& range, const Target& target)
{
    return reachesTarget(range, target) && range.minC3ShortBurn && range.maxC3ShortBurn &&
           target.c3() >= *range.minC3ShortBurn && target.c3() <= *range.maxC3ShortBurn;
}

Reason describeTargetRange(const FamilyRange& range, const Target& target)
{
    if (!target.isBound())
        return describeVinfRange(range);
    if (!range.reachesBound)
        return "no bound target: " + describeVinfRange(range);
    auto c3 = [](double value) { return significant(value, Quantity::C3, 4); };
    Reason text = "C3 from " + Reason(bare(c3(range.minC3))) + " to " + c3(range.maxC3);
    if (range.minC3ShortBurn && range.maxC3ShortBurn)
        text += "; every burn is short from " + Reason(bare(c3(*range.minC3ShortBurn))) + " to " + c3(*range.maxC3ShortBurn);
    else
        text += "; no schedule of it respects the short-burn limit";
    return text;
}

Reason describeVinfRange(const FamilyRange& range)
{
    if (range.beyondVinfLimit)
        return Reason(Symbol::Vinf) + " from " + speedAmount(range.minVinf) + " up, all above the " + Symbol::Vinf + " input limit";
    if (!range.exists)
        return "no first impulse gives exactly " + Reason(count(range.burns)) + " burns";
    Reason text = Reason(Symbol::Vinf) + " from " + bare(speedAmount(range.minVinf)) + " to " + speedAmount(range.maxVinf);
    if (range.maxVinfCapped)
        text += ", and beyond to the " + Reason(Symbol::Vinf) + " input limit";
    if (range.minVinfShortBurn && range.maxVinfShortBurn)
        text += "; every burn is short from " + Reason(bare(speedAmount(*range.minVinfShortBurn))) + " to " +
                speedAmount(*range.maxVinfShortBurn);
    else
        text += "; no schedule of it respects the short-burn limit";
    return text;
}

ScheduleResult solveForTarget(const EscapeProblem& problem, const Target& goal, int burns, double lambda)
{
    validateTargetBurns(problem, goal, burns);
    validateLambda(lambda);
    const Kernel k(problem);
    const double target = requiredImpulse(problem, goal); // Singleton (2.3-4)
    ScheduleResult out;
    int evaluations = 0;
    const std::vector<double> roots = firstImpulseRoots(k, lambda, burns, target, evaluations);
    out.iterations = evaluations;
    for (double d1 : roots)
        out.candidates.push_back(makeCandidate(problem, k, goal, d1, lambda, burns));
    if (out.candidates.empty()) {
        const FamilyRange range = familyRange(problem, burns, lambda);
        out.status = Status::OutOfRange;
        out.reason = "no " + burnsText(burns) + " schedule with " + Symbol::Lambda + " = " + lambdaText(lambda) + " reaches " +
                     targetText(goal) + ": the " + burnsText(burns) + " family reaches " + describeTargetRange(range, goal);
        return out;
    }
    choose(out);
    return out;
}

std::optional<double> lambdaForFirstImpulse(const EscapeProblem& problem, const Target& goal, int burns, double firstImpulse)
{
    validateTargetBurns(problem, goal, burns);
    requirePositive("first impulse", firstImpulse, problem.escapeSpeed(), Quantity::Speed);
    if (burns == 1)
        return std::abs(firstImpulse - requiredImpulse(problem, goal)) <= 1e-9 * firstImpulse ? std::optional<double>(0.0)
                                                                                               : std::nullopt;
    CurveTracer t(problem, goal, burns);
    const CurvePoint p = t.at(firstImpulse);
    return p.valid ? std::optional<double>(p.lambda) : std::nullopt;
}

} // namespace perigee
