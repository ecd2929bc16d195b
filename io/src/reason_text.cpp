#include "perigee/io/reason_text.h"

#include "format.h"

namespace perigee::io {

QString reasonText(const Reason& reason, UnitSystem units) { return format::reasonText(reason, units); }

} // namespace perigee::io
