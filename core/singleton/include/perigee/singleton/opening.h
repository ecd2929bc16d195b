#pragma once

#include "perigee/base/limits.h"
#include "perigee/base/problem.h"

#include <optional>

// A case to open a problem on: what the workbench shows first when a body preset is chosen.
namespace perigee {

struct OpeningCase {
    double vinf = 0.0; // m/s
    int burns = 0;     // N
};

// The excess speed of Singleton's Appendix B case relative to the escape speed at its parking
// radius: 5000 ft/s at 100 mi above his Earth is 0.138 VE.
inline constexpr double openingVinfOverEscapeSpeed = 0.138;

// V_inf = openingVinfOverEscapeSpeed VE (or, when no N reaches it with every burn short, a
// smaller fraction: 1/2, 1/4, 1/8 of it) and the fewest burns N in [1, maxBurns] whose time-open
// schedule is Ok there (every burn short, 3.1-11). Empty when none is. Throws perigee::Error
// for an invalid problem.
std::optional<OpeningCase> openingCase(const EscapeProblem& problem, int maxBurns = limits::defaultMaxBurns);

} // namespace perigee
