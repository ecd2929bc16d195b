#include "perigee/departure/departure.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/singleton/solver.h"

#include "perigee/astro/kepler.h"
#include "perigee/astro/roots.h"
#include "perigee/astro/scaled.h"
#include "perigee/flight/flight.h"
#include "perigee/flight/integrate.h"

#include <Eigen/Geometry>
#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace odeint = boost::numeric::odeint;

namespace perigee {

using Eigen::Vector3d;

namespace {

constexpr double pi = constants::pi;
constexpr double twoPi = 2.0 * constants::pi;

double wrapTwoPi(double angle)
{
    const double a = std::fmod(angle, twoPi);
    return a < 0.0 ? a + twoPi : a;
}

double wrapPi(double angle)
{
    const double a = wrapTwoPi(angle);
    return a > pi ? a - twoPi : a;
}

std::string degrees(double radians, int precision = 4)
{
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(precision);
    os << radians * 180.0 / pi << " deg";
    return os.str();
}

using flight::positionOf;
using flight::powered;
using flight::velocityOf;

CoastState coastOf(const PoweredState& x) { return {x[0], x[1], x[2], x[3], x[4], x[5]}; }
Vector3d positionOf(const CoastState& x) { return {x[0], x[1], x[2]}; }
Vector3d velocityOf(const CoastState& x) { return {x[3], x[4], x[5]}; }

// The osculating two-body conic in scaled units (mu = 1).
kepler::Osculating conicOf(const Vector3d& r, const Vector3d& v) { return kepler::osculate(1.0, r, v); }

using DenseStepper = odeint::result_of::make_dense_output<odeint::runge_kutta_dopri5<CoastState>>::type;

// An integrated coast in the zonal field from (t0, x0): the next perigee passage (r.v
// crossing - to + after the apoapsis, TOMS 748 on the dense output) and the state at any
// earlier time, re-integrated from the last step boundary before it.
class ZonalArc {
public:
    ZonalArc(const ZonalCoast& rhs, double tolerance, long& evaluations, long maxEvaluations, double t0, const CoastState& x0)
        : m_rhs(rhs), m_tolerance(tolerance), m_evaluations(evaluations), m_maxEvaluations(maxEvaluations)
    {
        m_checkpoints.emplace_back(t0, x0);
    }

    // False when the budget ran out (or the orbit is not bound) before the passage.
    bool findPerigee(double periodGuess)
    {
        auto stepper = odeint::make_dense_output(m_tolerance, m_tolerance, odeint::runge_kutta_dopri5<CoastState>());
        stepper.initialize(m_checkpoints.front().second, m_checkpoints.front().first, periodGuess / 200.0);
        const double limit = m_checkpoints.front().first + 3.0 * periodGuess;
        const auto system = detail::counted(m_rhs, m_evaluations);
        auto radialSpeed = [](const CoastState& x) { return positionOf(x).dot(velocityOf(x)); };
        auto inward = [&](const CoastState& x) { return -radialSpeed(x); };
        auto checkpoint = [&](double, double, auto& dense) { m_checkpoints.emplace_back(dense.current_time(), dense.current_state()); };
        auto overBudget = [&] { return m_evaluations > m_maxEvaluations; };
        // Past the apoapsis (r.v from + to -), then to the perigee (r.v from - to +).
        const auto apoapsis = detail::integrateUntilEvent<CoastState, detail::Crossing::FromBelowAtStep>(
            stepper, system, limit, inward, checkpoint, overBudget);
        if (apoapsis.stop != detail::Stop::Event || stepper.current_time() > limit)
            return false;
        const auto perigee = detail::integrateUntilEvent<CoastState, detail::Crossing::FromBelow>(
            stepper, system, limit, radialSpeed, checkpoint, overBudget);
        if (perigee.stop != detail::Stop::Event)
            return false;
        m_checkpoints.pop_back(); // the step past the perigee: stateAt re-integrates from before it
        m_perigeeTime = perigee.time;
        stepper.calc_state(m_perigeeTime, m_perigeeState);
        return true;
    }

    double perigeeTime() const { return m_perigeeTime; }
    const CoastState& perigeeState() const { return m_perigeeState; }

