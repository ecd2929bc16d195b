#pragma once
// Internal to perigee::core: an integrated flight, shared by verifySchedule and flyPlan (point mass), the
// departure flights (J2) and the design's shooting: the one flight loop (flyBurns: coast to
// the placement, burn, record); integrate a burn to its cut-off, recording its centroid and
// samples on the way (integrateBurn); place a burn so that its thrust centroid sits at the
// perigee (placeBurn, measuring the frame at the centroid); and the impulsive cost-to-go that
// measures a burn. Scaled units (mu = 1), the burn in its own time from 0 at ignition.

#include "perigee/flight/integrate.h"

#include "perigee/base/outcome.h"
#include "perigee/base/reason.h"
#include "perigee/flight/dynamics.h"
#include "perigee/flight/trajectory.h"

#include <Eigen/Geometry>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace perigee::flight {

namespace odeint = boost::numeric::odeint;

inline Eigen::Vector3d positionOf(const PoweredState& x) { return {x[0], x[1], x[2]}; }
inline Eigen::Vector3d velocityOf(const PoweredState& x) { return {x[3], x[4], x[5]}; }
inline PoweredState powered(const Eigen::Vector3d& r, const Eigen::Vector3d& v, double mass)
{
    return {r.x(), r.y(), r.z(), v.x(), v.y(), v.z(), mass};
}

// A step that could not be taken: the flight ends with this status and reason.
struct Outcome {
    Status status = Status::Ok;
    Reason reason;
    bool ok() const { return status == Status::Ok; }
};

// The integrator's tolerances and the flight's budget and running count of right-hand-side
// evaluations (every burn and integrated coast of one flight draws on the one budget).
struct Integration {
    double absoluteTolerance = 0.0;
    double relativeTolerance = 0.0;
    long maxEvaluations = 0;
    long evaluations = 0;
};

// What a flight's last burn cuts off on, scaled (mu = 1): the osculating energy reaching the
// target's, or for an apogee target (Target::apogeeRadius) the osculating apogee reaching r_A.
struct CutOff {
    double energy = 0.0; // E_t = C3/2 of the target with its perigee at R: the impulsive reference
    double apogee = std::numeric_limits<double>::infinity(); // r_A; infinite: an energy cut-off

    bool onApogee() const { return std::isfinite(apogee); }
    // < 0 before the cut-off, 0 on it, smooth in the state (energy E, angular momentum h): E - E_t;
    // for an apogee, half the squared radial speed the orbit would have at r = r_A,
    // E + 1/r_A - h^2/(2 r_A^2), which passes 0 from below as the apogee passes r_A (the perigee
    // below r_A) and stays defined on open orbits.
    double gap(double flownEnergy, double angularMomentumSquared) const
    {
        if (!onApogee())
            return flownEnergy - energy;
        return flownEnergy + 1.0 / apogee - 0.5 * angularMomentumSquared / (apogee * apogee);
    }
    // The energy a perigee impulse at r_p aims at: E_t, or for an apogee the ellipse from r_p to
    // r_A, -1/(r_p + r_A) (vis-viva), which is E_t at r_p = R.
    double energyAt(double perigee) const { return onApogee() ? -1.0 / (perigee + apogee) : energy; }
    // What the last burn had not reached when the propellant ran out, for its reason.
    const char* what() const { return onApogee() ? "the target apogee" : "the target energy"; }
};

// One burn in its own time tau = t - ignition: late in a long flight the absolute time's
// rounding would otherwise limit where the cut-off can be put.
struct BurnSpec {
    PoweredState start{};
    double duration = 0.0;         // fixed duration, or the first guess when toCutOff
    bool toCutOff = false;
    CutOff cutOff;
    double centroidTime = 0.0;     // tau of the thrust centroid, whose state is recorded
    double sampleSpacing = 0.0;    // > 0: record dense-output samples this far apart
    double sampleTimeOffset = 0.0; // added to the samples' tau (the ignition's flight time)
};

struct BurnRun {
    bool ok = false;
    bool overBudget = false; // stopped at Integration::maxEvaluations; the caller words it
    double stoppedAt = 0.0;  // tau where the budget ran out
    Reason reason;
    double duration = 0.0;   // from ignition to cut-off, resolved to its own precision
    PoweredState end{};
    PoweredState centroid{};
    std::vector<std::pair<double, PoweredState>> samples;
};

