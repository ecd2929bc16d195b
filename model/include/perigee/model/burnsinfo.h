#pragma once

#include "perigee/io/session.h"

#include <QString>

namespace perigee::model {

struct WorkbenchResults;

// What the burns control offers and the line beneath it says. The slider spans the N with a
// schedule (in required-T_s mode those that also meet T_s with every burn short), always
// holding the current N so it is never clamped; typing may go on to [typedMinBurns,
// typedMaxBurns]. The line names those N and, of them, the N whose schedule to the target
// keeps every burn short (3.1-11), core's shortBurnAt for the target as stated (V_inf, C3 or
// apogee).
struct BurnsOffer {
    int minBurns = 1;
    int maxBurns = 1;
    int typedMinBurns = 1;
    int typedMaxBurns = 1;
    // The short-burn N named in the line (0, 0 when none or not applicable).
    int shortMinBurns = 0;
    int shortMaxBurns = 0;
    QString text;
    bool warning = false; // the line says no N serves
};

BurnsOffer burnsOffer(const WorkbenchResults& results, const io::WorkbenchSettings& settings);

} // namespace perigee::model