    CoastState stateAt(double t) const
    {
        auto it = std::upper_bound(m_checkpoints.begin(), m_checkpoints.end(), t,
                                   [](double value, const auto& c) { return value < c.first; });
        const auto& [tc, xc] = *std::prev(it == m_checkpoints.begin() ? std::next(it) : it);
        CoastState x = xc;
        if (t > tc)
            odeint::integrate_adaptive(odeint::make_controlled(m_tolerance, m_tolerance, odeint::runge_kutta_dopri5<CoastState>()),
                                       detail::counted(m_rhs, m_evaluations), x, tc, t, (t - tc) / 4.0);
        return x;
    }

private:
    ZonalCoast m_rhs;
    double m_tolerance;
    long& m_evaluations;
    long m_maxEvaluations;
    std::vector<std::pair<double, CoastState>> m_checkpoints;
    double m_perigeeTime = 0.0;
    CoastState m_perigeeState{};
};

// One integrated burn in scaled variables (flight::integrateBurn); the last ends at the
// target J2 energy.
flight::BurnRun runBurn(const PoweredZonal& rhs, flight::Integration& integration, const PoweredState& start, double duration,
                        bool toTargetEnergy, double targetEnergy)
{
    flight::BurnRun out;
    auto energyAt = [&](const PoweredState& x) { return rhs.field.energy(positionOf(x), velocityOf(x)); };
    if (toTargetEnergy && !(energyAt(start) - targetEnergy < 0.0)) {
        // The parking circle and every coast start bound (checked), and a coast conserves the
        // J2 energy: only an integration error this large gets here.
        out.reason = "the orbit is already at or above the target energy at ignition (the coast's integrated energy "
                     "drifted; a tighter integrator tolerance may help)";
        return out;
    }
    flight::BurnSpec spec;
    spec.start = start;
    spec.duration = duration;
    spec.toTargetEnergy = toTargetEnergy;
    spec.targetEnergy = targetEnergy;
    spec.centroidTime = rhs.steering.centroidTime;
    out = flight::integrateBurn(rhs, integration, spec, energyAt);
    if (out.overBudget)
        out.reason = "the integration used its budget of " + std::to_string(integration.maxEvaluations) +
                     " right-hand-side evaluations (" + Reason(Setting::MaxEvaluations) + ")";
    return out;
}

void checkOptions(const DepartureOptions& options, const EscapeProblem& problem)
{
    requireInRange("relativeTolerance", options.relativeTolerance, limits::minRelativeTolerance, limits::maxRelativeTolerance);
    requireInRange("asymptoteRadius", options.asymptoteRadius, limits::minAsymptoteRadius, limits::maxAsymptoteRadius,
                   "parking radii");
    requireInRange("maxFunctionEvaluations", static_cast<double>(options.maxFunctionEvaluations),
                   static_cast<double>(limits::minFunctionEvaluations), static_cast<double>(limits::maxFunctionEvaluations));
    validateZonalField({problem.gravitationalParameter, options.j2, options.j2ReferenceRadius});
}

Vector3d orbitNormal(double inclination, double raan)
{
    return {std::sin(raan) * std::sin(inclination), -std::cos(raan) * std::sin(inclination), std::cos(inclination)};
}

// RAAN of the plane with normal h; 0 for an equatorial plane.
double raanOf(const Vector3d& h)
{
    const double nodeX = -h.y();
    const double nodeY = h.x();
    if (std::hypot(nodeX, nodeY) < 1e-14 * h.norm())
        return 0.0;
    return wrapTwoPi(std::atan2(nodeY, nodeX));
}

} // namespace

double rightAscensionOf(const Vector3d& d) { return wrapTwoPi(std::atan2(d.y(), d.x())); }
double declinationOf(const Vector3d& d) { return std::atan2(d.z(), std::hypot(d.x(), d.y())); }

std::vector<Eigen::Vector2d> planeTrack(double inclination, double raan, int count)
{
    requireInRange("inclination", inclination, 0.0, pi, "rad");
    requireInRange("raan", raan, -1.0e4, 1.0e4, "rad");
    requireInRange("count", count, 2, 1000000);
    const Vector3d node(std::cos(raan), std::sin(raan), 0.0);
    const Vector3d q = orbitNormal(inclination, raan).cross(node);
    std::vector<Eigen::Vector2d> points;
    points.reserve(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
        const double u = twoPi * k / (count - 1);
        const Vector3d d = std::cos(u) * node + std::sin(u) * q;
        points.emplace_back(rightAscensionOf(d), declinationOf(d));
    }
    return points;
}

Vector3d asymptoteDirection(double mu, const OrbitState& state)
{
    requireAbove("mu", mu, 0.0, std::numeric_limits<double>::max(), "m^3/s^2");
    const kepler::Osculating conic = kepler::osculate(mu, state.position, state.velocity);
    const Vector3d& h = conic.angularMomentum;
    const Vector3d& e = conic.eccentricity;
    const double ecc = e.norm();
    if (!(ecc > 1.0) || !(h.norm() > 0.0))
        throw Error("asymptoteDirection: the orbit must be a hyperbola (e > 1)");
    // True anomaly of the asymptote: 1 + e cos(nu) = 0.
    const double cosNu = -1.0 / ecc;
    const double sinNu = std::sqrt(1.0 - cosNu * cosNu);
    const Vector3d p = e / ecc;
    const Vector3d q = h.normalized().cross(p);
    return cosNu * p + sinNu * q;
}

OrbitState parkingState(const EscapeProblem& problem, const ParkingOrientation& o)
{
    problem.validate();
    requireInRange("inclination", o.inclination, 0.0, pi, "rad");
    requireInRange("raan", o.raan, -1.0e4, 1.0e4, "rad");
    requireInRange("ignition argument of latitude", o.ignitionArgumentOfLatitude, -1.0e4, 1.0e4, "rad");
    const Vector3d node(std::cos(o.raan), std::sin(o.raan), 0.0);
    const Vector3d q = orbitNormal(o.inclination, o.raan).cross(node);
    const double u = o.ignitionArgumentOfLatitude;
    const double radius = problem.parkingRadius;
    const double speed = problem.circularSpeed();
    return {radius * (std::cos(u) * node + std::sin(u) * q), speed * (-std::sin(u) * node + std::cos(u) * q)};
}

const char* departureScheduleName(DepartureSchedule schedule)
{
    return schedule == DepartureSchedule::Design ? "design" : "singleton";
}

const char* departureBranchName(DepartureBranch branch)
{
    switch (branch) {
    case DepartureBranch::Ascending: return "ascending";
    case DepartureBranch::Descending: return "descending";
    case DepartureBranch::Equatorial: return "equatorial";
    }
    return "ascending";
}

namespace {

// What a flight flies: Singleton's schedule (centroids on the perigee passages, the steering
// law) or the design engine's controls (ignition offsets from the perigee passages, pitch
// programmes). Exactly one of the two is set.
struct FlightPlan {
    double vinf = 0.0;                    // m/s, sqrt(C3 target)
    const Schedule* schedule = nullptr;
    const DesignResult* design = nullptr;
    int burnCount() const { return schedule ? schedule->burnCount() : static_cast<int>(design->burns.size()); }
};

DepartureFlight flyChecked(const EscapeProblem& problem, const FlightPlan& plan, const ParkingOrientation& orientation,
                           const DepartureOptions& options);

DepartureFlight flyPlan(const EscapeProblem& problem, const FlightPlan& plan, const ParkingOrientation& orientation,
                        const DepartureOptions& options)
{
    try {
        return flyChecked(problem, plan, orientation, options);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& error) {
        // Odeint gives up on a step it cannot shrink enough (step_adjustment_error), and
        // Boost.Math's root finders raise domain or evaluation errors on a function that rounding
        // or a loose tolerance has made inconsistent: a field or a burn the integrator cannot
        // follow is an outcome, not a broken precondition.
        DepartureFlight flight;
        flight.status = Status::NotConverged;
        flight.reason = std::string("the integrator could not continue: ") + error.what();
        return flight;
    }
}

} // namespace

DepartureFlight flyDeparture(const EscapeProblem& problem, const Schedule& schedule, const ParkingOrientation& orientation,
                             const DepartureOptions& options)
{
    problem.validate();
    checkOptions(options, problem);
    if (schedule.burns.empty())
        throw Error("schedule has no burns: it must have 1 .. " + std::to_string(limits::maxBurns));
    requireAbove("schedule.vinf", schedule.vinf, 0.0, limits::maxVinfOverEscapeSpeed * problem.escapeSpeed(), "m/s");
    for (const Burn& b : schedule.burns) {
        requireAbove("schedule burn time", b.burnTime, 0.0, 1.0e9, "s");
        requireAbove("schedule burn start mass fraction", b.startMassFraction, 0.0, 1.0);
    }
    FlightPlan plan;
    plan.vinf = schedule.vinf;
    plan.schedule = &schedule;
    return flyPlan(problem, plan, orientation, options);
}

DepartureFlight flyDesignedDeparture(const EscapeProblem& problem, const DesignResult& design,
                                     const ParkingOrientation& orientation, const DepartureOptions& options)
{
    problem.validate();
    checkOptions(options, problem);
    if (!design.ok())
        throw Error("flyDesignedDeparture: the design is not ok (" + design.reason.text() + ")");
    if (design.burns.empty() || static_cast<int>(design.burns.size()) > limits::maxBurns)
        throw Error("design has " + std::to_string(design.burns.size()) + " burns: it must have 1 .. " +
                    std::to_string(limits::maxBurns));
    const double maxVinf = limits::maxVinfOverEscapeSpeed * problem.escapeSpeed();
    requireAbove("design.c3", design.c3, 0.0, maxVinf * maxVinf, "m^2/s^2");
    for (const DesignedBurn& b : design.burns) {
        requireAbove("design burn time", b.control.burnTime, 0.0, 1.0e9, "s");
        requireAbove("design pitch time scale", b.control.pitchTimeScale, 0.0, 1.0e9, "s");
        requireInRange("design ignition offset", b.control.ignitionOffset, -1.0e9, 1.0e9, "s");
        if (b.control.pitch.empty())
            throw Error("design burn " + std::to_string(b.index) + " has no pitch programme");
        for (double c : b.control.pitch)
            requireInRange("design pitch coefficient", c, -1.0e3, 1.0e3, "rad");
    }
    FlightPlan plan;
    plan.vinf = std::sqrt(design.c3);
    plan.design = &design;
    return flyPlan(problem, plan, orientation, options);
}

namespace {
// A departure flown in scaled units (R, 1/omega_s = sqrt(R^3/mu), V0; Singleton 2.2-2; mu = 1)
// in the zonal field, through flight::flyBurns: each burn placed on the perigee passage of the
// coast before (Kepler without J2, the integrated coast with it), flown with the schedule's
// steering law or the design's pitch programme, and recorded; then the asymptote read out.
class DepartureRun {
public:
    DepartureRun(const EscapeProblem& problem, const FlightPlan& plan, const ParkingOrientation& orientation,
                 const DepartureOptions& options)
        : m_problem(problem), m_plan(plan), m_orientation(orientation), m_options(options),
          m_units(ScaledUnits::of(problem.gravitationalParameter, problem.parkingRadius)),
          m_exhaust(problem.exhaustVelocity() / m_units.speed),
          m_a0(problem.initialAcceleration() * m_units.time / m_units.speed),
          m_field{1.0, options.j2, options.j2ReferenceRadius / m_units.length},
          m_integration{options.relativeTolerance, options.relativeTolerance, options.maxFunctionEvaluations},
          m_coastRhs{m_field}, m_primer(primerRate(problem, plan.vinf) * m_units.time),
          m_targetEnergy(0.5 * std::pow(plan.vinf / m_units.speed, 2))
    {
    }

