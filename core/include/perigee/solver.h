#pragma once

#include "perigee/model.h"
#include "perigee/outcome.h"

#include <optional>
#include <string>
#include <vector>

// Optimal N-burn schedules for a required excess speed: Singleton (1971) section 3.2 and
// Appendix C.3/C.4, solved without user starting values. All SI (m/s, m, s).
namespace perigee {

// The part of one N-burn family (fixed N and lambda) that the recursion (3.2-19) reaches:
// the first-impulse interval over which it escapes in exactly N burns, and the excess speeds
// reached over it.
struct FamilyRange {
    int burns = 0;
    double lambda = 0.0;            // m
    bool exists = false;            // some first impulse gives exactly N burns
    double firstImpulseMin = 0.0;   // m/s
    double firstImpulseMax = 0.0;   // m/s
    double minVinf = 0.0;           // m/s (0 when the family reaches parabolic escape)
    double maxVinf = 0.0;           // m/s
    // Excess-speed range over which every burn also meets the short-burn limit (3.1-11);
    // empty when no schedule of the family does.
    std::optional<double> minVinfShortBurn;
    std::optional<double> maxVinfShortBurn;
};

FamilyRange familyRange(const EscapeProblem& problem, int burns, double lambda = 0.0);

// One schedule meeting the request, with why it was or was not the one returned.
struct ScheduleCandidate {
    double firstImpulse = 0.0;      // m/s
    Schedule schedule;
    bool chosen = false;
    std::string note;               // e.g. "lowest gravity loss of 2 solutions"
};

struct ScheduleResult {
    Status status = Status::NoSolution;
    std::string reason;             // human-readable; empty when Ok
    // The returned schedule. Present when Ok, and also when Infeasible (it exists but breaks
    // the short-burn limit), so that callers can show it dimmed.
    std::optional<Schedule> schedule;
    std::vector<ScheduleCandidate> candidates; // every solution found, the returned one marked
    int iterations = 0;
    bool ok() const { return status == Status::Ok; }
};

// Time-open (lambda = 0) or fixed-lambda schedule of exactly `burns` burns reaching vinf
// [m/s], Appendix C.3 made robust: brackets every root of V_inf(dV1) - vinf over the family's
// first-impulse interval and refines each with Boost.Math TOMS 748.
ScheduleResult solveForVinf(const EscapeProblem& problem, double vinf, int burns, double lambda = 0.0);

// Time-fixed schedule reaching vinf [m/s] in `burns` burns with total coast time
// transferTime [s], Appendix C.4 made robust: the V_inf-constrained curve is parametrised by
// dV1 (monotone along the curve), and T_s(dV1) is solved by bracketing.
ScheduleResult solveForTransferTime(const EscapeProblem& problem, double vinf, int burns, double transferTime);

} // namespace perigee
