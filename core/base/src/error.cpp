#include "perigee/base/error.h"
#include "perigee/base/outcome.h"

#include <cmath>
#include <sstream>

namespace perigee {

namespace {
std::string rangeMessage(const char* parameter, double value, double lo, double hi, const char* unit, bool openLow)
{
    std::ostringstream os;
    os.precision(6);
    os << parameter << " = " << value << (*unit ? " " : "") << unit << " is out of range: it must be "
       << (std::isfinite(value) ? "" : "a finite number ") << (openLow ? "> " : ">= ") << lo << " and <= " << hi
       << (*unit ? " " : "") << unit;
    return os.str();
}
} // namespace

void requireInRange(const char* parameter, double value, double lo, double hi, const char* unit)
{
    if (!std::isfinite(value) || value < lo || value > hi)
        throw Error(rangeMessage(parameter, value, lo, hi, unit, false));
}

void requireAbove(const char* parameter, double value, double lo, double hi, const char* unit)
{
    if (!std::isfinite(value) || value <= lo || value > hi)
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