    DepartureFlight fly()
    {
        const OrbitState parking = parkingState(m_problem, m_orientation);
        flight::FlightPoint at{powered(parking.position / m_units.length, parking.velocity / m_units.speed, 1.0), 0.0};
        const double parkingEnergy = m_field.energy(positionOf(at.state), velocityOf(at.state));
        if (!(parkingEnergy < 0.0)) {
            std::ostringstream os;
            os << "the parking circle is not bound in this field: its J2 energy v^2/2 + U is " << parkingEnergy
               << " mu/R (J2 (Re/R)^2 = " << m_field.j2 * m_field.referenceRadius * m_field.referenceRadius
               << "; the field is far from a point mass)";
            return stop(Status::NoSolution, os.str());
        }
        const flight::Outcome outcome = flight::flyBurns(m_plan.burnCount(), at, *this);
        if (!outcome.ok())
            return stop(outcome.status, outcome.reason);
        return finish(at);
    }

    // flight::flyBurns's steps. The coast to burn k + 1: its first duration and the perigee
    // passage of the coast before it (burns 2..N), with the frame there.
    flight::Outcome coastToPlacement(int k, bool last, const flight::FlightPoint& from, flight::Placement& p)
    {
        const int count = m_plan.burnCount();
        BurnContext& c = m_burn;
        c.arc.reset();
        c.perigeeTime = 0.0;
        c.from = from;
        c.startAcceleration = m_a0 / from.state[6];
        c.before = conicOf(positionOf(from.state), velocityOf(from.state));
        c.energyBefore = m_field.energy(positionOf(from.state), velocityOf(from.state));
        if (k > 0 && !(c.energyBefore < 0.0 && c.before.energy < 0.0))
            return {Status::NoSolution, "the orbit escaped after burn " + std::to_string(k) + " of " + std::to_string(count)};
        c.designed = m_plan.design ? &m_plan.design->burns[static_cast<std::size_t>(k)] : nullptr;
        p.duration = firstDuration(k, last);
        if (!(p.duration * c.startAcceleration / m_exhaust < 1.0))
            return {Status::NoSolution, "burn " + std::to_string(k + 1) + " would spend the whole mass"};
        return findPerigee(k, p);
    }

