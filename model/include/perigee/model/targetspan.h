#pragma once

#include "perigee/base/units.h"
#include "perigee/io/session.h"
#include "perigee/singleton/solver.h"

#include <limits>
#include <vector>

namespace perigee::model {

// What the target control spans, SI, in the terms of settings.targetKind: a V_inf (Speed), a
// C3 (C3) or an apogee altitude above the body (Distance). The slider spans what the offered N
// reach with every burn short (any burns when none does), and always the current value; typing
// may go on to [typedMin, typedMax] (NaN: the slider's span).
struct TargetSpan {
    Quantity quantity = Quantity::Speed;
    double sliderMin = 0.0;
    double sliderMax = 0.0;
    double typedMin = std::numeric_limits<double>::quiet_NaN();
    double typedMax = std::numeric_limits<double>::quiet_NaN();
    double value = 0.0;
};

// The slider's V_inf span when no N reaches an escape, m/s.
inline constexpr double maxSliderVinf = 15000.0;

// `ranges`: familyRange for the offered N (WorkbenchResults::ranges).
TargetSpan targetSpan(const std::vector<FamilyRange>& ranges, const io::WorkbenchSettings& settings);

} // namespace perigee::model
