#pragma once

#include "perigee/base/outcome.h"
#include "perigee/base/reason.h"
#include "perigee/base/target.h"
#include "perigee/design/design.h"
#include "perigee/flight/dynamics.h"
#include "perigee/singleton/model.h"
#include "perigee/singleton/verify.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

// Aimed departures: fly an N-burn schedule (Singleton's, or the design engine's burns) from an
// inclined circular parking orbit
// in the point-mass + J2 field of the body, in the body's equatorial inertial frame (see
// gravity.h), and aim it at an outgoing asymptote (C3, RLA, DLA). SI and radians throughout.
namespace perigee {

// The parking orbit's plane and the burn-1 ignition point. At ignition the state is the
// osculating circle r = R, v = sqrt(mu/R) horizontal.
struct ParkingOrientation {
    double inclination = 0.0;                // rad, 0 .. pi
    double raan = 0.0;                       // rad, osculating at burn 1's ignition
    // rad from the ascending node along the motion; for i = 0 or pi (RAAN 0) the true
    // longitude from x along the motion.
    double ignitionArgumentOfLatitude = 0.0;
};

// Which burns are flown: Singleton's time-open schedule (each centroid on the perigee passage
// of the coast before, the steering law of DepartureOptions), or the design engine's
// (designDeparture: each burn's duration, its ignition offset from the preceding perigee
// passage and its pitch programme).
enum class DepartureSchedule { Singleton, Design };
const char* departureScheduleName(DepartureSchedule schedule); // "singleton" | "design"

struct DepartureOptions {
    SteeringLaw steering = SteeringLaw::Primer;
    double j2 = 0.0;                  // 0: point mass (|J2| <= limits::maxAbsJ2)
    double j2ReferenceRadius = 0.0;   // m, required when j2 != 0
    // Odeint error tolerance (relative = absolute) on the state scaled by R and V0,
    // limits::minRelativeTolerance .. maxRelativeTolerance.
    double relativeTolerance = 1e-10;
    // With J2, the coast after the last burn is integrated out to this many parking radii and
    // the asymptote read from the osculating hyperbola there. The J2 acceleration falls as
    // r^-4, so the turn it still gives beyond r falls as J2 (R/r)^3: 1.5e-12 rad at the default
    // 1000 R against a read-out at 1e5 R for the Earth case (docs/departure.md; the bound
    // 10 J2 (R/r)^3 is asserted in test_departure_planar). 10 .. 1e6.
    double asymptoteRadius = 1000.0;
    long maxFunctionEvaluations = 10'000'000; // limits::min/maxFunctionEvaluations
    // aimDeparture only: the schedule to fly, and the design engine's options for Design.
    DepartureSchedule schedule = DepartureSchedule::Singleton;
    DesignOptions design;
};

struct DepartureBurn {
    int index = 0;                 // k, 1-based
    double startTime = 0.0;        // s from burn 1's ignition
    // s: Singleton's schedule puts it on the perigee passage of the coast before; a
    // designed burn has it where its ignition offset and duration put it.
    double centroidTime = 0.0;
    double perigeePassage = 0.0;   // s, of the coast before (burns 2..N; 0 for burn 1)
    double burnTime = 0.0;         // s
    double impulse = 0.0;          // c ln(m_start/m_end), m/s
    // After the burn: the osculating (two-body) apse line and orbit plane.
    Eigen::Vector3d apseDirection = Eigen::Vector3d::UnitX(); // unit eccentricity vector
    double apseRightAscension = 0.0; // rad, [0, 2 pi)
    double apseDeclination = 0.0;    // rad
    double raan = 0.0;               // rad, [0, 2 pi)
    double inclination = 0.0;        // rad
    // |E_end - E_start| / |E_start| of the J2 energy v^2/2 + U on the coast before the burn
    // (0 for burn 1): conserved exactly by the field, so this is the integrator's error.
    double coastEnergyError = 0.0;
};

struct DepartureFlight {
    Status status = Status::NoSolution;
    Reason reason;
    std::vector<DepartureBurn> burns;
    double totalTime = 0.0;          // s, burn 1's ignition to the end of the last burn
    double c3 = 0.0;                 // 2 (v^2/2 + U) at the end of the last burn, m^2/s^2
    double finalVinf = 0.0;          // sqrt(c3), m/s
    // c ln(m0/m_final) - Delta-V_I, m/s, Delta-V_I the one tangential impulse that reaches C3
    // in the same field from the parking orbit's point at burn 1's thrust centroid (speed v_c):
    // sqrt(v_c^2 + C3 - 2 E_p) - v_c, E_p the parking orbit's J2 energy v^2/2 + U (Singleton's
    // 2.3-4, sqrt(VE^2 + C3) - V0, without J2).
    double integratedLoss = 0.0;
    double propellantFraction = 0.0; // 1 - m_final/m0
    Eigen::Vector3d asymptote = Eigen::Vector3d::UnitX(); // unit outgoing asymptote
    double rightAscension = 0.0;     // rad of the asymptote, [0, 2 pi)
    double declination = 0.0;        // rad
    OrbitState finalState;           // SI, at the end of the last burn
    long functionEvaluations = 0;
    bool ok() const { return status == Status::Ok; }
};

// Flies the schedule (burn times for burns 1..N-1; burn N ends when the J2 energy reaches
// schedule.vinf^2/2) from the parking circle oriented by `orientation`. Burn 1 ignites at
// t = 0 (every point of the circle is a perigee); the thrust centroid of each later
// burn falls on the perigee passage (r.v crossing - to +, after the apoapsis) of the coast
// before it: with J2 found on the integrated coast, without J2 by Kepler (as verifySchedule).
// Steering (primer, tangent, inertial) is referred to the perigee horizontal at the measured
// centroid, iterated as in verifySchedule, and kept in the instantaneous orbit plane.
// Throws perigee::Error on bad input; an integration that cannot finish is a Status.
DepartureFlight flyDeparture(const EscapeProblem& problem, const Schedule& schedule,
                             const ParkingOrientation& orientation, const DepartureOptions& options = {});

// Flies the design engine's burns (design.burns[k].control, SI) the same way: burn 1 ignites
// at t = 0, burn k > 1 at the perigee passage of the coast before it (found as above) plus its
// ignitionOffset; burns 1..N-1 last their burnTime, burn N ends when the J2 energy reaches
// design.c3/2; the thrust is at the burn's pitch programme above the local horizontal, in the
// instantaneous orbit plane (PoweredZonal with a PitchProgramme). In the plane z = 0 without
// J2 this is the design engine's own planar flight. options.steering is not used. Throws
// perigee::Error unless the design is ok with design.c3 > 0, or on bad input.
DepartureFlight flyDesignedDeparture(const EscapeProblem& problem, const DesignResult& design,
                                     const ParkingOrientation& orientation, const DepartureOptions& options = {});

// The unit outgoing asymptote of the two-body hyperbola through (r, v): at true anomaly
// acos(-1/e) from the eccentricity vector, in the orbit plane. Throws unless e > 1.
Eigen::Vector3d asymptoteDirection(double mu, const OrbitState& state);
// The parking-circle state at ignition (SI).
OrbitState parkingState(const EscapeProblem& problem, const ParkingOrientation& orientation);
double rightAscensionOf(const Eigen::Vector3d& direction); // rad, [0, 2 pi)
// `count` points (RA in [0, 2 pi), Dec; rad) evenly around the great circle of the orbit plane
// (inclination, RAAN), from its ascending node: the parking plane on a sky map.
std::vector<Eigen::Vector2d> planeTrack(double inclination, double raan, int count);
double declinationOf(const Eigen::Vector3d& direction);    // rad

// The hyperbola's energy and the direction of its outgoing asymptote.
struct AsymptoteTarget {
    Target energy = Target::fromC3(0.0); // C3 > 0
    double rightAscension = 0.0; // RLA, rad (any finite angle)
    double declination = 0.0;    // DLA, rad, -pi/2 .. pi/2
};

enum class DepartureBranch {
    Ascending,  // the asymptote is reached moving north (cos u_inf > 0)
    Descending, // moving south
    Equatorial, // i = 0 or pi: one solution, RAAN 0
};
const char* departureBranchName(DepartureBranch branch); // "ascending" | "descending" | "equatorial"

struct AimedDeparture {
    DepartureBranch branch = DepartureBranch::Ascending;
    Status status = Status::NoSolution;
    Reason reason;
    ParkingOrientation orientation;  // the answer in the field of the options
    ParkingOrientation noJ2;         // the point-mass answer (equals orientation when J2 is 0)
    double raanBias = 0.0;           // orientation.raan - noJ2.raan, rad, (-pi, pi]
    double ignitionBias = 0.0;       // the same for the ignition argument of latitude
    double missIfJ2Ignored = 0.0;    // rad: the no-J2 answer flown with J2, angle to the target
    Eigen::Vector3d asymptoteIfJ2Ignored = Eigen::Vector3d::UnitX(); // where that flight goes (unit)
    DepartureFlight flight;          // the answer flown: achieved RA/Dec/C3, burns, total time
    bool ok() const { return status == Status::Ok; }
};

struct DepartureAim {
    Status status = Status::NoSolution;
    Reason reason;
    double leastInclination = 0.0;   // rad: |DLA|, the least inclination that reaches it
    DepartureSchedule scheduleKind = DepartureSchedule::Singleton; // what was flown
    std::optional<Schedule> schedule;// Singleton: his schedule to V_inf = sqrt(C3), time-open
    std::optional<DesignResult> design; // Design: the design engine's ok result
    // The schedule solver's status. Singleton: Infeasible when a burn is over Tb_max (the
    // aim is refused then: his schedule assumes short burns; `reason` says which). Design:
    // designDeparture's status.
    Status scheduleStatus = Status::NoSolution;
    double inPlaneSweep = 0.0;       // rad: point mass, ignition point to asymptote along the motion
    std::vector<AimedDeparture> solutions; // ascending and descending, or one equatorial
    bool ok() const { return status == Status::Ok; }
    bool planned() const { return schedule.has_value() || design.has_value(); } // a schedule was flown
};

// Solves for the parking orbit's RAAN and burn 1's ignition argument of latitude that put
// the outgoing asymptote on the target, for both branches, with the options' field and
// without J2, flying options.schedule (Singleton's schedule, or designDeparture(problem, C3,
// burns, options.design) flown by flyDesignedDeparture). The field is axisymmetric about z, so a rotation of the whole flight about z
// shifts RA and keeps Dec: the declination fixes the ignition point (one bracketed 1-D root,
// Boost.Math TOMS 748, on the flown declination at RAAN 0) and the RAAN follows as
// RLA - RA(ignition). Without J2 the flight's in-plane sweep is the same for every plane,
// and spherical trigonometry gives both branches: sin DLA = sin i sin u_inf,
// RLA = RAAN + atan2(cos i sin u_inf, cos u_inf).
// Status: Ok; OutOfRange when |DLA| > min(i, pi - i) (reason and leastInclination) or no
// schedule reaches sqrt(C3) in `burns` burns; Infeasible when Singleton's schedule breaks his
// short-burn limit (use Design); the design engine's status when it has no design;
// NoSolution/NotConverged from the flights, or when the flown answer misses the target by
// more than limits::departureAimTolerance / departureC3Tolerance; NoSolution, its reason
// naming Setting::ParkingApogee, from an elliptic parking orbit (nothing is flown).
// Throws perigee::Error for C3 <= 0, |DLA| > pi/2, i outside [0, pi], burns outside
// [1, limits::maxBurns], a bad problem or options.
DepartureAim aimDeparture(const EscapeProblem& problem, int burns, const AsymptoteTarget& target, double inclination,
                          const DepartureOptions& options = {});

// The flown solution with the least integrated loss, among those on `branch` when one is given;
// nullptr when the aim is not ok or no solution qualifies.
const AimedDeparture* cheapestSolution(const DepartureAim& aim, std::optional<DepartureBranch> branch = std::nullopt);

// ---- departure windows (loitering in the parking orbit before burn 1) ----

// The parking orbit at an epoch: its RAAN and the vehicle's argument of latitude (rad).
struct LoiterState {
    double raan = 0.0;
    double argumentOfLatitude = 0.0;
};

struct DepartureWindow {
    DepartureBranch branch = DepartureBranch::Ascending;
    double startTime = 0.0;         // s after the epoch: burn 1's ignition
    double loiterRevolutions = 0.0; // nodal revolutions from the epoch to the ignition
    double raan = 0.0;              // rad, [0, 2 pi): the loitering orbit's node at ignition
    double raanError = 0.0;         // rad, raan - the solution's RAAN, (-pi, pi]
};

struct LoiterRates {
    double nodalPeriod = 0.0;    // s between ascending-node passages (i = 0, pi: passages of x)
    double nodeRate = 0.0;       // rad/s, the node's regression per nodal period
    double firstNodeTime = 0.0;  // s after the epoch, the first ascending-node passage
    double firstNodeRaan = 0.0;  // rad, the osculating RAAN there
};

// The loitering parking circle's nodal period, node rate and phase in the options' field,
// measured on the coast integrated from the epoch state (the osculating circle at the
// epoch's RAAN and argument of latitude) through its first two ascending-node passages:
// short-period terms repeat from one passage to the next, so these are the secular rates of
// this orbit (the mean semimajor axis, hence the period, depends on the epoch phase at
// O(J2)). Without J2: 2 pi sqrt(R^3/mu), 0, and the passage from Kepler.
LoiterRates loiterRates(const EscapeProblem& problem, double inclination, const LoiterState& epoch,
                        const DepartureOptions& options = {});

// Burn-1 ignition times within windowLength [s] after the epoch when the loitering orbit's
// RAAN (regressing at loiterRates' rate) matches a solution of `aim`: for each time t* the
// node reaches the solution's RAAN, the vehicle's passage of the solution's ignition argument
// of latitude nearest t* (the remaining RAAN mismatch is raanError, at most half a nodal
// period's regression). With no regression (J2 off, i = 90 deg) every passage is a window when
// the epoch RAAN already matches to 1e-9 rad, none otherwise; in the equatorial plane every
// passage of the ignition longitude is. At most maxWindows, earliest first, per solution.
// Throws perigee::Error for windowLength outside (0, 1e9] s or non-finite angles.
std::vector<DepartureWindow> departureWindows(const EscapeProblem& problem, const DepartureAim& aim, double inclination,
                                              const LoiterState& epoch, double windowLength,
                                              const DepartureOptions& options = {}, int maxWindows = 100);

} // namespace perigee
