#pragma once

#include "perigee/base/limits.h"
#include "perigee/base/problem.h"
#include "perigee/base/reason.h"
#include "perigee/singleton/model.h"

#include <Eigen/Core>

#include <string>
#include <vector>

// Copps (1965), "Time to go and Delta-v": a pre-ignition estimate of burn time and delta-v
// including gravity-loss effects (a Riccati equation). Consistent units (SI at the edges).
namespace perigee {

// Valid ranges of CoppsInput: perigee/limits.h.

struct CoppsInput {
    Eigen::Vector3d velocityToBeGained; // V_g at ignition, m/s
    Eigen::Vector3d bVector;            // b, m/s^2 (dV_g/dt = b - a_T u; b = C* V_g, C* 1/s)
    double massTimeConstant = 0.0;      // tau = m / |dm/dt| at ignition, s  (Copps eq. 14)
    double thrustAcceleration = 0.0;    // a_T at ignition, m/s^2

    // Throws perigee::Error naming the parameter and its valid range when a value is not
    // finite or out of range: |V_g| 1e-6 .. 1e8 m/s, |b| <= 1e6 m/s^2, tau 1e-6 .. 1e12 s,
    // a_T 1e-9 .. 1e6 m/s^2 (so a_T <= 0, tau <= 0 and V_g = 0 are refused).
    void validate() const;
};

struct CoppsEstimate {
    bool usable = false;    // the memo's third output V3 (true: "zero, data usable")
    Reason reason;          // why not, when not usable
    double burnTime = 0.0;  // s, Copps eq. (24) (0 when not usable)
    double deltaV = 0.0;    // m/s, a_T tau (exp(T/tau) - 1): the memo's a_T profile over T
    // Intermediate quantities of the memo, for display: K' (2) [1/s], K'' (3) [1/s],
    // lambda_1,2 (roots of 9) [1/s], omega (21) [1/s].
    double kPrime = 0.0;
    double kSecond = 0.0;
    double lambda1 = 0.0;
    double lambda2 = 0.0;
    double omega = 0.0;
};

// Copps eq. (24), evaluated in a form without the removable 0/0 at K'' = 0 (see .cpp).
// Throws perigee::Error on bad input (CoppsInput::validate); data for which no burn exists
// come back with usable = false and a reason.
CoppsEstimate estimateTimeToGo(const CoppsInput& input);

struct CoppsIntegrated {
    bool completed = false; // v_g reached 0
    Reason reason;
    double burnTime = 0.0;  // s
    double deltaV = 0.0;    // m/s, integral of a_T dt = -a_T0 tau ln(1 - T/tau)
};

// The "actual" burn: Copps eq. (4) integrated with a real constant-thrust engine,
// a_T(t) = a_T0 / (1 - t/tau), to v_g = 0 (Boost.Odeint dense output, TOMS 748 on it).
CoppsIntegrated integrateCoppsBurn(const CoppsInput& input);

struct MeterSample {
    double time = 0.0;               // s since ignition
    double estimatedTimeToGo = 0.0;  // s, eq. (24) re-evaluated from the current v_g, a_T
    double trueTimeToGo = 0.0;       // s
    double estimatedDeltaV = 0.0;    // m/s remaining, estimate
    double trueDeltaV = 0.0;         // m/s remaining, truth
    double velocityToBeGained = 0.0; // |v_g|, m/s
    bool usable = true;              // the estimate's V3 at this instant
};

// The Delta-v-remaining meter: the estimate re-evaluated along the integrated burn at
// `samples` instants from ignition to cut-off (inclusive), 2 .. 100000. Empty when the
// integrated burn does not complete. Throws perigee::Error on bad input.
std::vector<MeterSample> deltaVRemainingMeter(const CoppsInput& input, int samples = 200);

// Copps inputs at the ignition of burn `burnNumber` (1-based, clamped to 1..N) of a schedule (SI):
//  a_T = (F/m0) / (m_{k-1}/m0), the thrust acceleration at ignition (3.1-7);
//  tau = c / a_T, the mass time constant m/|dm/dt| of an engine with mass flow F/c (Copps 14);
//  V_g = Delta-V_Ik along the local horizontal (x): the impulse still to be gained;
//  b = K'' Delta-V_Ik along the radial (y), so K' = 0 and K'' = sqrt(6 C_inf) (3.1-3):
//      the rate that makes the memo's second-order loss, K''^2 dV Tb^2/6 for a linearly
//      falling v_g, equal Robbins' per-burn loss C_inf dV Tb^2 (3.1-2, f ~ 1).
// Throws perigee::Error for an invalid problem or a schedule without burns.
CoppsInput coppsInputForBurn(const EscapeProblem& problem, const Schedule& schedule, int burnNumber);

} // namespace perigee
