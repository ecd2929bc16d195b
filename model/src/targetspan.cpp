#include "perigee/model/targetspan.h"

#include "perigee/base/error.h"
#include "perigee/base/target.h"

#include <algorithm>
#include <cmath>

namespace perigee::model {

namespace {

// The largest C3 any offered N reaches with every burn short, or with any burns when none
// does; -inf when no N reaches any target.
double reachC3(const std::vector<FamilyRange>& ranges)
{
    double reach = -HUGE_VAL, shortReach = -HUGE_VAL;
    for (const auto& fr : ranges)
        if (fr.exists || fr.reachesBound) {
            reach = std::max(reach, fr.maxC3);
            if (fr.maxC3ShortBurn)
                shortReach = std::max(shortReach, *fr.maxC3ShortBurn);
        }
    return shortReach > -HUGE_VAL ? shortReach : reach;
}

TargetSpan c3Span(double reach, const io::WorkbenchSettings& s)
{
    const EscapeProblem p = s.problem();
    double lo = 0.0, hi = 0.0;
    try {
        lo = 0.999 * minTargetC3(p);
        hi = reach > -HUGE_VAL ? std::min(reach, maxTargetC3(p)) : maxTargetC3(p);
    } catch (const Error&) {
        // A problem core refuses: the banner says why; the slider spans the current value.
    }
    double typedHi = hi;
    try {
        typedHi = maxTargetC3(p);
    } catch (const Error&) {
    }
    return {Quantity::C3, std::min(lo, s.c3), std::max(hi, s.c3), std::min(lo, s.c3), typedHi, s.c3};
}

} // namespace

TargetSpan targetSpan(const std::vector<FamilyRange>& ranges, const io::WorkbenchSettings& s)
{
    const double reach = reachC3(ranges);
    switch (s.targetKind) {
    case io::TargetKind::Vinf: {
        const double top = reach > 0.0 ? std::min(maxSliderVinf, Target::fromC3(reach).vinf().value_or(maxSliderVinf)) : maxSliderVinf;
        return {Quantity::Speed, 0.0, std::max(top, s.vinf), 0.0, limits::maxVinfOverEscapeSpeed * s.problem().escapeSpeed(), s.vinf};
    }
    case io::TargetKind::C3:
        return c3Span(reach, s);
    case io::TargetKind::Apogee: {
        double altitude = s.parkingAltitude;
        if (const auto orbit = finalOrbit(s.problem(), s.target()))
            altitude = orbit->apogeeRadius - s.bodyRadius;
        TargetSpan span;
        span.quantity = Quantity::Distance;
        span.sliderMin = std::min(s.parkingAltitude + 1.0e3, altitude);
        span.sliderMax = std::max(1.0e3 * s.parkingRadius(), altitude);
        span.value = altitude;
        return span;
    }
    }
    return {};
}

} // namespace perigee::model
