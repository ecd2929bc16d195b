#pragma once

#include "perigee/limits.h"
#include "perigee/reason.h"

#include "perigee/model.h"
#include "perigee/outcome.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <string>
#include <vector>

// Finite-burn truth: the integrated trajectory of a schedule in a two-body field with a
// constant-thrust engine (thrust F, mass flow F/c). Burns are integrated with Boost.Odeint
// (Dormand-Prince 5(4) with its dense output); coasts follow Kepler's solution exactly and
// are never integrated. Events (burn end at the target energy, the osculating perigee at the
// thrust centroid) are located by Boost.Math TOMS 748 on the dense output.
// Everything here is SI: m, m/s, s; mass is the fraction m/m0 of the initial mass.
namespace perigee {

enum class SteeringLaw {
    Primer,   // along the primer vector, rotating at |lambda-dot| (2.3-7) through the centroid
    Tangent,  // along the velocity
    Inertial, // fixed in inertial space: the local horizontal at the centroid
};

const char* steeringLawName(SteeringLaw law); // "primer" | "tangent" | "inertial"
SteeringLaw steeringLawFromString(const std::string& text); // throws perigee::Error

// Where a burn's thrust-acceleration centroid goes (burns 2..N; from the parking circle every
// instant is a perigee, so burn 1 simply starts at t = 0).
enum class PerigeeTiming {
    // At the perigee passage of the coast before the burn, predicted by Kepler: the impulse
    // time t_k of the equivalent impulsive trajectory (A-20 with t_ck = t_k).
    CoastPerigee,
    // Where the osculating orbit during the burn has its perigee: r.v = 0 at the centroid.
    // Iterated on the placement; costs ~2.5 % more loss in the thesis case and lets the
    // apse line drift backwards (see docs/truth.md).
    OsculatingAtCentroid,
};


struct PropagationOptions {
    SteeringLaw steering = SteeringLaw::Primer;
    PerigeeTiming timing = PerigeeTiming::CoastPerigee;
    // A deliberate timing error t_ck - t_k [s] added to every burn's centroid after the first
    // (CoastPerigee timing), for studying A-20's timing term. Range -1e5 .. 1e5 s.
    double timingOffset = 0.0;
    // Odeint error-checker tolerances. The burns are integrated in scaled variables (lengths
    // in parking radii R, speeds in circular speeds V0, time in 1/omega_s = sqrt(R^3/mu),
    // mass in m0), so both tolerances are dimensionless and one value suits every component.
    // Valid range 1e-14 .. 1e-3. absoluteTolerance <= 0 means "equal to relativeTolerance".
    double relativeTolerance = 1e-9;
    double absoluteTolerance = 0.0;
    bool sampleCoasts = true;         // report Kepler coast samples to the observer
    int samplesPerCoast = 200;        // 0 .. 100000
    int samplesPerBurn = 100;         // dense-output samples per burn, 0 .. 100000
    // The departure hyperbola after the last burn is sampled (samplesPerCoast points, by
    // Kepler) for this long, s, 0 .. 1e9; 0: not sampled.
    double departureTime = 6000.0;
    // Budget of right-hand-side evaluations for the whole schedule, within limits::min/maxFunctionEvaluations. A burn that
    // spans thousands of parking-orbit revolutions (a tiny F/W on a low orbit) would need
    // hundreds of steps per revolution; past the budget the result is NotConverged, naming the
    // burn and how many revolutions it got through. Appendix B's case needs ~800; 1e7 is ~0.5 s.
    long maxFunctionEvaluations = 10'000'000;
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

// ---- Building blocks, public so that tests and tools can check them on their own. ----

// Position and velocity, in any consistent units (SI at the API edges).
struct OrbitState {
    Eigen::Vector3d position;
    Eigen::Vector3d velocity;
};

// Kepler's solution for an elliptic orbit: the state dt later (dt may be negative), by the
// eccentric-anomaly f and g functions (Kepler's equation in difference form, solved with
// Boost.Math Halley iteration); exact for e = 0. Throws perigee::Error unless the orbit is
// elliptic (specific energy < 0) and mu > 0.
OrbitState keplerPropagate(double mu, const OrbitState& state, double dt);

// Time from a constant-thrust burn's start to its thrust-acceleration centroid, s.
// a(t) = F/(m_s - mdot t) over [0, burnTime]; with tau_s = m_s/mdot and x = burnTime/tau_s,
//   t_c = burnTime (1/x + 1/ln(1 - x)) = burnTime (1/2 + x/12 + x^2/24 + 19 x^3/720 + ...).
// startAcceleration = F/m_s [m/s^2], exhaustVelocity = c [m/s] (tau_s = c/startAcceleration).
double thrustCentroidOffset(double burnTime, double startAcceleration, double exhaustVelocity);

// The state vector integrated during a burn: position (3), velocity (3), mass fraction m/m0.
using PoweredState = std::array<double, 7>;

// Thrust direction of a steering law, referred to the burn's centroid.
struct ThrustSteering {
    SteeringLaw law = SteeringLaw::Primer;
    Eigen::Vector3d horizontal{0.0, 1.0, 0.0}; // unit local horizontal at the centroid
    Eigen::Vector3d radial{1.0, 0.0, 0.0};     // unit outward radial at the centroid
    double centroidTime = 0.0;
    double primerRate = 0.0;                   // |lambda-dot| (2.3-7), 1/time
    // Primer: horizontal rotated toward -radial by primerRate (t - centroidTime) (2.3-5:
    // lambda ~ v, lambda-dot ~ g); tangent: v/|v|; inertial: horizontal.
    Eigen::Vector3d direction(double t, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) const;
};

// Odeint right-hand side of a constant-thrust burn in an inverse-square field, in any
// consistent units: r' = v, v' = -mu r/|r|^3 + (a0/m) u, m' = -a0/c, with m = m/m0 and
// a0 = F/m0.
struct PoweredTwoBody {
    double mu = 1.0;
    double initialAcceleration = 0.0; // a0 = F/m0
    double exhaustVelocity = 1.0;     // c
    ThrustSteering steering;
    void operator()(const PoweredState& x, PoweredState& dxdt, double t) const;
};

} // namespace perigee
