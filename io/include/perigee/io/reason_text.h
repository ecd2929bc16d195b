#pragma once

#include "perigee/base/reason.h"
#include "perigee/base/units.h"

#include <QString>

namespace perigee::io {

// A core reason as the CLI and every report print it: amounts in `units`, settings named by
// their CLI options ("--max-evaluations").
QString reasonText(const Reason& reason, UnitSystem units);

} // namespace perigee::io