    // Burn k + 1: the design's at its ignition offset from the perigee passage, or the
    // schedule's placed with its centroid there.
    flight::Outcome burn(int k, bool last, const flight::FlightPoint& from, flight::Placement& p)
    {
        BurnContext& c = m_burn;
        PoweredZonal rhs{m_field, m_a0, m_exhaust, {}};
        if (c.designed) {
            p.startTime = k == 0 ? 0.0 : c.perigeeTime + c.designed->control.ignitionOffset / m_units.time;
            if (k > 0 && !(p.startTime > from.time))
                return {Status::NoSolution, "burn " + std::to_string(k + 1) + " would start before burn " +
                                                std::to_string(k) + " ends (J2 moved the perigee passage)"};
            // Burn time from 0 at ignition (runBurn's clock).
            const PitchProgramme pitch{c.designed->control.pitch, 0.0, c.designed->control.pitchTimeScale / m_units.time};
            rhs.pitch = &pitch;
            rhs.steering.centroidTime = 0.0;
            p.run = runBurn(rhs, m_integration, coastTo(k, p.startTime), p.duration, last, m_targetEnergy);
            if (!p.run.ok)
                return {p.run.overBudget ? Status::NotConverged : Status::NoSolution,
                        "burn " + std::to_string(k + 1) + ": " + p.run.reason};
            p.centroidTime = p.startTime + thrustCentroidOffset(p.run.duration, c.startAcceleration, m_exhaust);
            return {};
        }
        p.centroidTime = c.perigeeTime;
        auto fly = [&](const flight::Placement& placed) {
            rhs.steering = ThrustSteering{m_options.steering, placed.horizontal, placed.radial,
                                          placed.centroidTime - placed.startTime, m_primer};
            return runBurn(rhs, m_integration, coastTo(k, placed.startTime), placed.duration, last, m_targetEnergy);
        };
        // The centroid stays on the perigee passage of the coast before.
        auto stays = [](const flight::Placement&) { return 0.0; };
        return flight::placeBurn(k, last, from.time, c.startAcceleration, m_exhaust, p, fly, stays);
    }

    // Burn k + 1's times, impulse and orbit after; the J2 energy error of the coast before it.
    void record(int k, const flight::FlightPoint& from, const flight::Placement& p)
    {
        const BurnContext& c = m_burn;
        const flight::BurnRun& run = p.run;
        const kepler::Osculating after = conicOf(positionOf(run.end), velocityOf(run.end));
        DepartureBurn b;
        b.index = k + 1;
        b.startTime = p.startTime * m_units.time;
        b.centroidTime = p.centroidTime * m_units.time;
        b.perigeePassage = c.perigeeTime * m_units.time;
        b.burnTime = run.duration * m_units.time;
        b.impulse = m_exhaust * std::log(from.state[6] / run.end[6]) * m_units.speed;
        b.apseDirection = after.eccentricity.normalized();
        b.apseRightAscension = rightAscensionOf(b.apseDirection);
        b.apseDeclination = declinationOf(b.apseDirection);
        b.raan = raanOf(after.angularMomentum);
        b.inclination = std::acos(std::clamp(after.angularMomentum.normalized().z(), -1.0, 1.0));
        if (k > 0) {
            // The coast's J2 energy: from the end of burn k to the start of burn k + 1.
            const PoweredState coastEnd = coastTo(k, p.startTime);
            b.coastEnergyError = std::abs(m_field.energy(positionOf(coastEnd), velocityOf(coastEnd)) - c.energyBefore) /
                                 std::abs(c.energyBefore);
        }
        m_flight.burns.push_back(b);
    }

private:
    // The design's duration (the last burn's as flown), or the schedule's; the schedule's last
    // burn from the impulse still owed plus its Robbins loss.
    double firstDuration(int k, bool last) const
    {
        const BurnContext& c = m_burn;
        if (c.designed)
            return (last ? c.designed->burnTime : c.designed->control.burnTime) / m_units.time;
        const Burn& scheduled = m_plan.schedule->burns[static_cast<std::size_t>(k)];
        if (!(last && k > 0))
            return scheduled.burnTime / m_units.time;
        const double owed =
            flight::costToGo(m_targetEnergy, c.before.energy, c.before.perigeeRadius) + scheduled.gravityLoss / m_units.speed;
        return flight::burnTimeFor(owed, m_exhaust, c.startAcceleration);
    }

    // The perigee passage of the coast before burn k + 1 and the frame there (burn 1: the
    // circle's at its centroid).
    flight::Outcome findPerigee(int k, flight::Placement& p)
    {
        BurnContext& c = m_burn;
        const Vector3d rPrev = positionOf(c.from.state);
        const Vector3d vPrev = velocityOf(c.from.state);
        Vector3d radial;
        Vector3d normal = c.before.angularMomentum.normalized();
        if (k == 0) {
            const double offset = thrustCentroidOffset(p.duration, c.startAcceleration, m_exhaust);
            radial = std::cos(offset) * rPrev + std::sin(offset) * vPrev;
        } else if (!m_field.hasJ2()) {
            c.perigeeTime = c.from.time + kepler::timeToNextPerigee(1.0, rPrev, vPrev);
            radial = keplerPropagate(1.0, {rPrev, vPrev}, c.perigeeTime - c.from.time).position;
        } else {
            const long budget = m_options.maxFunctionEvaluations;
            long& evaluations = m_integration.evaluations;
            c.arc.emplace(m_coastRhs, m_options.relativeTolerance, evaluations, budget, c.from.time, coastOf(c.from.state));
            const double period = twoPi * std::pow(-0.5 / c.before.energy, 1.5);
            if (!c.arc->findPerigee(period))
                return {evaluations > budget ? Status::NotConverged : Status::NoSolution,
                        "coast " + std::to_string(k) + ": no perigee passage was found" +
                            (evaluations > budget ? " within the evaluation budget" : "")};
            c.perigeeTime = c.arc->perigeeTime();
            radial = positionOf(c.arc->perigeeState());
            normal = radial.cross(velocityOf(c.arc->perigeeState())).normalized();
        }
        radial.normalize();
        p.radial = radial;
        p.horizontal = normal.cross(radial);
        return {};
    }

    // The state at `time` on the coast before burn k + 1 (burn 1 starts where the flight is).
    PoweredState coastTo(int k, double time) const
    {
        const BurnContext& c = m_burn;
        const double startMass = c.from.state[6];
        if (k == 0)
            return c.from.state;
        if (!m_field.hasJ2()) {
            const OrbitState s = keplerPropagate(1.0, {positionOf(c.from.state), velocityOf(c.from.state)}, time - c.from.time);
            return powered(s.position, s.velocity, startMass);
        }
        const CoastState s = c.arc->stateAt(time);
        return powered(positionOf(s), velocityOf(s), startMass);
    }

    DepartureFlight stop(Status status, Reason reason)
    {
        m_flight.status = status;
        m_flight.reason = std::move(reason);
        m_flight.functionEvaluations = m_integration.evaluations;
        return m_flight;
    }

