#pragma once

#include "perigee/base/reason.h"

#include <memory>
#include <stdexcept>
#include <string>

namespace perigee {

// The one exception type of the project: a broken precondition (a parameter outside its
// valid range, a malformed input). Expected outcomes such as "no schedule exists" are not
// exceptions; they come back as a result with a Status and a reason (see outcome.h).
class Error : public std::invalid_argument {
public:
    explicit Error(const std::string& what) : Error(Reason(what)) {}
    explicit Error(const char* what) : Error(Reason(what)) {}
    // what() is the message as core spells it (Reason::text); message() keeps its pieces, so an
    // edge can write its symbols its own way.
    explicit Error(const Reason& message)
        : std::invalid_argument(message.text()), m_message(std::make_shared<const Reason>(message))
    {
    }
    const Reason& message() const { return *m_message; }

private:
    std::shared_ptr<const Reason> m_message; // shared: copying an exception must not throw
};

// Throws perigee::Error naming `parameter` and its valid range unless lo <= value <= hi
// and value is finite. The value and the bounds are SI amounts of `quantity`, so the edge that
// catches the error writes them in the user's units (Error::message()).
void requireInRange(const char* parameter, double value, double lo, double hi, Quantity quantity = Quantity::Dimensionless);
// Same, with an open lower bound: lo < value <= hi.
void requireAbove(const char* parameter, double value, double lo, double hi, Quantity quantity = Quantity::Dimensionless);
// Same with lo = 0: 0 < value <= hi.
void requirePositive(const char* parameter, double value, double hi, Quantity quantity = Quantity::Dimensionless);
// The same checks for a parameter named with a symbol (Symbol::Vinf, "recursion " + Symbol::Lambda)
// or a setting.
void requireInRange(const Reason& parameter, double value, double lo, double hi, Quantity quantity = Quantity::Dimensionless);
void requireAbove(const Reason& parameter, double value, double lo, double hi, Quantity quantity = Quantity::Dimensionless);

} // namespace perigee
