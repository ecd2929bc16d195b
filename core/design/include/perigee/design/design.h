#pragma once

#include "perigee/astro/kepler.h"
#include "perigee/base/limits.h"
#include "perigee/base/outcome.h"
#include "perigee/base/problem.h"
#include "perigee/base/reason.h"
#include "perigee/base/target.h"
#include "perigee/flight/steering.h"
#include "perigee/singleton/verify.h"

#include <optional>
#include <string>
#include <vector>

// Finite-burn design: the least-propellant N-burn departure of the integrated planar two-body
// problem with constant thrust, for any burn length (no short-burn limit). Direct shooting:
// each burn's pitch from the local horizontal is a polynomial in time, and the burn
// durations and centroid offsets are free; NLopt's SLSQP minimises the loss subject to the
// constraints below. Everything is SI: m, m/s, s, rad; C3 in m^2/s^2.
namespace perigee {

struct DesignOptions {
    // Lowest osculating perigee allowed at any instant, as an altitude above the body's radius
    // (EscapeProblem::bodyRadius; altitudes of the result are measured from it too) [m],
    // 0 .. R - bodyRadius. Default: min(100 km, half the parking altitude).
    std::optional<double> perigeeFloorAltitude;
    // Required time from burn 1's ignition to the end of the last burn [s] (an equality);
    // none: time-open. Range (0, 1e9] s.
    std::optional<double> totalTime;
    // Upper bound on the same time [s] (an inequality, beside the equality above: give at most
    // one). Range (0, 1e9] s.
    std::optional<double> maxTotalTime;
    // Highest osculating apogee allowed after each of burns 1..N-1, as an altitude [m] above
    // bodyRadius: above the parking altitude and at most sphereOfInfluence - bodyRadius when
    // the body's sphere is known. None: the body's default cap
    // (EscapeProblem::defaultMaxApogeeAltitude), else its sphere of influence, else no cap.
    std::optional<double> maxApogeeAltitude;
    // Longest firing of any burn, the last included [s] (an engine's qualified firing time).
    // Range (0, 1e9] s; none: no cap.
    std::optional<double> maxBurnTime;
    // Degree of each burn's pitch polynomial, 0 .. limits::maxSteeringOrder.
    int steeringOrder = 3;
    // Fixed Runge-Kutta-Fehlberg 7(8) steps per unit of scaled time sqrt(R^3/mu) (one radian
    // of the parking orbit). Fixed steps make the shooting map smooth in the variables, so
    // finite-difference gradients are clean. Range limits::minStepsPerUnit .. maxStepsPerUnit.
    int stepsPerUnit = 8;
    // SLSQP stopping tolerance on the relative change of the loss, 1e-14 .. 1e-2.
    double optimizerTolerance = 1e-9;
    int maxIterations = 400;                 // SLSQP objective evaluations, 1 .. 100000
    // Right-hand-side evaluations for the whole design (gradients included),
    // limits::minDesignEvaluations .. maxDesignEvaluations.
    // A burn spanning many revolutions (tiny F/W) ends as NotConverged, not a hang.
    long maxFunctionEvaluations = 50'000'000;
    int samplesPerBurn = 21;                 // steering samples per burn, 2 .. 10000
    // Where burn 1 starts on the parking circle (on an elliptic parking orbit: where its
    // perigee lies), rad from the x axis, |phase| <= 2 pi. The problem is rotationally
    // symmetric, so no answer may depend on it.
    double parkingPhase = 0.0;
    bool computeBaselines = true;            // tangent baseline and Singleton's primer verify

