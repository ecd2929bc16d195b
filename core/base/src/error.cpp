#include "perigee/base/error.h"
#include "perigee/base/outcome.h"

#include <cmath>

namespace perigee {

namespace {
// "<parameter> = <value> is out of range: it must be >= <lo> and <= <hi>", the numbers as
// amounts to six significant digits (as ostream's default precision wrote them).
Reason rangeMessage(const Reason& parameter, double value, double lo, double hi, Quantity quantity, bool openLow)
{
    constexpr int digits = 6;
    return parameter + " = " + significant(value, quantity, digits) + " is out of range: it must be " +
           (std::isfinite(value) ? "" : "a finite number ") + (openLow ? "> " : ">= ") + bare(significant(lo, quantity, digits)) +
           " and <= " + significant(hi, quantity, digits);
}

bool inRange(double value, double lo, double hi, bool openLow)
{
    return std::isfinite(value) && (openLow ? value > lo : value >= lo) && value <= hi;
}
} // namespace

void requireInRange(const Reason& parameter, double value, double lo, double hi, Quantity quantity)
{
    if (!inRange(value, lo, hi, false))
        throw Error(rangeMessage(parameter, value, lo, hi, quantity, false));
}

void requireAbove(const Reason& parameter, double value, double lo, double hi, Quantity quantity)
{
    if (!inRange(value, lo, hi, true))
        throw Error(rangeMessage(parameter, value, lo, hi, quantity, true));
}

// The text-named checks build the parameter's Reason only when they throw.
void requireInRange(const char* parameter, double value, double lo, double hi, Quantity quantity)
{
    if (!inRange(value, lo, hi, false))
        throw Error(rangeMessage(parameter, value, lo, hi, quantity, false));
}

void requireAbove(const char* parameter, double value, double lo, double hi, Quantity quantity)
{
    if (!inRange(value, lo, hi, true))
        throw Error(rangeMessage(parameter, value, lo, hi, quantity, true));
}

void requirePositive(const char* parameter, double value, double hi, Quantity quantity)
{
    requireAbove(parameter, value, 0.0, hi, quantity);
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
