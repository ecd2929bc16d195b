#include "perigee/model/settingsrules.h"

#include "perigee/base/error.h"
#include "perigee/base/target.h"
#include "perigee/base/units.h"
#include "perigee/model/workbenchmodel.h"
#include "perigee/singleton/opening.h"

#include <algorithm>

namespace perigee::model {

using io::ScheduleMode;
using io::TargetKind;
using io::WorkbenchSettings;

WorkbenchSettings withBody(WorkbenchSettings s, const CentralBody& body)
{
    s.bodyKey = body.key;
    s.gravitationalParameter = body.gravitationalParameter;
    s.bodyRadius = body.radius;
    s.parkingAltitude = body.defaultAltitude;
    s.parkingApogeeAltitude = 0.0; // the body's opening case is on its circle
    const WorkbenchSettings thesis = io::appendixBSettings();
    if (body.key == thesis.bodyKey) {
        // Singleton's Earth is his whole Appendix B case, engine included.
        s.thrustToWeight = thesis.thrustToWeight;
        s.specificImpulse = thesis.specificImpulse;
        s.targetKind = thesis.targetKind;
        s.vinf = thesis.vinf;
        s.c3 = thesis.c3;
        s.burns = thesis.burns;
        s.mode = ScheduleMode::TimeOpen;
        return s;
    }
    try {
        if (const auto opening = openingCase(s.problem(), WorkbenchModel::maxOfferedBurns)) {
            s.targetKind = TargetKind::Vinf;
            s.vinf = opening->vinf;
            s.c3 = Target::fromVinf(s.vinf).c3();
            s.burns = opening->burns;
            s.mode = ScheduleMode::TimeOpen;
        }
    } catch (const Error&) {
        // An engine the problem refuses: nothing opens, and the banner says why.
    }
    return s;
}

WorkbenchSettings withTargetValue(WorkbenchSettings s, double shownValue)
{
    switch (s.targetKind) {
    case TargetKind::Vinf:
        s.vinf = fromDisplay(s.units, Quantity::Speed, shownValue);
        s.c3 = Target::fromVinf(s.vinf).c3();
        break;
    case TargetKind::C3:
        s.c3 = fromDisplay(s.units, Quantity::C3, shownValue);
        s.vinf = Target::fromC3(s.c3).vinf().value_or(0.0);
        break;
    case TargetKind::Apogee:
        s.c3 = Target::fromApogeeRadius(s.problem(), s.bodyRadius + fromDisplay(s.units, Quantity::Distance, shownValue)).c3();
        s.vinf = 0.0;
        break;
    }
    return s;
}

WorkbenchSettings withTargetKind(WorkbenchSettings s, TargetKind kind)
{
    const Target current = s.target();
    s.targetKind = kind;
    if (kind == TargetKind::Vinf) {
        s.vinf = current.vinf().value_or(0.0);
        s.c3 = Target::fromVinf(s.vinf).c3();
    } else if (kind == TargetKind::Apogee && !current.isBound()) {
        s.c3 = Target::fromApogeeRadius(s.problem(), 10.0 * s.parkingRadius()).c3();
        s.vinf = 0.0;
    } else {
        s.c3 = current.c3();
    }
    return s;
}

WorkbenchSettings withMode(WorkbenchSettings s, ScheduleMode mode, const WorkbenchResults& shown)
{
    if (mode == ScheduleMode::FixedLambda && s.mode == ScheduleMode::TimeOpen)
        s.lambda = 0.0;
    if (mode == ScheduleMode::FixedLambda && s.mode == ScheduleMode::FixedTransferTime && shown.scheduleOk)
        s.lambda = shown.solvedLambda;
    if (mode == ScheduleMode::FixedTransferTime && s.mode != mode && shown.scheduleOk && shown.schedule.schedule
        && shown.schedule.schedule->transferTime > 0.0)
        s.transferTime = shown.schedule.schedule->transferTime;
    s.mode = mode;
    return s;
}

WorkbenchSettings withTradeoffMinBurns(WorkbenchSettings s, int burns)
{
    s.tradeoffMinBurns = burns;
    s.tradeoffMaxBurns = std::max(s.tradeoffMaxBurns, burns);
    return s;
}

WorkbenchSettings withTradeoffMaxBurns(WorkbenchSettings s, int burns)
{
    s.tradeoffMaxBurns = burns;
    s.tradeoffMinBurns = std::min(s.tradeoffMinBurns, burns);
    return s;
}

} // namespace perigee::model
