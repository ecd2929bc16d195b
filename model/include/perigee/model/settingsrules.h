#pragma once

#include "perigee/base/problem.h"
#include "perigee/io/session.h"

// The rules an edit of the workbench's settings follows: each takes the settings before the
// edit and returns them after it. No widgets: the parameter panel calls these and pushes the
// result; tests call them directly.
namespace perigee::model {

struct WorkbenchResults;

// A central body chosen: its mu, radius and default altitude (a circular parking orbit),
// opening on a feasible case for it. Singleton's own Earth opens on his Appendix B request;
// any other body keeps the engine and opens on core's openingCase (V_inf and N, time-open).
// An engine the problem refuses keeps the target, N and mode (the banner says why).
io::WorkbenchSettings withBody(io::WorkbenchSettings settings, const CentralBody& body);

// The target control's value, in settings.units and in the terms of settings.targetKind: a
// V_inf (speed), a C3 (energy) or an apogee altitude (distance above the body). V_inf and C3
// are kept consistent: C3 = V_inf^2; a bound C3 has V_inf 0.
io::WorkbenchSettings withTargetValue(io::WorkbenchSettings settings, double shownValue);

// The same target in the new kind's terms where it has them: a V_inf asked for as a C3 is
// V_inf^2; a bound C3 asked for as a V_inf is 0 (parabolic); an escape asked for as an apogee
// becomes the ellipse reaching ten parking radii.
io::WorkbenchSettings withTargetKind(io::WorkbenchSettings settings, io::TargetKind kind);

// A mode switch keeps the schedule on screen where it can: fixed lambda starts at the current
// lambda (0 from time-open, the solved one from required-T_s mode, when `shown` holds a valid
// schedule), and required-T_s mode requires the shown schedule's transfer time.
io::WorkbenchSettings withMode(io::WorkbenchSettings settings, io::ScheduleMode mode, const WorkbenchResults& shown);

// The tradeoff plot's N range, from its lower or its upper end: the other end follows so that
// the range never inverts.
io::WorkbenchSettings withTradeoffMinBurns(io::WorkbenchSettings settings, int burns);
io::WorkbenchSettings withTradeoffMaxBurns(io::WorkbenchSettings settings, int burns);

} // namespace perigee::model
