#pragma once

#include "perigee/base/problem.h"
#include "perigee/base/target.h"
#include "perigee/base/units.h"
#include "perigee/io/session.h"

#include <QString>

// The target orbit in the words and units of the workbench (no numerics: the apogee comes
// from core's finalOrbit).
namespace perigee::model {

// "km²/s²" | "ft²/s²"
QString c3UnitText(UnitSystem units);
// The value in the kind's terms: "5000 ft/s" (V∞; 0 for a bound C3), "-1.671 km²/s²" (C3),
// "384400 km" (apogee altitude; "escape" for C3 >= 0).
QString targetValueText(const EscapeProblem& problem, const Target& target, io::TargetKind kind, UnitSystem units);
// With its symbol: "V∞ = 5000 ft/s", "C3 = -1.671 km²/s²", "apogee 384400 km".
QString targetDescription(const EscapeProblem& problem, const Target& target, io::TargetKind kind, UnitSystem units);
// For a schedule or family, which carries C3 only: V∞ for an escape, C3 and apogee when bound.
QString targetTitle(const EscapeProblem& problem, double c3, UnitSystem units);

} // namespace perigee::model