    // The flight after the last burn: its C3 against the target, and the asymptote.
    DepartureFlight finish(const flight::FlightPoint& at)
    {
        const Vector3d rFinal = positionOf(at.state);
        const Vector3d vFinal = velocityOf(at.state);
        m_flight.finalState = {rFinal * m_units.length, vFinal * m_units.speed};
        // C3 of the state returned, in SI: what a caller computes from finalState.
        const ZonalField siField{m_problem.gravitationalParameter, m_options.j2, m_options.j2ReferenceRadius};
        m_flight.c3 = 2.0 * siField.energy(m_flight.finalState.position, m_flight.finalState.velocity);
        m_flight.finalVinf = std::sqrt(std::max(0.0, m_flight.c3));
        m_flight.totalTime = at.time * m_units.time;
        m_flight.propellantFraction = 1.0 - at.state[6];
        m_flight.integratedLoss = m_problem.exhaustVelocity() * -std::log(at.state[6]) - requiredImpulse(m_problem, m_plan.vinf);
        // The energy event is a root in the burn's own time; whether it met the target is measured
        // here, on the state returned: far below the parking orbit's energy scale, the rounding of
        // v^2/2 - mu/r alone (~1e-16 mu/R) can exceed the tolerance.
        const double c3Target = m_plan.vinf * m_plan.vinf;
        const double c3Miss = std::abs(m_flight.c3 / c3Target - 1.0);
        if (!(c3Miss <= limits::departureC3Tolerance)) {
            std::ostringstream os;
            os << "the last burn ended at C3 = " << m_flight.c3 << " m^2/s^2, " << c3Miss << " relative from the target "
               << c3Target << " (more than " << limits::departureC3Tolerance
               << "): the energy event could not be resolved in double precision (a target energy of "
               << m_targetEnergy << " mu/R reached with a thrust of " << m_a0 << " times the parking orbit's gravity)";
            return stop(Status::NotConverged, os.str());
        }
        if (!(conicOf(rFinal, vFinal).eccentricity.norm() > 1.0))
            return stop(Status::NoSolution, "the final orbit is not a hyperbola");
        OrbitState far{rFinal, vFinal};
        if (m_field.hasJ2() && !coastOut(at.state, far))
            return stop(Status::NotConverged, "the departure coast used the evaluation budget before reaching " +
                                                  std::to_string(m_options.asymptoteRadius) + " parking radii");
        if (!(conicOf(far.position, far.velocity).eccentricity.norm() > 1.0) || !far.position.allFinite() || !far.velocity.allFinite())
            return stop(Status::NoSolution, "the departure coast is not a hyperbola at the read-out radius");
        m_flight.asymptote = asymptoteDirection(1.0, far);
        m_flight.rightAscension = rightAscensionOf(m_flight.asymptote);
        m_flight.declination = declinationOf(m_flight.asymptote);
        m_flight.functionEvaluations = m_integration.evaluations;
        m_flight.status = Status::Ok;
        return m_flight;
    }

    // Out to asymptoteRadius on the integrated coast: stop at the first step past it. False
    // when the budget ran out first.
    bool coastOut(const PoweredState& end, OrbitState& far)
    {
        const double tol = m_options.relativeTolerance;
        long& evaluations = m_integration.evaluations;
        auto stepper = odeint::make_controlled(tol, tol, odeint::runge_kutta_dopri5<CoastState>());
        CoastState x = coastOf(end);
        double t = 0.0;
        double dt = 0.01;
        while (positionOf(x).norm() < m_options.asymptoteRadius) {
            if (evaluations > m_options.maxFunctionEvaluations)
                return false;
            if (stepper.try_step(detail::counted(m_coastRhs, evaluations), x, t, dt) == odeint::fail)
                continue;
        }
        far = {positionOf(x), velocityOf(x)};
        return true;
    }

    // The burn being flown, from its coast to its record.
    struct BurnContext {
        flight::FlightPoint from;
        double startAcceleration = 0.0;
        kepler::Osculating before;
        double energyBefore = 0.0;
        const DesignedBurn* designed = nullptr;
        std::optional<ZonalArc> arc; // the J2 coast before the burn
        double perigeeTime = 0.0;
    };

    const EscapeProblem& m_problem;
    const FlightPlan& m_plan;
    const ParkingOrientation& m_orientation;
    const DepartureOptions& m_options;
    const ScaledUnits m_units;
    const double m_exhaust;     // scaled c
    const double m_a0;          // scaled F/m0
    const ZonalField m_field;   // scaled
    flight::Integration m_integration;
    const ZonalCoast m_coastRhs;
    const double m_primer;      // scaled |lambda-dot|
    const double m_targetEnergy;
    BurnContext m_burn;
    DepartureFlight m_flight;
};

DepartureFlight flyChecked(const EscapeProblem& problem, const FlightPlan& plan, const ParkingOrientation& orientation,
                           const DepartureOptions& options)
{
    return DepartureRun(problem, plan, orientation, options).fly();
}
} // namespace

namespace {

double angleBetween(const Vector3d& a, const Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

Vector3d unitFromRaDec(double ra, double dec)
{
    return {std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra), std::sin(dec)};
}

// One aim: the schedule or design chosen, the point-mass sweep measured, then each branch's
// ignition point solved (with J2, by a bracket search on DLA at RAAN 0) and flown.
class AimRun {
public:
    AimRun(const EscapeProblem& problem, int burns, const AsymptoteTarget& target, double inclination,
           const DepartureOptions& options)
        : m_problem(problem), m_burns(burns), m_target(target), m_inclination(inclination), m_options(options),
          m_equatorial(std::sin(inclination) < 1e-12), m_targetDirection(unitFromRaDec(target.rightAscension, target.declination))
    {
    }

