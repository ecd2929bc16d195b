#pragma once
// The design's start points: the tangent baseline (burns 1..N-1 of T/N each, centroids at
// perigee) with its pitch fitted to the flown flight-path angle, and Singleton's time-open
// schedule flown with the primer law where it holds. The better one starts the NLP.
#include "controls.h"
#include "shooting.h"

#include <string>
#include <vector>

namespace perigee::design {

struct WarmStart {
    std::vector<BurnControl> controls; // scaled
    Shot shot;                         // of `controls`, pitch-programmed
    std::vector<double> scales;        // each burn's pitchTimeScale
    Reason failure;                    // not empty: no tangent-steered start exists
};

// The tangent start (result.start, tangentLoss and tangentRespectsFloor set): burns of the
// rocket equation's time `rocketTime` for Delta-V_I = `impulse` (scaled).
WarmStart tangentStart(Context& ctx, int burns, int order, double rocketTime, double impulse, const ScaledUnits& units,
                       DesignResult& result);

// Replaces `start` by Singleton's schedule with the primer law when that flies and loses less
// (result.start = "singleton"); sets result.robbinsLoss and verifyLoss where his schedule holds.
void trySingletonStart(Context& ctx, const EscapeProblem& problem, const Target& target, int burns, int order,
                       const ScaledUnits& units, DesignResult& result, WarmStart& start);

// Replaces `start` by the controls of `design` (an SI design of ctx's N burns, its pitch of
// degree `order`) where they fly (result.start = "warm"); false, `start` kept, where they do not.
bool tryDesignStart(Context& ctx, const DesignResult& design, int order, const ScaledUnits& units, DesignResult& result,
                    WarmStart& start);

} // namespace perigee::design
