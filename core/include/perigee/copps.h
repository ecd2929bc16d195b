#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

// Copps (1965), "Time to go and Delta-v": a pre-ignition estimate of burn time and delta-v
// including gravity-loss effects (a Riccati equation). Consistent units (SI at the edges).
namespace perigee {

struct CoppsInput {
    Eigen::Vector3d velocityToBeGained; // V_g at ignition, m/s
    Eigen::Vector3d bVector;            // b, 1/s * m/s = m/s^2  (dV_g/dt = b - a_T u)
    double massTimeConstant = 0.0;      // tau = m / |dm/dt| at ignition, s  (Copps eq. 14)
    double thrustAcceleration = 0.0;    // a_T at ignition, m/s^2

    // Throws perigee::Error when a_T <= 0, tau <= 0, |V_g| = 0 or a value is not finite.
    void validate() const;
};

struct CoppsEstimate {
    bool usable = false;    // the memo's third output V3 (true: "zero, data usable")
    std::string reason;     // why not, when not usable
    double burnTime = 0.0;  // s, Copps eq. (24)
    double deltaV = 0.0;    // m/s
};

CoppsEstimate estimateTimeToGo(const CoppsInput& input);

struct CoppsIntegrated {
    bool completed = false; // v_g reached 0
    std::string reason;
    double burnTime = 0.0;  // s
    double deltaV = 0.0;    // m/s, integral of a_T dt
};

// The "actual" burn: Copps eq. (4) integrated with a real constant-thrust engine,
// a_T(t) = a_T0 / (1 - t/tau), to v_g = 0.
CoppsIntegrated integrateCoppsBurn(const CoppsInput& input);

struct MeterSample {
    double time = 0.0;               // s since ignition
    double estimatedTimeToGo = 0.0;  // s, eq. (24) re-evaluated from the current v_g, a_T
    double trueTimeToGo = 0.0;       // s
    double estimatedDeltaV = 0.0;    // m/s remaining, estimate
    double trueDeltaV = 0.0;         // m/s remaining, truth
    double velocityToBeGained = 0.0; // |v_g|, m/s
};

// The Delta-v-remaining meter: the estimate re-evaluated along the integrated burn.
std::vector<MeterSample> deltaVRemainingMeter(const CoppsInput& input, int samples = 200);

} // namespace perigee
