#pragma once
// The design's controls: each burn's BurnControl (in scaled units inside the design), the
// decision vector the NLP sees, and the least-squares pitch fit of a flown burn.
#include "perigee/astro/scaled.h"
#include "perigee/design/design.h"

#include <cstddef>
#include <utility>
#include <vector>

namespace perigee::design {

// The decision vector: per burn [ignitionOffset (k > 1)] [burnTime (k < N)] pitch[0..order].
struct Layout {
    int burns = 0;
    int order = 0;
    std::vector<double> pitchScales;

    int size() const { return burns * (order + 1) + 2 * (burns - 1); }
    // The burn whose control variable j is.
    std::size_t burnOf(int j) const;
    std::vector<double> pack(const std::vector<BurnControl>& controls) const;
    std::vector<BurnControl> unpack(const double* x) const;
};

// Least-squares polynomial in s = 2 t/L - 1 through the samples (t, angle).
std::vector<double> fitPitch(const std::vector<std::pair<double, double>>& samples, double scale, int order);

// SI controls in scaled units, and back.
std::vector<BurnControl> scaledControls(const std::vector<BurnControl>& controls, const ScaledUnits& units);
BurnControl siControl(const BurnControl& control, const ScaledUnits& units);

} // namespace perigee::design
