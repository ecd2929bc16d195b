#include "perigee/singleton/families.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/base/limits.h"
#include "perigee/singleton/approximate.h"
#include "perigee/singleton/model.h"
#include "perigee/singleton/solver.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace perigee {

std::vector<double> thesisFamilyVinfs()
{
    using constants::foot;
    return {0.0, 5000.0 * foot, 10000.0 * foot, 15000.0 * foot};
}

namespace {

// Burns the time-open recursion (3.2-19) needs from firstImpulse to escape; 0 if it does not
// escape within maxBurns.
int burnsFrom(const EscapeProblem& problem, double firstImpulse, int maxBurns)
{
    const RecursionResult r = runRecursion(problem, firstImpulse, 0.0, maxBurns);
    return r.stop == RecursionStop::Escaped ? static_cast<int>(r.impulses.size()) : 0;
}

// N(firstImpulse) is non-increasing (every later impulse grows with the first). Between a
// (more burns) and b (fewer) collect the first impulses where N steps down, by bisection.
void findSteps(const EscapeProblem& problem, double a, int na, double b, int nb, int maxBurns, std::vector<double>& steps, int depth)
{
    if (na == nb || depth > 200)
        return;
    if ((na == 0 || na == nb + 1) && nb != 0) {
        for (int i = 0; i < 80 && (b - a) > 1e-10 * std::max(1.0, b); ++i) {
            const double m = 0.5 * (a + b);
            (burnsFrom(problem, m, maxBurns) == nb ? b : a) = m;
        }
        steps.push_back(b);
        return;
    }
    const double m = 0.5 * (a + b);
    const int nm = burnsFrom(problem, m, maxBurns);
    findSteps(problem, a, na, m, nm, maxBurns, steps, depth + 1);
    findSteps(problem, m, nm, b, nb, maxBurns, steps, depth + 1);
}

FamilyScanPoint scanPoint(const EscapeProblem& problem, double firstImpulse, int maxBurns, int& burns)
{
    const RecursionResult r = runRecursion(problem, firstImpulse, 0.0, maxBurns);
    FamilyScanPoint p;
    p.firstImpulse = firstImpulse;
    burns = r.stop == RecursionStop::Escaped ? static_cast<int>(r.impulses.size()) : 0;
    if (burns == 0)
        return p;
    const Schedule s = evaluateSchedule(problem, r.impulses, 0.0);
    p.vinf = r.vinf;
    p.transferTime = s.transferTime;
    p.gravityLoss = s.gravityLoss;
    p.shortBurnOk = s.shortBurnOk;
    return p;
}

BurnCountPoint fromSchedule(const Schedule& s, Status status)
{
    BurnCountPoint p;
    p.burns = s.burnCount();
    p.status = status;
    p.gravityLoss = s.gravityLoss;
    p.transferTime = s.transferTime;
    p.shortBurnOk = s.shortBurnOk;
    return p;
}

void validateRequest(const EscapeProblem& problem, const FamiliesRequest& request)
{
    problem.validate();
    requireInRange("maximum number of burns", request.maxBurns, limits::minBurns, limits::maxBurns);
    requireInRange("scan points", request.scanPoints, limits::minFamilyScanPoints, limits::maxFamilyScanPoints);
    if (request.firstImpulseMax != 0.0)
        requireInRange("largest first impulse", request.firstImpulseMax, limits::minFirstImpulseScan,
                       limits::maxFirstImpulseOverEscapeSpeed * problem.escapeSpeed(), Quantity::Speed);
    for (double vinf : request.vinfs)
        requireInRange(Symbol::Vinf, vinf, limits::minVinf, limits::maxVinfOverEscapeSpeed * problem.escapeSpeed(), Quantity::Speed);
}

// The first-impulse span scanned: up to the request's largest first impulse (or Delta-V_Imax,
// within 1.05 (VE - V0)), from the lowest first impulse that escapes within maxBurns.
std::pair<double, double> scanSpan(const EscapeProblem& problem, const FamiliesRequest& request)
{
    const double gap = problem.escapeSpeed() - problem.parkingPerigeeSpeed();
    double hi = request.firstImpulseMax;
    if (hi == 0.0) {
        const ApproximateLimits limits0 = approximateLimits(problem, Target::fromVinf(0.0));
        hi = std::isfinite(limits0.maxImpulsePerBurn) ? std::min(limits0.maxImpulsePerBurn, 1.05 * gap) : 1.05 * gap;
    }
    const int maxBurns = request.maxBurns;
    // N is non-increasing in the first impulse: bisect.
    double lo = hi;
    if (burnsFrom(problem, hi, maxBurns) != 0) {
        double a = hi * 1e-6, b = hi;
        if (burnsFrom(problem, a, maxBurns) != 0)
            b = a;
        else
            for (int i = 0; i < 100; ++i) {
                const double m = 0.5 * (a + b);
                (burnsFrom(problem, m, maxBurns) != 0 ? b : a) = m;
            }
        lo = b;
    }
    return {lo, hi};
}

// The family boundaries in [lo, hi] (both ends included), ascending.
std::vector<double> familyEdges(const EscapeProblem& problem, double lo, double hi, int maxBurns)
{
    std::vector<double> edges{lo};
    const int coarse = 64;
    double prev = lo;
    int nPrev = burnsFrom(problem, lo, maxBurns);
    for (int i = 1; i <= coarse; ++i) {
        const double d = lo + (hi - lo) * i / coarse;
        const int n = burnsFrom(problem, d, maxBurns);
        findSteps(problem, prev, nPrev, d, n, maxBurns, edges, 0);
        prev = d;
        nPrev = n;
    }
    edges.push_back(hi);
    std::sort(edges.begin(), edges.end());
    // findSteps resolves a step to 1e-10 relative; two edges closer than that are one step.
    edges.erase(std::unique(edges.begin(), edges.end(),
                            [](double a, double b) { return std::abs(b - a) <= 1e-9 * std::max(1.0, std::abs(b)); }),
                edges.end());
    return edges;
}

// Each family between two edges sampled with a spacing that is fine at its V_inf = 0 end, where
// V_inf grows like the square root of the distance (Fig. 4.1's vertical tangents): first
// impulse = start + width s^2, s uniform. Sets data.cancelled when stopped.
void scanFamilies(const EscapeProblem& problem, const FamiliesRequest& request, double lo, double hi,
                  const std::function<bool()>& stop, FamiliesData& data)
{
    const std::vector<double> edges = familyEdges(problem, lo, hi, request.maxBurns);
    std::map<int, FamilyScanCurve> curves;
    for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
        if (stop()) {
            data.cancelled = true;
            break;
        }
        const double start = edges[e], end = edges[e + 1];
        const int count = std::max(24, static_cast<int>(std::lround(request.scanPoints * (end - start) / (hi - lo))));
        for (int i = 0; i <= count; ++i) {
            const double s = static_cast<double>(i) / count;
            double d = start + (end - start) * s * s;
            if (i == count && e + 2 < edges.size())
                d = std::nextafter(end, start); // stay inside this family at its upper end
            int burns = 0;
            const FamilyScanPoint p = scanPoint(problem, d, request.maxBurns, burns);
            if (burns == 0)
                continue;
            FamilyScanCurve& curve = curves[burns];
            curve.burns = burns;
            curve.points.push_back(p);
        }
    }
    for (auto& [burns, curve] : curves) {
        std::sort(curve.points.begin(), curve.points.end(), [](const auto& a, const auto& b) { return a.firstImpulse < b.firstImpulse; });
        // Samples closer than the edges' resolution are one point.
        curve.points.erase(std::unique(curve.points.begin(), curve.points.end(),
                                        [](const auto& a, const auto& b) {
                                            return std::abs(b.firstImpulse - a.firstImpulse) <= 1e-9 * std::max(1.0, std::abs(b.firstImpulse));
                                        }),
                           curve.points.end());
        data.scan.push_back(std::move(curve));
    }
}

