#pragma once

#include "arguments.h"

#include "perigee/singleton/solver.h"

namespace perigee::cli {

// The N-burn schedule to the target that schedule, verify and tgo act on: time-open, at
// --lambda, or at --transfer-time (lambda solved). NoAnswer when none exists.
ScheduleResult solveSchedule(const Context& context, const Target& target, int burns);

} // namespace perigee::cli
