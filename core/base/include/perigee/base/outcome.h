#pragma once

#include <string>

namespace perigee {

// Status of an expected outcome (odeint / LabPlot style): the computation ran, and this is
// what it found. Ok means the attached value is valid; anything else carries a reason.
enum class Status {
    Ok,
    OutOfRange,   // the request lies outside what this N-burn family can reach
    Infeasible,   // a schedule exists but breaks a constraint (short-burn, escape)
    NoSolution,   // the recursion cannot produce a schedule here (negative radicand, ...)
    NotConverged, // an iteration stopped before meeting its tolerance
};

// "ok", "out_of_range", ... The enum-to-text functions of Perigee are named xxxName, not
// toString: QTest's QCOMPARE finds a toString by ADL and delete[]s the char* it returns.
const char* statusName(Status status);

} // namespace perigee