// One V_inf's series: the time-open optimum and the approximate schedule for each N.
BurnCountSeries burnCountSeries(const EscapeProblem& problem, double vinf, int maxBurns, const std::function<bool()>& stop)
{
    BurnCountSeries series;
    series.vinf = vinf;
    const Target target = Target::fromVinf(vinf);
    for (int n = 1; n <= maxBurns && !stop(); ++n) {
        const ScheduleResult r = solveForTarget(problem, target, n, 0.0);
        if (r.schedule && (r.status == Status::Ok || r.status == Status::Infeasible))
            series.optimal.push_back(fromSchedule(*r.schedule, r.status));
    }
    const ApproximateLimits lim = approximateLimits(problem, target);
    const int top = std::min(maxBurns, lim.maxBurns.value_or(maxBurns));
    for (int n = 1; n <= top; ++n) {
        // Beyond the escape limit (3.1-12) the approximate schedule has no coasting orbits.
        if (lim.maxBurns && n > *lim.maxBurns)
            break;
        const Schedule s = approximateSchedule(problem, target, n);
        if (!s.escapeConstraintOk)
            continue;
        series.approximate.push_back(fromSchedule(s, s.feasible() ? Status::Ok : Status::Infeasible));
    }
    return series;
}

} // namespace

FamiliesData computeFamiliesData(const EscapeProblem& problem, const FamiliesRequest& request, const std::function<bool()>& cancelled)
{
    validateRequest(problem, request);
    const std::function<bool()> stop = [&]() { return cancelled && cancelled(); };
    FamiliesData data;
    data.maxBurnTime = problem.maxBurnTime();
    const auto [lo, hi] = scanSpan(problem, request);
    scanFamilies(problem, request, lo, hi, stop, data);
    for (double vinf : request.vinfs) {
        if (stop()) {
            data.cancelled = true;
            break;
        }
        data.byBurns.push_back(burnCountSeries(problem, vinf, request.maxBurns, stop));
    }
    return data;
}

} // namespace perigee