    DepartureAim run()
    {
        const double dla = m_target.declination;
        m_aim.leastInclination = std::abs(dla);
        const double reach = std::min(m_inclination, pi - m_inclination);
        if (std::abs(dla) > reach + 1e-12 || (m_equatorial && dla != 0.0)) {
            m_aim.status = Status::OutOfRange;
            m_aim.reason = "DLA = " + degrees(dla) + " is out of reach of a parking orbit inclined " + degrees(m_inclination) +
                           ": the plane only reaches declinations within +-" + degrees(reach) + "; it needs an inclination of " +
                           degrees(std::abs(dla)) + " to " + degrees(pi - std::abs(dla));
            return m_aim;
        }
        if (!chooseSchedule())
            return m_aim;
        // The point-mass sweep from ignition to asymptote, the same for every plane.
        DepartureOptions pointMass = m_options;
        pointMass.j2 = 0.0;
        const DepartureFlight reference = fly({m_inclination, 0.0, 0.0}, pointMass);
        if (!reference.ok()) {
            m_aim.status = reference.status;
            m_aim.reason = "the point-mass flight failed: " + reference.reason;
            return m_aim;
        }
        const OrbitState p = parkingState(m_problem, {m_inclination, 0.0, 0.0});
        const Vector3d h = p.position.cross(p.velocity).normalized();
        const Vector3d r0 = p.position.normalized();
        m_aim.inPlaneSweep = wrapTwoPi(std::atan2(r0.cross(reference.asymptote).dot(h), r0.dot(reference.asymptote)));
        const std::vector<DepartureBranch> branches = m_equatorial ? std::vector<DepartureBranch>{DepartureBranch::Equatorial}
                                                                   : std::vector<DepartureBranch>{DepartureBranch::Ascending,
                                                                                                  DepartureBranch::Descending};
        for (DepartureBranch branch : branches)
            m_aim.solutions.push_back(aimBranch(branch));
        m_aim.status = Status::NoSolution;
        for (const AimedDeparture& s : m_aim.solutions)
            if (s.ok())
                m_aim.status = Status::Ok;
        if (m_aim.status != Status::Ok)
            m_aim.reason = m_aim.solutions.empty() ? "no solution" : m_aim.solutions.front().reason;
        else if (!m_scheduleNote.empty())
            m_aim.reason = m_scheduleNote; // e.g. Infeasible: the schedule breaks the short-burn limit
        return m_aim;
    }

private:
    DepartureFlight fly(const ParkingOrientation& orientation, const DepartureOptions& o) const
    {
        return m_aim.schedule ? flyDeparture(m_problem, *m_aim.schedule, orientation, o)
                              : flyDesignedDeparture(m_problem, *m_aim.design, orientation, o);
    }

    // Singleton's schedule or the design engine's burns; false (the aim's status and reason
    // set) when there is none to fly.
    bool chooseSchedule()
    {
        m_aim.scheduleKind = m_options.schedule;
        if (m_options.schedule == DepartureSchedule::Singleton) {
            ScheduleResult sr = solveForVinf(m_problem, std::sqrt(m_target.c3), m_burns, 0.0);
            m_aim.scheduleStatus = sr.status;
            if (!sr.schedule) {
                m_aim.status = sr.status;
                m_aim.reason = sr.reason;
                return false;
            }
            if (sr.status == Status::Infeasible) {
                // His schedule assumes short burns (Tb within Tb_max = sqrt(R^3/mu)); flown past
                // that, its losses and timing are no longer his.
                m_aim.status = Status::Infeasible;
                m_aim.reason = "Singleton's schedule breaks his short-burn limit (" + sr.reason +
                               "): fly the design engine's burns instead (" + Reason(Setting::DesignSchedule) + ")";
                return false;
            }
            m_aim.schedule = *sr.schedule;
            if (sr.status != Status::Ok)
                m_scheduleNote = sr.reason;
            return true;
        }
        DesignResult design;
        try {
            design = designDeparture(m_problem, m_target.c3, m_burns, m_options.design);
        } catch (const Error&) {
            throw;
        } catch (const std::exception& error) {
            design.status = Status::NotConverged;
            design.reason = std::string("it could not continue: ") + error.what();
        }
        m_aim.scheduleStatus = design.status;
        if (!design.ok()) {
            m_aim.status = design.status;
            m_aim.reason = "the design engine has no " + std::to_string(m_burns) + "-burn design: " + design.reason;
            return false;
        }
        m_aim.design = std::move(design);
        return true;
    }

    // The point-mass orientation of a branch, by spherical trigonometry (see the header).
    ParkingOrientation pointMassOrientation(DepartureBranch branch) const
    {
        const double sweep = m_aim.inPlaneSweep;
        const double rla = m_target.rightAscension;
        if (m_equatorial) {
            // RAAN 0; the asymptote's RA is +-(u_inf), + prograde, - retrograde.
            return {m_inclination, 0.0, wrapTwoPi(retrograde() * rla - sweep)};
        }
        const double sinU = std::clamp(std::sin(m_target.declination) / std::sin(m_inclination), -1.0, 1.0);
        const double uInf = branch == DepartureBranch::Ascending ? std::asin(sinU) : pi - std::asin(sinU);
        const double raan = rla - std::atan2(std::cos(m_inclination) * std::sin(uInf), std::cos(uInf));
        return {m_inclination, wrapTwoPi(raan), wrapTwoPi(uInf - sweep)};
    }

    double retrograde() const { return std::cos(m_inclination) < 0.0 ? -1.0 : 1.0; }

    AimedDeparture aimBranch(DepartureBranch branch) const
    {
        AimedDeparture s;
        s.branch = branch;
        s.noJ2 = pointMassOrientation(branch);
        s.orientation = s.noJ2;
        s.asymptoteIfJ2Ignored = m_targetDirection;
        if (m_options.j2 != 0.0 && !aimWithJ2(s))
            return s;
        s.raanBias = m_equatorial ? 0.0 : wrapPi(s.orientation.raan - s.noJ2.raan);
        s.ignitionBias = wrapPi(s.orientation.ignitionArgumentOfLatitude - s.noJ2.ignitionArgumentOfLatitude);
        s.flight = fly(s.orientation, m_options);
        s.status = s.flight.status;
        s.reason = s.flight.reason;
        if (s.flight.ok())
            checkAimed(s);
        return s;
    }