// Integrates `rhs` (PoweredTwoBody or PoweredZonal, steering times in tau) with Dormand-Prince
// 5(4) for the fixed duration, or until spec.cutOff's gap of energy(x) reaches 0 (TOMS 748 on
// the dense output) before the propellant runs out.
template <class Rhs, class Energy>
BurnRun integrateBurn(const Rhs& rhs, Integration& integration, const BurnSpec& spec, Energy&& energy)
{
    BurnRun out;
    auto stepper = odeint::make_dense_output(integration.absoluteTolerance, integration.relativeTolerance,
                                             odeint::runge_kutta_dopri5<PoweredState>());
    // The mass reaches zero at m_s c/a0; stop well before (the burn cannot finish).
    const double burnout = spec.start[6] * rhs.exhaustVelocity / rhs.initialAcceleration;
    const double limit = spec.toCutOff ? std::min(4.0 * spec.duration, 0.999 * burnout) : spec.duration;
    stepper.initialize(spec.start, 0.0, std::min(0.05, spec.duration / 8.0));
    const double tc = spec.centroidTime;
    bool haveCentroid = false;
    int sampleIndex = 0;
    PoweredState probe{};
    auto observe = [&](double tOld, double upTo, auto& dense) {
        if (!haveCentroid && tc <= upTo) {
            dense.calc_state(std::max(tc, tOld), out.centroid);
            haveCentroid = true;
        }
        if (spec.sampleSpacing > 0.0)
            // Uniform samples i h short of the end (which is recorded exactly below).
            for (double ts = sampleIndex * spec.sampleSpacing; ts < upTo - 1e-9 * spec.sampleSpacing;
                 ts = (++sampleIndex) * spec.sampleSpacing) {
                dense.calc_state(std::max(ts, tOld), probe);
                out.samples.emplace_back(spec.sampleTimeOffset + ts, probe);
            }
    };
    auto overBudget = [&] { return integration.evaluations > integration.maxEvaluations; };
    auto cutOffGap = [&](const PoweredState& x) {
        return spec.cutOff.gap(energy(x), spec.cutOff.onApogee() ? positionOf(x).cross(velocityOf(x)).squaredNorm() : 0.0);
    };
    const auto system = detail::counted(rhs, integration.evaluations);
    const auto run = spec.toCutOff
                         ? detail::integrateUntilEvent<PoweredState>(stepper, system, limit, cutOffGap, observe, overBudget)
                         : detail::integrateUntilEvent<PoweredState>(stepper, system, limit, detail::NoEvent{}, observe,
                                                                     overBudget);
    if (run.stop == detail::Stop::Aborted) {
        out.overBudget = true;
        out.stoppedAt = run.time;
        return out;
    }
    if (spec.toCutOff && run.stop == detail::Stop::Limit) {
        out.reason = std::string(spec.cutOff.what()) + " was not reached before the propellant ran out";
        return out;
    }
    stepper.calc_state(run.time, out.end);
    out.duration = run.time;
    if (spec.sampleSpacing > 0.0)
        out.samples.emplace_back(spec.sampleTimeOffset + run.time, out.end);
    if (!haveCentroid) {
        out.reason = "the burn ended before its planned centroid";
        return out;
    }
    out.ok = true;
    return out;
}

// The impulsive cost-to-go of an orbit: the perigee impulse that takes it to the target
// energy, sqrt(2(E_t + mu/r_p)) - sqrt(2(E + mu/r_p)). Coasts keep it; it is Delta-V_I on
// the parking circle and 0 at the target, so the burns' drops of it sum to Delta-V_I.
inline double costToGo(double targetEnergy, double energy, double perigee)
{
    return std::sqrt(2.0 * (targetEnergy + 1.0 / perigee)) - std::sqrt(std::max(0.0, 2.0 * (energy + 1.0 / perigee)));
}
// The same to a cut-off: for an apogee, the perigee impulse that puts the apogee on r_A, 0 once
// the flown apogee is there (the flown perigee r_p then has E = -1/(r_p + r_A)).
inline double costToGo(const CutOff& target, double energy, double perigee)
{
    return costToGo(target.energyAt(perigee), energy, perigee);
}

// The burn time that delivers `impulse` from a start acceleration (the rocket equation).
inline double burnTimeFor(double impulse, double exhaustVelocity, double startAcceleration)
{
    return exhaustVelocity / startAcceleration * -std::expm1(-impulse / exhaustVelocity);
}

// Rotates the pair (radial, horizontal) forward by angle about their common normal.
inline void rotateFrame(Eigen::Vector3d& radial, Eigen::Vector3d& horizontal, double angle)
{
    const Eigen::Vector3d r = std::cos(angle) * radial + std::sin(angle) * horizontal;
    const Eigen::Vector3d h = std::cos(angle) * horizontal - std::sin(angle) * radial;
    radial = r;
    horizontal = h;
}

