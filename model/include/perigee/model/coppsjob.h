#pragma once

#include "perigee/base/reason.h"
#include "perigee/copps/copps.h"

#include <QString>

#include <vector>

namespace perigee::model {

// The Copps panel's answer for one input: the memo's estimate, the integrated burn and the
// Delta-v-remaining meter; or, for an input core refuses, why.
struct CoppsAnswer {
    Reason error;                   // as perigee::Error said it; empty when the rest is valid
    CoppsEstimate estimate;
    CoppsIntegrated integrated;
    std::vector<MeterSample> meter;
};

// Integrates the burn three times (integrateCoppsBurn, and twice for the meter): the panel
// calls this on a BackgroundJob.
CoppsAnswer computeCopps(const CoppsInput& input, int meterSamples);

} // namespace perigee::model