    // With J2: DLA depends on the ignition point only; solve it at RAAN 0, then RAAN = RLA - RA.
    // False (s's status and reason set) when no ignition point is found.
    bool aimWithJ2(AimedDeparture& s) const
    {
        double u = s.noJ2.ignitionArgumentOfLatitude;
        if (!m_equatorial && !solveIgnition(s, u))
            return false;
        const DepartureFlight atZero = fly({m_inclination, 0.0, u}, m_options);
        if (!atZero.ok()) {
            s.status = atZero.status;
            s.reason = atZero.reason;
            return false;
        }
        const double rla = m_target.rightAscension;
        if (m_equatorial) {
            // RA = RA(0) +- u (prograde/retrograde): u = +-(RLA - RA(0)) + u.
            s.orientation = {m_inclination, 0.0, wrapTwoPi(u + retrograde() * wrapPi(rla - atZero.rightAscension))};
        } else {
            s.orientation = {m_inclination, wrapTwoPi(rla - atZero.rightAscension), wrapTwoPi(u)};
        }
        const DepartureFlight ignored = fly(s.noJ2, m_options);
        if (ignored.ok()) {
            s.missIfJ2Ignored = angleBetween(ignored.asymptote, m_targetDirection);
            s.asymptoteIfJ2Ignored = ignored.asymptote;
        } else
            s.missIfJ2Ignored = std::numeric_limits<double>::quiet_NaN();
        return true;
    }

    // The ignition argument of latitude u at RAAN 0 whose J2 flight ends at the target DLA:
    // bracketed outward from the point-mass answer, no further than the branch's own half
    // (u_inf within +-90 deg of its crest), in steps doubling from 0.01 rad, then TOMS 748.
    bool solveIgnition(AimedDeparture& s, double& u) const
    {
        Reason failure;
        Status failureStatus = Status::NoSolution;
        const DepartureBranch branch = s.branch;
        const double direction = branch == DepartureBranch::Ascending ? 1.0 : -1.0; // sign of dDec/du
        const double centre = (branch == DepartureBranch::Ascending ? 0.0 : pi) - m_aim.inPlaneSweep;
        auto gap = [&](double offset) {
            const DepartureFlight f = fly({m_inclination, 0.0, centre + offset}, m_options);
            if (!f.ok()) {
                failure = f.reason;
                failureStatus = f.status;
                return std::numeric_limits<double>::quiet_NaN();
            }
            return direction * (f.declination - m_target.declination);
        };
        const double crest = pi / 2.0;
        const detail::Bracket b = detail::expandBracket(gap, wrapPi(u - centre), -crest, crest, 0.01, 2.0);
        auto failed = [&](Status status, Reason reason) {
            s.status = status;
            s.reason = std::move(reason);
            return false;
        };
        if (!b.finite())
            return failed(failureStatus, "a flight in the ignition-point search failed: " + failure);
        if (b.glo == 0.0) {
            u = centre + b.lo;
            return true;
        }
        if (!b.found)
            return failed(Status::NoSolution, std::string("with J2 the ") + departureBranchName(branch) +
                                                  " branch does not reach DLA = " + degrees(m_target.declination) +
                                                  " from an orbit inclined " + degrees(m_inclination) +
                                                  " (J2 moves the reachable band); raise the inclination");
        std::pair<double, double> root{b.lo, b.hi};
        int evaluations = 0;
        try {
            root = detail::refineBracket(gap, b.lo, b.hi, b.glo, b.ghi, evaluations, 44, 60);
        } catch (const std::exception& error) {
            // A declination that rounding or a loose tolerance made inconsistent.
            failure = error.what();
            failureStatus = Status::NotConverged;
        }
        if (!failure.empty())
            return failed(failureStatus, "a flight in the ignition-point search failed: " + failure);
        u = centre + 0.5 * (root.first + root.second);
        return true;
    }

    // Measured on the flight returned, as the fuzz harness does.
    void checkAimed(AimedDeparture& s) const
    {
        const double miss = angleBetween(s.flight.asymptote, m_targetDirection);
        const double c3Miss = std::abs(s.flight.c3 / m_target.c3 - 1.0);
        if (!(miss <= limits::departureAimTolerance)) {
            s.status = Status::NotConverged;
            s.reason = "the aimed flight's asymptote is " + degrees(miss, 7) + " from the target (more than " +
                       degrees(limits::departureAimTolerance, 7) + "); a tighter integrator tolerance may help";
        } else if (!(c3Miss <= limits::departureC3Tolerance)) {
            std::ostringstream os;
            os << "the aimed flight ends at C3 " << c3Miss << " relative from the target (more than "
               << limits::departureC3Tolerance << ")";
            s.status = Status::NotConverged;
            s.reason = os.str();
        }
    }