// A burn's placement: where its thrust centroid goes and the frame the steering is referred
// to, updated by placeBurn to the last integration's.
struct Placement {
    double centroidTime = 0.0; // flight time
    double startTime = 0.0;    // flight time of the ignition
    double duration = 0.0;
    Eigen::Vector3d radial;     // unit outward radial at the centroid
    Eigen::Vector3d horizontal; // unit local horizontal at the centroid
    int placements = 0;         // integrations so far
    BurnRun run;                // the last integration
};

// Places burn k (0-based; burn 1 starts at t = 0) with its centroid at p.centroidTime:
// fly(p) integrates it as placed, and the frame measured at its centroid becomes the next
// reference, until that frame turns by less than the tolerance, shift(p) (the centroid's move
// in time, 0 when it stays) is as small and the last burn's duration settles.
template <class Fly, class Shift>
Outcome placeBurn(int k, bool last, double previousTime, double startAcceleration, double exhaustVelocity, Placement& p,
                  Fly&& fly, Shift&& shift)
{
    // Placement iterates until the reference direction turns by less than this (rad) and the
    // centroid moves by less than this (scaled time); a miss of 1e-5 changes the loss by
    // ~(1/2)(1e-5)^2 dV < 1e-7 m/s (A-20 is quadratic in both).
    const double placementTolerance = 1e-5;
    const int maxPlacements = 12;
    while (p.placements < maxPlacements) {
        ++p.placements;
        const double offset = thrustCentroidOffset(p.duration, startAcceleration, exhaustVelocity);
        p.startTime = k == 0 ? 0.0 : p.centroidTime - offset;
        if (k == 0)
            p.centroidTime = offset;
        if (k > 0 && !(p.startTime > previousTime))
            return {Status::NoSolution,
                    Reason("burn ") + count(k + 1) + " would start before burn " + count(k) + " ends"};
        p.run = fly(p);
        const BurnRun& run = p.run;
        if (!run.ok)
            return {run.overBudget ? Status::NotConverged : Status::NoSolution,
                    Reason("burn ") + count(k + 1) + ": " + run.reason};

        const Eigen::Vector3d rc = positionOf(run.centroid);
        const Eigen::Vector3d vc = velocityOf(run.centroid);
        const Eigen::Vector3d measuredRadial = rc.normalized();
        const Eigen::Vector3d measuredHorizontal = rc.cross(vc).normalized().cross(measuredRadial);
        const double turn = std::atan2(p.horizontal.cross(measuredHorizontal).norm(), p.horizontal.dot(measuredHorizontal));
        const double moved = shift(p);
        const double newDuration = run.duration;
        const bool durationSettled = !last || std::abs(newDuration - p.duration) < placementTolerance;
        p.radial = measuredRadial;
        p.horizontal = measuredHorizontal;
        if (moved != 0.0) {
            rotateFrame(p.radial, p.horizontal, rc.cross(vc).norm() / rc.squaredNorm() * moved);
            p.centroidTime += moved;
        }
        p.duration = newDuration;
        if (std::abs(moved) < placementTolerance && turn < placementTolerance && durationSettled)
            return {};
    }
    return {Status::NotConverged, Reason("burn ") + count(k + 1) + ": the centroid did not settle at perigee in " +
                                      count(maxPlacements) + " placements"};
}

// Where a flight is between burns: the state after the last burn (the parking orbit before
// burn 1) and its flight time.
struct FlightPoint {
    PoweredState state{};
    double time = 0.0;
};

// Where a placed burn leaves the flight: its end, startTime + duration.
inline FlightPoint endOf(const Placement& p) { return {p.run.end, p.startTime + p.run.duration}; }

// The one loop of an integrated flight, burns first .. count - 1, from its named steps:
// `steps` an object with
//   Outcome coastToPlacement(int k, bool last, const Point& from, Leg& leg):
//       the coast after the burn before to burn k (0-based): in leg, its first duration,
//       centroid or ignition and reference frame;
//   Outcome burn(int k, bool last, const Point& from, Leg& leg): burn k to its cut-off or
//       event, placed;
//   void record(int k, const Point& from, Leg& leg): measure and sample it (it may move from
//       leg).
// After each burn the flight is at endOf(leg). Leg is Placement and Point FlightPoint for the
// adaptive flights (verifySchedule, the departure); the design's fixed-grid shooting has its own.
template <class Leg = Placement, class Point, class Steps>
Outcome flyBurns(int first, int count, Point& at, Steps& steps)
{
    for (int k = first; k < count; ++k) {
        const bool last = k + 1 == count;
        Leg leg;
        if (Outcome coasted = steps.coastToPlacement(k, last, at, leg); !coasted.ok())
            return coasted;
        if (Outcome burned = steps.burn(k, last, at, leg); !burned.ok())
            return burned;
        const Point next = endOf(leg);
        steps.record(k, at, leg);
        at = next;
    }
    return {};
}

} // namespace perigee::flight
