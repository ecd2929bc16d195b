#pragma once
// The design's shooting map: the planar trajectory of N burns' controls from the parking
// orbit (circle or ellipse), in scaled units (length R, time sqrt(R^3/mu), so mu = 1 and V0 = 1), with the
// constraint margins the NLP sees. Burns are integrated on a fixed Runge-Kutta-Fehlberg 7(8)
// grid so that the map is smooth in the controls (finite-difference gradients).
#include "perigee/design/design.h"
#include "perigee/flight/dynamics.h"

#include <array>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

namespace perigee::design {

// x, y, vx, vy, m/m0.
using State = PoweredStateOf<2>;

// Thrown when the right-hand-side evaluations pass Context::budget.
struct BudgetExceeded {};

// "Bound below the target" for burns 1..N-1 means E <= min(E_t, 0) - 0.001 mu/R: apogee below
// ~2000 R. Without a margin, a time-open optimum far above escape parks burn 1 at E = 0-,
// whose coast (a period of decades) neither flies nor propagates well.
constexpr double kBoundMargin = 1e-3;

struct Osculating2 {
    double energy = 0.0;
    double perigee = 0.0;
    double apogee = std::numeric_limits<double>::infinity(); // open orbits: none
};

Osculating2 osculate(const State& s);
double energyOf(const State& s);
// The Kepler coast of s by dt (backward when dt < 0).
State coast(const State& s, double dt);

struct Context {
    double a0 = 0.0;          // scaled F/m0
    double c = 1.0;           // scaled exhaust velocity
    // The target's energy with its perigee at R (the impulsive reference) and, for an apogee
    // target, its apogee radius (scaled), on which the last burn then cuts off (flight::CutOff).
    double targetEnergy = 0.0;
    double targetApogee = std::numeric_limits<double>::infinity();
    double floorRadius = 0.0; // scaled
    // The caps, scaled; infinite where none: the apogee radius after burns 1..N-1, the total
    // time, each burn's duration.
    double apogeeCap = std::numeric_limits<double>::infinity();
    double maxTotalTime = std::numeric_limits<double>::infinity();
    double maxBurnTime = std::numeric_limits<double>::infinity();
    double stepsPerUnit = 8.0;
    double phase = 0.0;
    // The parking orbit: its perigee speed and energy (scaled; 1 and -1/2 on the circle). On an
    // ellipse (elliptic) burn 1's thrust centroid sits on its perigee, at angle `phase`; N = 1
    // starts its placement from firstBurnGuess (the rocket equation's time for Delta-V_I).
    bool elliptic = false;
    double parkingPerigeeSpeed = 1.0;
    double parkingEnergy = -0.5;
    double firstBurnGuess = 0.0;
    long budget = 0;
    long evaluations = 0;     // right-hand side
    long shots = 0;           // trajectories
    // designedTrajectory: every step of the burns and sampled coasts, (t, state, thrusting).
    std::vector<std::tuple<double, State, bool>>* path = nullptr;
    int coastSamples = 0;
};

struct BurnTrace {
    double ignition = 0.0;
    double perigeePassage = 0.0; // of the coast before (burns 2..N)
    double endTime = 0.0;
    State start{};
    State end{};
    double minPerigee = 0.0;
    std::vector<std::pair<double, double>> flightPath; // (t since ignition, angle) at each step
};

// Where a shot is between burns: the state after the last burn and its time.
struct ShotPoint {
    State state{};
    double time = 0.0;
};

inline ShotPoint endOf(const BurnTrace& burn) { return {burn.end, burn.endTime}; }

struct Shot {
    bool ok = false;
    Reason reason;
    double loss = 0.0;          // scaled
    double finalEnergy = 0.0;
    double totalTime = 0.0;
    std::vector<BurnTrace> burns;
    std::vector<double> energyMargins; // burns 1..N-1
    std::vector<double> floorMargins;  // every burn
    std::vector<double> coastTimes;    // burns 2..N
};

// The apogee cap's margin after a burn ending in s, <= 0 when the orbit stays inside r = cap:
// the squared radial speed the orbit would have at r = cap, 2E + 2/cap - h^2/cap^2, is < 0
// exactly when cap lies beyond the apogee (for any perigee below cap); times cap/2, O(1) and
// smooth in the state, also for open orbits (> 0), where the apogee is not.
double apogeeMargin(const State& s, double cap);

// The whole trajectory of `controls` (scaled; tangent steering when `tangent`). Burns 2..N
// start ignitionOffset after the perigee passage of the coast before them.
// With `base`, burns before `fromBurn` are taken from it (their controls must be the same):
// a finite-difference probe of burn k's variables only integrates burns k..N.
Shot shoot(Context& ctx, const std::vector<BurnControl>& controls, bool tangent, bool recordPaths = false,
           const Shot* base = nullptr, std::size_t fromBurn = 0);

// Centroid-at-perigee placement of every burn (the tangent baseline's and Singleton's timing):
// the ignition offset is minus the centroid offset of the burn's duration. The last
// burn's duration comes from the target-energy event, so its placement is iterated.
Shot placeAtPerigee(Context& ctx, std::vector<BurnControl>& controls, bool tangent, bool recordPaths);

// The thrust-free continuation of s from t0, RKF78 steps of `step` (four substeps each) until
// its radius passes `reach` or `count` steps are taken; each step's end to `out`.
void flyOpenCoast(Context& ctx, const State& s, double t0, double step, int count, double reach,
                  std::vector<std::tuple<double, State, bool>>& out);

} // namespace perigee::design
