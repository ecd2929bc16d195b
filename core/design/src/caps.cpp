#include "caps.h"

#include "perigee/base/error.h"
#include "perigee/base/limits.h"

#include <algorithm>

namespace perigee::design {

namespace {

constexpr double tolerance = limits::designConstraintTolerance;

double highestIntermediateApogee(const DesignResult& result, int& burn)
{
    double highest = -1.0;
    for (std::size_t k = 0; k + 1 < result.burns.size(); ++k) {
        const std::optional<double>& a = result.burns[k].apogeeAltitude;
        const double value = a ? *a : std::numeric_limits<double>::infinity();
        if (value > highest) {
            highest = value;
            burn = static_cast<int>(k) + 1;
        }
    }
    return highest;
}

double longestBurn(const DesignResult& result, int& burn)
{
    double longest = 0.0;
    for (const DesignedBurn& b : result.burns)
        if (b.burnTime > longest) {
            longest = b.burnTime;
            burn = b.index;
        }
    return longest;
}

double lowestPerigee(const DesignResult& result)
{
    double lowest = std::numeric_limits<double>::infinity();
    for (const DesignedBurn& b : result.burns)
        lowest = std::min(lowest, b.minPerigeeAltitude);
    return lowest;
}

} // namespace

void checkCaps(const EscapeProblem& problem, const DesignOptions& options)
{
    if (options.totalTime && options.maxTotalTime)
        throw Error(Reason(Setting::TotalTime) + " and " + Reason(Setting::MaxTotalTime) + " exclude each other: give one");
    if (options.maxTotalTime)
        requireAbove(Setting::MaxTotalTime, *options.maxTotalTime, 0.0, limits::maxDuration, Quantity::Hours);
    if (options.maxBurnTime)
        requireAbove(Setting::MaxBurnTime, *options.maxBurnTime, 0.0, limits::maxDuration, Quantity::Time);
    if (options.maxApogeeAltitude) {
        const double top = problem.sphereOfInfluence > 0.0 ? problem.sphereOfInfluence : limits::maxApogeeRadius;
        requireAbove(Setting::MaxApogee, *options.maxApogeeAltitude, problem.parkingRadius - problem.bodyRadius,
                     top - problem.bodyRadius, Quantity::Distance);
    }
}

std::optional<double> apogeeCapAltitude(const EscapeProblem& problem, const DesignOptions& options)
{
    if (options.maxApogeeAltitude)
        return options.maxApogeeAltitude;
    if (problem.defaultMaxApogeeAltitude > 0.0)
        return problem.defaultMaxApogeeAltitude;
    if (problem.sphereOfInfluence > 0.0)
        return problem.sphereOfInfluence - problem.bodyRadius;
    return std::nullopt;
}

Reason capViolation(const EscapeProblem& problem, const DesignResult& result, const DesignOptions& options)
{
    const std::string attached = "; the best point so far is attached";
    int burn = 0;
    if (result.maxApogeeAltitude && result.burns.size() > 1) {
        const double highest = highestIntermediateApogee(result, burn);
        if (!(highest <= *result.maxApogeeAltitude * (1.0 + tolerance) + problem.bodyRadius * tolerance))
            return "the apogee after burn " + Reason(count(burn)) + " is at " + significant(highest, Quantity::Distance, 7) +
                   " altitude, above the cap of " + significant(*result.maxApogeeAltitude, Quantity::Distance, 7) + " (" +
                   Setting::MaxApogee + ")" + attached;
    }
    if (options.maxTotalTime && !(result.totalTime <= *options.maxTotalTime * (1.0 + tolerance)))
        return "the total time " + Reason(significant(result.totalTime, Quantity::Hours, 7)) + " is above the cap of " +
               significant(*options.maxTotalTime, Quantity::Hours, 7) + " (" + Setting::MaxTotalTime + ")" + attached;
    if (options.maxBurnTime) {
        const double longest = longestBurn(result, burn);
        if (!(longest <= *options.maxBurnTime * (1.0 + tolerance)))
            return "burn " + Reason(count(burn)) + " fires for " + significant(longest, Quantity::Time, 7) + ", above the cap of " +
                   significant(*options.maxBurnTime, Quantity::Time, 7) + " (" + Setting::MaxBurnTime + ")" + attached;
    }
    const double lowest = lowestPerigee(result);
    if (!(lowest >= result.perigeeFloorAltitude - tolerance * (problem.bodyRadius + result.perigeeFloorAltitude)))
        return "the osculating perigee falls to " + Reason(significant(lowest, Quantity::Distance, 7)) +
               " altitude, below the floor of " + significant(result.perigeeFloorAltitude, Quantity::Distance, 7) + " (" +
               Setting::PerigeeFloor + ")" + attached;
    return {};
}

std::vector<std::string> activeConstraints(const EscapeProblem& problem, const DesignResult& result, const DesignOptions& options)
{
    std::vector<std::string> out;
    int burn = 0;
    if (result.maxApogeeAltitude && result.burns.size() > 1 &&
        highestIntermediateApogee(result, burn) >= *result.maxApogeeAltitude * (1.0 - tolerance))
        out.emplace_back("max_apogee");
    if (options.maxTotalTime && result.totalTime >= *options.maxTotalTime * (1.0 - tolerance))
        out.emplace_back("max_total_time");
    if (options.totalTime)
        out.emplace_back("total_time");
    if (options.maxBurnTime && longestBurn(result, burn) >= *options.maxBurnTime * (1.0 - tolerance))
        out.emplace_back("max_burn_time");
    if (!result.burns.empty() &&
        lowestPerigee(result) <= result.perigeeFloorAltitude + tolerance * (problem.bodyRadius + result.perigeeFloorAltitude))
        out.emplace_back("perigee_floor");
    return out;
}

} // namespace perigee::design
