#include "perigee/model/whichn.h"

#include "perigee/base/limits.h"

#include <algorithm>
#include <cmath>

namespace perigee::model {

namespace {

// The highest apogee of the schedule's coasts, as an altitude: each coast starts at perigee R
// (Singleton's burns are centred there), so its apogee radius is 2a - R.
std::optional<double> highestCoastApogee(const EscapeProblem& problem, const Schedule& schedule)
{
    std::optional<double> highest;
    for (const Coast& coast : schedule.coasts)
        highest = std::max(highest.value_or(-HUGE_VAL), 2.0 * coast.semiMajorAxis - problem.parkingRadius - problem.bodyRadius);
    return highest;
}

// The highest apogee after burns 1..N-1 (those the vehicle coasts on) and the longest burn.
void fillDesign(io::WhichNRow& row, const DesignSweepPoint& point)
{
    row.designError = QString::fromStdString(point.error.text());
    if (!point.error.empty())
        return;
    const DesignResult& d = point.design;
    row.designStatus = d.status;
    for (const std::string& name : d.activeConstraints)
        row.binding << QString::fromStdString(name);
    if (d.burns.empty())
        return;
    row.designLoss = d.gravityLoss;
    row.designTotalTime = d.totalTime;
    for (const DesignedBurn& b : d.burns) {
        row.longestBurn = std::max(row.longestBurn.value_or(0.0), b.burnTime);
        if (b.index < d.burnCount && b.apogeeAltitude)
            row.designApogeeAltitude = std::max(row.designApogeeAltitude.value_or(-HUGE_VAL), *b.apogeeAltitude);
    }
}

unsigned apogeeFlags(const std::optional<double>& apogee, const io::WhichNTable& table, unsigned beyondSphere, unsigned overCap)
{
    if (!apogee)
        return 0;
    if (table.sphereAltitude && *apogee > *table.sphereAltitude)
        return beyondSphere;
    // The cap holds to limits::designConstraintTolerance, as core checks it.
    if (table.apogeeCap && *apogee > *table.apogeeCap * (1.0 + limits::designConstraintTolerance))
        return overCap;
    return 0;
}

// The design's apogee cap: the one the designs applied, else the body's default, else none.
std::optional<double> apogeeCapOf(const EscapeProblem& problem, const std::map<int, DesignSweepPoint>& points)
{
    for (const auto& [n, point] : points)
        if (point.error.empty())
            return point.design.maxApogeeAltitude;
    if (problem.defaultMaxApogeeAltitude > 0.0)
        return problem.defaultMaxApogeeAltitude;
    if (problem.sphereOfInfluence > 0.0)
        return problem.sphereOfInfluence - problem.bodyRadius;
    return std::nullopt;
}

} // namespace

io::WhichNTable whichNTable(const WorkbenchResults& results, const std::map<int, DesignSweepPoint>& points, int minBurns, int maxBurns)
{
    io::WhichNTable table;
    const EscapeProblem& problem = results.problem;
    if (problem.sphereOfInfluence > 0.0)
        table.sphereAltitude = problem.sphereOfInfluence - problem.bodyRadius;
    table.apogeeCap = apogeeCapOf(problem, points);
    const std::optional<BestResult>& best = results.best;
    if (results.settings.mode == ScheduleMode::FixedTransferTime) {
        table.requiredTransferTime = results.settings.transferTime;
        if (best && best->ok() && best->best.schedule) {
            table.bestBurns = best->burns;
            table.bestLoss = best->best.schedule->gravityLoss;
        }
    }
    for (int n = minBurns; n <= maxBurns; ++n) {
        io::WhichNRow row;
        row.burns = n;
        if (const auto it = points.find(n); it != points.end()) {
            const DesignSweepPoint& point = it->second;
            if (const auto& s = point.singletonSchedule) {
                row.singletonLoss = s->gravityLoss;
                row.singletonTransferTime = s->transferTime;
                row.singletonApogeeAltitude = highestCoastApogee(problem, *s);
                row.singletonShortBurnOk = s->shortBurnOk;
            }
            fillDesign(row, point);
        }
        if (table.requiredTransferTime && best) {
            for (const BestCandidate& c : best->candidates)
                if (c.burns == n && c.status == Status::Ok)
                    row.timedLoss = c.gravityLoss;
            row.best = table.bestBurns == n;
        }
        row.flags = apogeeFlags(row.singletonApogeeAltitude, table, io::SingletonApogeeBeyondSphere, io::SingletonApogeeOverCap) |
                    apogeeFlags(row.designApogeeAltitude, table, io::DesignApogeeBeyondSphere, io::DesignApogeeOverCap);
        table.rows.push_back(std::move(row));
    }
    return table;
}

} // namespace perigee::model
