#include "perigee/model/burnsinfo.h"

#include "perigee/base/units.h"
#include "perigee/model/workbenchmodel.h"
#include "perigee/singleton/solver.h"

#include <algorithm>

namespace perigee::model {

namespace {

constexpr int maxBurns = WorkbenchModel::maxOfferedBurns;

QString hours(const io::WorkbenchSettings& s)
{
    return QString::number(toDisplay(s.units, Quantity::Hours, s.transferTime), 'g', 4);
}

// Every N offered when none serves, and the current one.
void offerAll(BurnsOffer& offer, int burns)
{
    offer.minBurns = offer.typedMinBurns = std::min(1, burns);
    offer.maxBurns = offer.typedMaxBurns = std::max(maxBurns, burns);
}

void offerRange(BurnsOffer& offer, int lo, int hi, int burns)
{
    offer.minBurns = std::min(lo, burns);
    offer.maxBurns = std::max(hi, burns);
    offer.typedMinBurns = 1;
    offer.typedMaxBurns = maxBurns;
}

} // namespace

BurnsOffer burnsOffer(const WorkbenchResults& r, const io::WorkbenchSettings& s)
{
    BurnsOffer offer;
    const bool timed = s.mode == io::ScheduleMode::FixedTransferTime;
    if (timed && r.best && !r.transferTimeBurns.empty()) {
        offerRange(offer, r.transferTimeBurns.front(), r.transferTimeBurns.back(), s.burns);
        offer.text = QStringLiteral("T_s = %1 h is met with every burn short by N = %2 to %3")
                         .arg(hours(s)).arg(r.transferTimeBurns.front()).arg(r.transferTimeBurns.back());
        if (r.best->ok())
            offer.text += QStringLiteral("; least loss: N = %1 (\u0394V* = %2 %3).")
                              .arg(r.best->burns)
                              .arg(QString::number(toDisplay(s.units, Quantity::Speed, r.best->best.schedule->gravityLoss), 'f', 2),
                                   QString::fromLatin1(unitName(s.units, Quantity::Speed)));
    } else if (timed && r.best) {
        offerAll(offer, s.burns);
        offer.text = QStringLiteral("No N from %1 to %2 meets T_s = %3 h with every burn short.")
                         .arg(r.targetBurns.front()).arg(r.targetBurns.back()).arg(hours(s));
        offer.warning = true;
    } else if (!r.availableBurns.empty()) {
        offerRange(offer, r.availableBurns.front(), r.availableBurns.back(), s.burns);
        const Target target = s.target();
        for (int n : r.availableBurns)
            if (shortBurnAt(r.ranges[static_cast<std::size_t>(n - 1)], target)) {
                offer.shortMinBurns = offer.shortMinBurns ? offer.shortMinBurns : n;
                offer.shortMaxBurns = n;
            }
        offer.text = QStringLiteral("Schedules exist for N = %1 to %2").arg(r.availableBurns.front()).arg(r.availableBurns.back());
        offer.text += offer.shortMinBurns
            ? QStringLiteral("; every burn is short (< Tb_max) for N = %1 to %2.").arg(offer.shortMinBurns).arg(offer.shortMaxBurns)
            : QStringLiteral("; none keeps every burn below Tb_max.");
    } else {
        offerAll(offer, s.burns);
        offer.text = r.inputsValid ? QStringLiteral("No N has a schedule: %1.").arg(r.burnsReason) : r.inputError;
        offer.warning = true;
    }
    return offer;
}

} // namespace perigee::model
