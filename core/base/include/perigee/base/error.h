#pragma once

#include <stdexcept>
#include <string>

namespace perigee {

// The one exception type of the project: a broken precondition (a parameter outside its
// valid range, a malformed input). Expected outcomes such as "no schedule exists" are not
// exceptions; they come back as a result with a Status and a reason (see outcome.h).
class Error : public std::invalid_argument {
public:
    explicit Error(const std::string& what) : std::invalid_argument(what) {}
};

// Throws perigee::Error naming `parameter` and its valid range unless lo <= value <= hi
// and value is finite. `unit` is appended to the range in the message.
void requireInRange(const char* parameter, double value, double lo, double hi, const char* unit = "");
// Same, with an open lower bound: lo < value <= hi.
void requireAbove(const char* parameter, double value, double lo, double hi, const char* unit = "");
// Same with lo = 0: 0 < value <= hi.
void requirePositive(const char* parameter, double value, double hi, const char* unit = "");

} // namespace perigee
