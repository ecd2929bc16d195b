#include "perigee/base/error.h"
#include "perigee/base/outcome.h"

#include <cmath>
#include <sstream>

namespace perigee {

namespace {
Reason rangeMessage(const Reason& parameter, double value, double lo, double hi, const char* unit, bool openLow)
{
    std::ostringstream os;
    os.precision(6);
    os << " = " << value << (*unit ? " " : "") << unit << " is out of range: it must be "
       << (std::isfinite(value) ? "" : "a finite number ") << (openLow ? "> " : ">= ") << lo << " and <= " << hi
       << (*unit ? " " : "") << unit;
    return parameter + os.str();
}

bool inRange(double value, double lo, double hi, bool openLow)
{
    return std::isfinite(value) && (openLow ? value > lo : value >= lo) && value <= hi;
}
} // namespace

void requireInRange(const Reason& parameter, double value, double lo, double hi, const char* unit)
{
    if (!inRange(value, lo, hi, false))
        throw Error(rangeMessage(parameter, value, lo, hi, unit, false));
}

void requireAbove(const Reason& parameter, double value, double lo, double hi, const char* unit)
{
    if (!inRange(value, lo, hi, true))
        throw Error(rangeMessage(parameter, value, lo, hi, unit, true));
}

// The text-named checks build the parameter's Reason only when they throw.
void requireInRange(const char* parameter, double value, double lo, double hi, const char* unit)
{
    if (!inRange(value, lo, hi, false))
        throw Error(rangeMessage(parameter, value, lo, hi, unit, false));
}

void requireAbove(const char* parameter, double value, double lo, double hi, const char* unit)
{
    if (!inRange(value, lo, hi, true))
        throw Error(rangeMessage(parameter, value, lo, hi, unit, true));
}

void requirePositive(const char* parameter, double value, double hi, const char* unit)
{
    requireAbove(parameter, value, 0.0, hi, unit);
}

const char* statusName(Status status)
{
    switch (status) {
    case Status::Ok: return "ok";
    case Status::OutOfRange: return "out_of_range";
    case Status::Infeasible: return "infeasible";
    case Status::NoSolution: return "no_solution";
    case Status::NotConverged: return "not_converged";
    }
    return "unknown";
}

} // namespace perigee
