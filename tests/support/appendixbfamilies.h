#pragma once

#include "perigee/base/problem.h"
#include "perigee/singleton/families.h"

#include <vector>

// The N-burn families of the Appendix B case up to N = 10 (Singleton Figures 4.1-4.4): the data
// tests/core/test_families.cpp checks against the thesis and tests/plots/test_families_chart.cpp
// draws.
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

} // namespace perigee::familiestest
