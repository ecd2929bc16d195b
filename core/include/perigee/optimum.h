#pragma once

#include "perigee/solver.h"

#include <optional>
#include <vector>

// The exact first-order conditions and the true optimum: Singleton (1971) (3.2-13) and
// Appendix C.5, with Eigen. All SI.
namespace perigee {

struct ExactSolution {
    Status status = Status::NoSolution;
    std::string reason;
    std::vector<double> impulses;   // m/s
    Schedule schedule;              // evaluated with exact burn times and f_k
    double residualNorm = 0.0;      // max |F_i| of the system solved, in its own units (see .cpp)
    int iterations = 0;
    double maxImpulseDifference = 0.0; // max_k |dV_k - dV_k(recursion)|, m/s
    double gravityLossDifference = 0.0; // loss - loss(recursion), m/s
};

struct OptimumReport {
    ScheduleResult recursion;       // the (3.2-19) schedule the others start from
    // (3.2-13) for i = 1..N-1 with (3.2-14), solved as the N-dimensional system of C.5 by
    // Newton with a line search (Eigen), multiplier fixed to the recursion's lambda.
    ExactSolution firstOrder;
    // Minimum of the exact cost C_inf sum dV f Tb^2 (exact Tb, exact f) subject to
    // sum dV = Delta-V_I and, when given, T_s = transferTime.
    ExactSolution trueOptimum;
};

OptimumReport solveOptimum(const EscapeProblem& problem, double vinf, int burns, std::optional<double> transferTime = std::nullopt);

} // namespace perigee