    const EscapeProblem& m_problem;
    const int m_burns;
    const AsymptoteTarget& m_target;
    const double m_inclination;
    const DepartureOptions& m_options;
    const bool m_equatorial;
    const Vector3d m_targetDirection;
    Reason m_scheduleNote; // a caveat of an ok schedule, reported with an ok aim
    DepartureAim m_aim;
};

} // namespace

DepartureAim aimDeparture(const EscapeProblem& problem, int burns, const AsymptoteTarget& target, double inclination,
                          const DepartureOptions& options)
{
    problem.validate();
    checkOptions(options, problem);
    const double maxVinf = limits::maxVinfOverEscapeSpeed * problem.escapeSpeed();
    requireAbove("C3", target.c3, 0.0, maxVinf * maxVinf, "m^2/s^2");
    requireInRange("RLA", target.rightAscension, -1.0e4, 1.0e4, "rad");
    requireInRange("DLA", target.declination, -pi / 2.0, pi / 2.0, "rad");
    requireInRange("inclination", inclination, 0.0, pi, "rad");
    requireInRange("burns", burns, 1, limits::maxBurns);
    return AimRun(problem, burns, target, inclination, options).run();
}

namespace {
LoiterRates loiterRatesChecked(const EscapeProblem& problem, double inclination, const LoiterState& epoch,
                               const DepartureOptions& options);
} // namespace

LoiterRates loiterRates(const EscapeProblem& problem, double inclination, const LoiterState& epoch,
                        const DepartureOptions& options)
{
    try {
        return loiterRatesChecked(problem, inclination, epoch, options);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& error) {
        // As the "no two passages" case below: the rates of this orbit cannot be measured.
        throw Error(std::string("loiterRates: the loitering coast could not be integrated: ") + error.what());
    }
}

namespace {
LoiterRates loiterRatesChecked(const EscapeProblem& problem, double inclination, const LoiterState& epoch,
                               const DepartureOptions& options)
{
    requireInRange("RAAN at epoch", epoch.raan, -1.0e4, 1.0e4, "rad");
    requireInRange("argument of latitude at epoch", epoch.argumentOfLatitude, -1.0e4, 1.0e4, "rad");
    problem.validate();
    checkOptions(options, problem);
    requireInRange("inclination", inclination, 0.0, pi, "rad");
    const bool equatorial = std::sin(inclination) < 1e-12;
    LoiterRates rates;
    rates.nodalPeriod = problem.circularPeriod();
    rates.firstNodeRaan = equatorial ? 0.0 : wrapTwoPi(epoch.raan);
    if (options.j2 == 0.0) {
        rates.firstNodeTime = wrapTwoPi(-epoch.argumentOfLatitude) / twoPi * rates.nodalPeriod;
        return rates;
    }
    // Scaled: R, sqrt(R^3/mu).
    const ZonalField field{1.0, options.j2, options.j2ReferenceRadius / problem.parkingRadius};
    long evaluations = 0;
    const ZonalCoast rhs{field};
    const OrbitState s0 = parkingState(problem, {inclination, equatorial ? 0.0 : epoch.raan, epoch.argumentOfLatitude});
    const Vector3d r0 = s0.position / problem.parkingRadius;
    const Vector3d v0 = s0.velocity / problem.circularSpeed();
    const CoastState x0{r0.x(), r0.y(), r0.z(), v0.x(), v0.y(), v0.z()};
    // Ascending node: z crossing - to +; in the equator, crossing y = 0 with x > 0 along the motion.
    const double sense = std::cos(inclination) > 0.0 ? 1.0 : -1.0;
    auto crossing = [equatorial, sense](const CoastState& x) { return equatorial ? sense * x[1] : x[2]; };
    auto stepper = odeint::make_dense_output(options.relativeTolerance, options.relativeTolerance,
                                             odeint::runge_kutta_dopri5<CoastState>());
    stepper.initialize(x0, 0.0, 0.01);
    const auto system = detail::counted(rhs, evaluations);
    auto stopped = [&] { return !(evaluations < options.maxFunctionEvaluations && stepper.current_time() < 6.0 * twoPi); };
    auto nothing = [](double, double, auto&) {};
    CoastState probe{};
    std::vector<std::pair<double, double>> passages; // time (scaled), RAAN
    while (true) {
        const auto crossed = detail::integrateUntilEvent<CoastState, detail::Crossing::FromBelow>(
            stepper, system, std::numeric_limits<double>::infinity(), crossing, nothing, stopped);
        if (crossed.stop != detail::Stop::Event)
            break;
        if (equatorial && !(stepper.current_state()[0] > 0.0))
            continue;
        const double t = crossed.time;
        stepper.calc_state(t, probe);
        passages.emplace_back(t, equatorial ? 0.0 : raanOf(positionOf(probe).cross(velocityOf(probe))));
        if (passages.size() == 2) {
            const double unit = problem.maxBurnTime();
            rates.firstNodeTime = passages[0].first * unit;
            rates.firstNodeRaan = passages[0].second;
            rates.nodalPeriod = (passages[1].first - passages[0].first) * unit;
            rates.nodeRate = equatorial ? 0.0 : wrapPi(passages[1].second - passages[0].second) / rates.nodalPeriod;
            return rates;
        }
    }
    throw Error("loiterRates: no two nodal passages within the evaluation budget (maxFunctionEvaluations)");
}
} // namespace

std::vector<DepartureWindow> departureWindows(const EscapeProblem& problem, const DepartureAim& aim, double inclination,
                                              const LoiterState& epoch, double windowLength, const DepartureOptions& options,
                                              int maxWindows)
{
    requireAbove("window length", windowLength, 0.0, 1.0e9, "s");
    requireInRange("RAAN at epoch", epoch.raan, -1.0e4, 1.0e4, "rad");
    requireInRange("argument of latitude at epoch", epoch.argumentOfLatitude, -1.0e4, 1.0e4, "rad");
    requireInRange("maxWindows", maxWindows, 1, 100000);
    const LoiterRates rates = loiterRates(problem, inclination, epoch, options);
    const double period = rates.nodalPeriod;
    std::vector<DepartureWindow> windows;
    for (const AimedDeparture& s : aim.solutions) {
        if (!s.ok())
            continue;
        // Passages of the ignition point: t_0 + k T_N, the earliest at or after the epoch.
        double first = rates.firstNodeTime + wrapTwoPi(s.orientation.ignitionArgumentOfLatitude) / twoPi * period;
        if (first - period >= 0.0)
            first -= period;
        const double raanAt0 = rates.firstNodeRaan - rates.nodeRate * rates.firstNodeTime; // secular node at the epoch
        auto add = [&](double t) {
            DepartureWindow w;
            w.branch = s.branch;
            w.startTime = t;
            w.loiterRevolutions = t / period;
            w.raan = s.branch == DepartureBranch::Equatorial ? 0.0 : wrapTwoPi(raanAt0 + rates.nodeRate * t);
            w.raanError = s.branch == DepartureBranch::Equatorial ? 0.0 : wrapPi(w.raan - s.orientation.raan);
            windows.push_back(w);
        };
        int count = 0;
        const bool everyPassage = s.branch == DepartureBranch::Equatorial ||
                                  (rates.nodeRate == 0.0 && std::abs(wrapPi(raanAt0 - s.orientation.raan)) < 1e-9);
        if (everyPassage) {
            for (double t = first; t <= windowLength && count < maxWindows; t += period, ++count)
                add(t);
            continue;
        }
        if (rates.nodeRate == 0.0)
            continue;
        // Node times t* = (RAAN_sol - RAAN_e + 2 pi m) / rate, m chosen so t* >= 0.
        const double cycle = twoPi / std::abs(rates.nodeRate);
        const double gap = rates.nodeRate < 0.0 ? wrapTwoPi(raanAt0 - s.orientation.raan)
                                                : wrapTwoPi(s.orientation.raan - raanAt0);
        for (double tStar = gap / std::abs(rates.nodeRate); tStar <= windowLength && count < maxWindows; tStar += cycle) {
            const double k = std::max(0.0, std::round((tStar - first) / period));
            const double t = first + k * period;
            if (t <= windowLength) {
                add(t);
                ++count;
            }
        }
    }
    std::stable_sort(windows.begin(), windows.end(),
                     [](const DepartureWindow& a, const DepartureWindow& b) { return a.startTime < b.startTime; });
    return windows;
}

} // namespace perigee
