#pragma once

#include "perigee/base/reason.h"
#include "perigee/base/units.h"

#include <QString>

namespace perigee::model {

// A core reason as the workbench shows it: amounts in the user's units, symbols in Unicode
// (V∞, λ), each setting by the control that sets it; a setting the workbench has no control for
// (the evaluation budget, the design's steering order) keeps its CLI option name, which is where
// the user can set it.
QString reasonText(const Reason& reason, UnitSystem units);
// The same, with the design's total-time cap named as the Required transfer time T_s control:
// for a design the workbench asks within T_s.
QString reasonTextWithinTransferTime(const Reason& reason, UnitSystem units);

} // namespace perigee::model
