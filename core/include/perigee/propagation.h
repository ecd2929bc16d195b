#pragma once

#include "perigee/model.h"
#include "perigee/outcome.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

// Finite-burn truth: the integrated trajectory of a schedule in a two-body field with a
// constant-thrust engine (thrust F, mass flow F/c). Burns integrated with Boost.Odeint,
// coasts by Kepler's solution. All SI: m, m/s, s, kg-free (mass as fraction of m0).
namespace perigee {

enum class SteeringLaw {
    Primer,   // along the primer vector, rotating at |lambda-dot| (2.3-7) through the centroid
    Tangent,  // along the velocity
    Inertial, // fixed in inertial space: the local horizontal at the centroid
};

const char* toString(SteeringLaw law);              // "primer" | "tangent" | "inertial"
SteeringLaw steeringLawFromString(const std::string& text); // throws perigee::Error

struct PropagationOptions {
    SteeringLaw steering = SteeringLaw::Primer;
    double relativeTolerance = 1e-10; // odeint error-checker relative tolerance
    double absoluteTolerance = 1e-6;  // m and m/s scaled (see .cpp)
    bool sampleCoasts = true;         // report Kepler coast samples to the observer
    int samplesPerCoast = 200;
};

// One state of the trajectory, as the observer receives it.
struct TrajectorySample {
    double time = 0.0;                 // s from the start of burn 1
    Eigen::Vector3d position;          // m, body-centred inertial; z = 0 when planar
    Eigen::Vector3d velocity;          // m/s
    double massFraction = 1.0;         // m/m0
    bool thrusting = false;
};

using TrajectoryObserver = std::function<void(const TrajectorySample&)>;

struct BurnVerification {
    int index = 0;
    double burnTime = 0.0;             // s, as integrated (the last burn ends at target V_inf)
    double impulse = 0.0;              // c ln(m_start/m_end), m/s
    double integratedLoss = 0.0;       // m/s: impulse minus the burn's impulsive Delta-V share
    double predictedLoss = 0.0;        // m/s: Robbins per burn (3.1-2) for the steering law
    double perigeeDisplacement = 0.0;  // m: measured radial shift of perigee, vs (2.1-4)
    double predictedDisplacement = 0.0;// m: (2.1-4)
    double perigeeDrift = 0.0;         // rad: argument of perigee after minus before
};

struct VerificationResult {
    Status status = Status::NoSolution;
    std::string reason;
    SteeringLaw steering = SteeringLaw::Primer;
    double totalImpulse = 0.0;         // Delta-V_I of the schedule, m/s
    double predictedLoss = 0.0;        // Robbins, m/s
    double integratedLoss = 0.0;       // c ln(m0/m_final) - Delta-V_I, m/s
    double finalVinf = 0.0;            // m/s reached
    double propellantFraction = 0.0;   // 1 - m_final/m0
    std::vector<BurnVerification> burns;
    long functionEvaluations = 0;      // right-hand-side calls
    bool ok() const { return status == Status::Ok; }
};

// Integrates the schedule burn by burn, each placed so its thrust-acceleration centroid is
// at the osculating perigee (Singleton A-20); burns 1..N-1 last the schedule's burn times,
// burn N ends when the orbit reaches schedule.vinf.
VerificationResult verifySchedule(const EscapeProblem& problem, const Schedule& schedule,
                                  const PropagationOptions& options = {},
                                  const TrajectoryObserver& observer = {});

} // namespace perigee
