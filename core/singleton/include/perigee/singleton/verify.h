#pragma once

#include "perigee/base/limits.h"
#include "perigee/base/outcome.h"
#include "perigee/base/reason.h"
#include "perigee/base/target.h"
#include "perigee/flight/steering.h"
#include "perigee/flight/trajectory.h"
#include "perigee/singleton/model.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <string>
#include <vector>

// Finite-burn truth: the integrated trajectory of a schedule in a two-body field with a
// constant-thrust engine (thrust F, mass flow F/c). Burns are integrated with Boost.Odeint
// (Dormand-Prince 5(4) with its dense output); coasts follow Kepler's solution exactly and
// are never integrated. Events (burn end at the target energy or apogee, the osculating
// perigee at the thrust centroid) are located by Boost.Math TOMS 748 on the dense output.
// Everything here is SI: m, m/s, s; mass is the fraction m/m0 of the initial mass.
namespace perigee {

struct BurnVerification {
    int index = 0;
    double startTime = 0.0;            // s from the start of burn 1
    double centroidTime = 0.0;         // s, thrust-acceleration centroid
    double burnTime = 0.0;             // s, as integrated (the last burn ends at target V_inf)
    double impulse = 0.0;              // c ln(m_start/m_end), m/s
    // m/s: the drop in the orbit's impulsive cost-to-go across the burn. The cost-to-go of an
    // orbit is sqrt(2(E_t + mu/r_p)) - sqrt(2(E + mu/r_p)): the perigee impulse that would
    // still take it to the target energy E_t = V_inf^2/2. It is Delta-V_I on the parking
    // circle and 0 at the target, so the burns' drops sum to Delta-V_I. Measuring it at the
    // osculating perigee r_p charges a burn for the perigee raise it leaves to later burns,
    // as Robbins' per-burn term does.
    double impulsiveEquivalent = 0.0;
    double integratedLoss = 0.0;       // m/s: impulse - impulsiveEquivalent
    // m/s: Robbins for the steering law, from the schedule's impulse and burn time
    // (primer: C_inf dV f Tb^2, 3.1-2; tangent and inertial: see predictBurn in the .cpp).
    double predictedLoss = 0.0;
    double perigeeDisplacement = 0.0;  // m: perigee radius after minus before (outward +)
    double predictedDisplacement = 0.0;// m: (2.1-4) generalised: thrust turn rate x M2k
    double perigeeDrift = 0.0;         // rad: argument of perigee after minus before
    double centroidAnomaly = 0.0;      // rad: true anomaly of the in-burn osculating orbit at the centroid
    int timingIterations = 0;          // integrations of this burn until its placement settled
};

struct VerificationResult {
    Status status = Status::NoSolution;
    Reason reason;
    SteeringLaw steering = SteeringLaw::Primer;
    double totalImpulse = 0.0;         // Delta-V_I of the schedule, m/s            (2.3-4)
    double predictedLoss = 0.0;        // Robbins for the steering law, m/s (primer: 3.1-2)
    double integratedLoss = 0.0;       // c ln(m0/m_final) - Delta-V_I, m/s (sum of the burns')
    double finalVinf = 0.0;            // m/s reached (0 when bound)
    double finalC3 = 0.0;              // m^2/s^2 reached: twice the final specific energy
    double propellantFraction = 0.0;   // 1 - m_final/m0
    double totalTime = 0.0;            // s from the start of burn 1 to the end of burn N
    std::vector<BurnVerification> burns;
    long functionEvaluations = 0;      // right-hand-side calls
    bool ok() const { return status == Status::Ok; }
};

// Integrates the schedule burn by burn, each placed so its thrust-acceleration centroid is
// at the osculating perigee (Singleton A-20); burns 1..N-1 last the schedule's burn times,
// burn N ends when the orbit reaches schedule.c3 (the target energy, bound or not). Throws perigee::Error on a bad problem,
// an empty schedule or options out of range; an integration that cannot finish (the orbit
// escapes early, the propellant runs out) comes back with a Status and reason.
VerificationResult verifySchedule(const EscapeProblem& problem, const Schedule& schedule,
                                  const PropagationOptions& options = {},
                                  const TrajectoryObserver& observer = {});
// The same, flown to `target` (the one the schedule was solved for): for an apogee target
// (Target::apogeeRadius) burn N ends when the osculating apogee reaches it, so that the flown
// orbit has the apogee asked for with the perigee the burns raised (finalC3 then lies above
// schedule.c3); the impulsive reference, and each burn's impulsiveEquivalent, aim at that
// apogee from the perigee they leave. Any other target flies as verifySchedule above.
VerificationResult verifySchedule(const EscapeProblem& problem, const Schedule& schedule, const Target& target,
                                  const PropagationOptions& options = {}, const TrajectoryObserver& observer = {});

} // namespace perigee
