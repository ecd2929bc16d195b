#pragma once
// What an integrated flight is asked for (PropagationOptions) and what it reports on the way
// (TrajectorySample to a TrajectoryObserver). SI.
#include "perigee/flight/steering.h"

#include <Eigen/Core>

#include <functional>

namespace perigee {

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

} // namespace perigee