    bool operator==(const DesignOptions&) const = default;
};

// One burn's control: how the shooting problem parametrises it.
struct BurnControl {
    // s: ignition minus the perigee passage of the coast before the burn (burns 2..N; the
    // centroid offset reported in DesignedBurn follows from it and the burn time).
    double ignitionOffset = 0.0;
    // s: duration (burns 1..N-1; the last burn ends on the target's cut-off event).
    double burnTime = 0.0;
    // pitch(t) = sum_j pitch[j] s^j [rad, toward the outward radial], s = 2 t/pitchTimeScale - 1,
    // t the time since ignition (flown as the PitchProgramme of pitchProgrammeOf).
    std::vector<double> pitch;
    double pitchTimeScale = 1.0; // s
};

// The pitch programme of `control` for a burn ignited at `ignition`, its clock in units of
// `timeUnit` of the control's time (1: the control's own, SI or scaled).
inline PitchProgramme pitchProgrammeOf(const BurnControl& control, double ignition, double timeUnit = 1.0)
{
    return {control.pitch, ignition, control.pitchTimeScale / timeUnit};
}

struct SteeringSample {
    double time = 0.0;  // s since the burn's ignition
    double pitch = 0.0; // rad above the local horizontal
};

struct DesignedBurn {
    int index = 0;                         // k, 1-based
    double ignitionTime = 0.0;             // s since burn 1's ignition
    std::optional<double> centroidOffset;  // s from the preceding perigee passage; none for burn 1
    double burnTime = 0.0;                 // s
    double deliveredDv = 0.0;              // c ln(m_start/m_end), m/s
    // m/s: delivered minus the drop of the impulsive cost-to-go across the burn (the split
    // verifySchedule uses); the burns' losses sum to the total.
    double gravityLoss = 0.0;
    double perigeeRadius = 0.0;            // m, osculating after the burn
    double perigeeAltitude = 0.0;          // m above EscapeProblem::bodyRadius
    std::optional<double> apogeeRadius;    // m; none when the orbit after the burn is open
    std::optional<double> apogeeAltitude;
    double minPerigeeAltitude = 0.0;       // m: the lowest osculating perigee during the burn
    BurnControl control;
    std::vector<SteeringSample> steering;
};

struct DesignResult {
    Status status = Status::NoSolution;
    Reason reason;
    int burnCount = 0;
    double c3 = 0.0;                       // m^2/s^2, the target's with its perigee at R
    // m: an apogee target's radius (Target::apogeeRadius), on which the last burn cut off; the
    // flown final orbit then has this apogee and the raised perigee, so its C3 lies above c3.
    std::optional<double> apogeeRadius;
    double totalImpulse = 0.0;             // Delta-V_I = sqrt(VE^2 + C3) - v_p, m/s (either target kind)
    double gravityLoss = 0.0;              // c ln(m0/mf) - Delta-V_I, m/s
    double propellantFraction = 0.0;       // 1 - mf/m0
    double totalTime = 0.0;                // s, burn 1 ignition to the end of burn N
    double perigeeFloorAltitude = 0.0;     // m, the floor that was applied
    std::optional<double> maxApogeeAltitude; // m, the apogee cap that was applied; none: no cap
    // The constraints binding at the answer (within limits::designConstraintTolerance):
    // "max_apogee", "max_total_time", "max_burn_time", "total_time", "perigee_floor".
    std::vector<std::string> activeConstraints;
    std::vector<DesignedBurn> burns;
    // The flown state at the end of the last burn (SI, the orbit plane as z = 0, burn 1 ignited
    // at options.parkingPhase) and, for a bound target (C3 < 0), its osculating ellipse: the
    // final orbit as flown, whose perigee the finite burns raised above R.
    OrbitState finalState{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    std::optional<FinalOrbit> finalOrbit;
    int iterations = 0;                    // SLSQP objective-and-gradient evaluations
    long evaluations = 0;                  // trajectory integrations (gradients included)
    long functionEvaluations = 0;          // right-hand-side evaluations
    // Scaled first-order optimality residual: max_j |dL/dx_j| over the variables with the
    // active constraints' least-squares multipliers, relative to the loss (dimensionless).
    double kktResidual = 0.0;
    // The warm start used: "tangent" (the baseline), "tangent-bound" (tangent burns kept bound,
    // where the baseline escapes early), "singleton" (his schedule, primer law) or "warm" (a
    // given design's controls: designDepartureFrom).
    std::string start;
    // Baselines (m/s): tangent steering, burns 1..N-1 of T/N each (T the one-burn rocket-equation
    // time for Delta-V_I), burn N to the target, every centroid at its perigee passage; none
    // where that escapes before burn N or runs out of propellant.
    std::optional<double> tangentLoss;
    bool tangentRespectsFloor = false;
    bool tangentRespectsCaps = true;       // the baseline keeps the apogee, time and burn caps
    // Singleton's time-open schedule (solveForTarget): Robbins' loss, and its primer-law
    // integration (verifySchedule); none unless the schedule exists and every burn is short.
    std::optional<double> robbinsLoss;
    std::optional<double> verifyLoss;
    bool ok() const { return status == Status::Ok; }
};

// The least-loss N-burn departure from the parking orbit (the circle, or the ellipse of
// EscapeProblem::parkingApogeeRadius with burn 1's thrust centroid on its perigee) to the
// target: its energy C3 (v^2/2 - mu/r = C3/2), or for an apogee target (Target::apogeeRadius)
// its apogee, the last burn cut off when the osculating apogee reaches it. Throws
// perigee::Error on a bad problem, C3 outside (minTargetC3, maxTargetC3] = (parking C3,
// 200 mu/R], burns outside 1 .. limits::maxBurns or options out of range. Expected failures (unreachable, infeasible, not converged, over budget) are a Status and reason.
DesignResult designDeparture(const EscapeProblem& problem, const Target& target, int burns, const DesignOptions& options = {});

// designDeparture for start.burnCount burns, started from the controls of `start` (a design of
// the same problem and target, such as one within a shorter time; result.start = "warm") where
// they fly, else from designDeparture's own starts.
DesignResult designDepartureFrom(const EscapeProblem& problem, const Target& target, const DesignResult& start,
                                 const DesignOptions& options = {});

// The designed flight for plotting (the workbench's orbit view): every integration step of each
// burn (thrusting) and the Kepler coasts between the burns, `coastSamples` points each, then
// the orbit after the last burn (one period when bound, else out to 3 R or 1.05 times the
// largest apogee). SI, time from burn 1's ignition, the parking circle starting at
// options.parkingPhase. Empty when `design` has no burns. Throws perigee::Error as
// designDeparture does.
std::vector<TrajectorySample> designedTrajectory(const EscapeProblem& problem, const DesignResult& design,
                                                 const DesignOptions& options = {}, int coastSamples = 90);

// The integrated trajectory of given controls (one per burn; the last burn's burnTime is
// ignored): what the optimiser sees. Constraint values are <= 0 when met.
struct DesignEvaluation {
    bool ok = false;            // false: the trajectory could not be completed (reason says why)
    Reason reason;
    double gravityLoss = 0.0;   // m/s
    double finalC3 = 0.0;       // m^2/s^2 at the end of the last burn
    double totalTime = 0.0;     // s
    std::vector<double> burnTimes;          // s, as integrated
    // burns 1..N-1: E_end - min(E_target, 0), m^2/s^2; met when <= -0.001 mu/R (bound, with the
    // apogee below ~2000 R, so that no coast lasts decades)
    std::vector<double> endEnergyMargins;
    std::vector<double> floorMargins;       // every burn: floor - lowest osculating perigee, m (<= 0 met)
    std::vector<double> coastTimes;         // burns 2..N: ignition minus the previous burn's end, s (>= 0 met)
    long functionEvaluations = 0;
};

DesignEvaluation evaluateDesign(const EscapeProblem& problem, const Target& target, const std::vector<BurnControl>& controls,
                                const DesignOptions& options = {});

} // namespace perigee
