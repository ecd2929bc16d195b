#include "common.h"

#include "perigee/astro/kepler.h"
#include "perigee/astro/scaled.h"
#include "perigee/flight/flight.h"
#include "perigee/flight/integrate.h"
#include "perigee/singleton/solver.h"

#include <Eigen/Geometry>
#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace odeint = boost::numeric::odeint;

namespace perigee::departure {

namespace {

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
                        bool toTargetEnergy, double targetEnergy, double sampleSpacing = 0.0)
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
    spec.toCutOff = toTargetEnergy;
    spec.cutOff.energy = targetEnergy;
    spec.centroidTime = rhs.steering.centroidTime;
    spec.sampleSpacing = sampleSpacing;
    out = flight::integrateBurn(rhs, integration, spec, energyAt);
    if (out.overBudget)
        out.reason = evaluationBudgetReason("the integration", integration.maxEvaluations);
    return out;
}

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
          m_coastRhs{m_field}, m_primer(primerRate(problem, Target::fromVinf(plan.vinf)) * m_units.time),
          m_targetEnergy(0.5 * std::pow(plan.vinf / m_units.speed, 2))
    {
    }

    DepartureFlight fly()
    {
        const OrbitState parking = parkingState(m_problem, m_orientation);
        flight::FlightPoint at{powered(parking.position / m_units.length, parking.velocity / m_units.speed, 1.0), 0.0};
        const double parkingEnergy = m_field.energy(positionOf(at.state), velocityOf(at.state));
        if (!(parkingEnergy < 0.0)) {
            return stop(Status::NoSolution, "the parking circle is not bound in this field: its J2 energy v^2/2 + U is " +
                                                Reason(ratio(parkingEnergy, 6)) + " mu/R (J2 (Re/R)^2 = " +
                                                ratio(m_field.j2 * m_field.referenceRadius * m_field.referenceRadius, 6) +
                                                "; the field is far from a point mass)");
        }
        const flight::Outcome outcome = flight::flyBurns(0, m_plan.burnCount(), at, *this);
        if (!outcome.ok())
            return stop(outcome.status, outcome.reason);
        return finish(at);
    }

    // flight::flyBurns's steps. The coast to burn k + 1: its first duration and the perigee
    // passage of the coast before it (burns 2..N), with the frame there.
    flight::Outcome coastToPlacement(int k, bool last, const flight::FlightPoint& from, flight::Placement& p)
    {
        const int burns = m_plan.burnCount();
        BurnContext& c = m_burn;
        c.arc.reset();
        c.perigeeTime = 0.0;
        c.from = from;
        c.startAcceleration = m_a0 / from.state[6];
        c.before = conicOf(positionOf(from.state), velocityOf(from.state));
        c.energyBefore = m_field.energy(positionOf(from.state), velocityOf(from.state));
        if (k > 0 && !(c.energyBefore < 0.0 && c.before.energy < 0.0))
            return {Status::NoSolution, "the orbit escaped after burn " + Reason(count(k)) + " of " + count(burns)};
        c.designed = m_plan.design ? &m_plan.design->burns[static_cast<std::size_t>(k)] : nullptr;
        p.duration = firstDuration(k, last);
        if (!(p.duration * c.startAcceleration / m_exhaust < 1.0))
            return {Status::NoSolution, "burn " + Reason(count(k + 1)) + " would spend the whole mass"};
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
                return {Status::NoSolution, "burn " + Reason(count(k + 1)) + " would start before burn " +
                                                count(k) + " ends (J2 moved the perigee passage)"};
            // Burn time from 0 at ignition (runBurn's clock).
            const PitchProgramme pitch = pitchProgrammeOf(c.designed->control, 0.0, m_units.time);
            rhs.pitch = &pitch;
            rhs.steering.centroidTime = 0.0;
            const PoweredState start = coastTo(k, p.startTime);
            p.run = runBurn(rhs, m_integration, start, p.duration, last, m_targetEnergy, sampleSpacing(start, p.duration));
            if (!p.run.ok)
                return {p.run.overBudget ? Status::NotConverged : Status::NoSolution,
                        "burn " + Reason(count(k + 1)) + ": " + p.run.reason};
            p.centroidTime = p.startTime + thrustCentroidOffset(p.run.duration, c.startAcceleration, m_exhaust);
            return {};
        }
        p.centroidTime = c.perigeeTime;
        auto fly = [&](const flight::Placement& placed) {
            rhs.steering = ThrustSteering{m_options.steering, placed.horizontal, placed.radial,
                                          placed.centroidTime - placed.startTime, m_primer};
            const PoweredState start = coastTo(k, placed.startTime);
            return runBurn(rhs, m_integration, start, placed.duration, last, m_targetEnergy, sampleSpacing(start, placed.duration));
        };
        // The centroid stays on the perigee passage of the coast before.
        auto stays = [](const flight::Placement&) { return 0.0; };
        return flight::placeBurn(k, last, from.time, c.startAcceleration, m_exhaust, p, fly, stays);
    }

    // Burn k + 1's times, impulse and orbit after; the J2 energy error of the coast before it.
    void record(int k, const flight::FlightPoint& from, flight::Placement& p)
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
        if (m_plan.segments)
            recordSegments(k, from, p);
    }

private:
    // Ephemeris samples of a burn from `start` lasting about `duration` (scaled): the rule's
    // step, at most an eighth of the burn; 0 when no ephemeris is asked for.
    double sampleSpacing(const PoweredState& start, double duration) const
    {
        if (!m_plan.segments)
            return 0.0;
        return std::min(ephemerisStep(1.0, positionOf(start), velocityOf(start)), duration / (ephemerisInterpolationDegree + 1));
    }

    // The coast before burn k + 1 (k > 0) sampled on its own flight (coastTo), then the burn's
    // dense-output samples.
    void recordSegments(int k, const flight::FlightPoint& from, const flight::Placement& p)
    {
        auto sampleOf = [](double t, const PoweredState& x, bool thrusting) {
            return TrajectorySample{t, positionOf(x), velocityOf(x), x[6], thrusting};
        };
        if (k > 0 && p.startTime > from.time) {
            auto stateAt = [&](double t) { return sampleOf(t, coastTo(k, t), false); };
            m_plan.segments->push_back({SegmentKind::Coast, k, sampleArc(1.0, from.time, p.startTime, stateAt, false)});
        }
        FlightSegment burn{SegmentKind::Burn, k + 1, {}};
        for (const auto& [tau, x] : p.run.samples)
            burn.states.push_back(sampleOf(p.startTime + tau, x, true));
        burn.states = thinnedNodes(std::move(burn.states));
        m_plan.segments->push_back(std::move(burn));
    }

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
                        "coast " + Reason(count(k)) + ": no perigee passage was found" +
                            (evaluations > budget ? ": " + evaluationBudgetReason("the integration", budget) : Reason())};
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
        m_flight.integratedLoss = m_problem.exhaustVelocity() * -std::log(at.state[6]) - impulsiveDeltaV(siField);
        // The energy event is a root in the burn's own time; whether it met the target is measured
        // here, on the state returned: far below the parking orbit's energy scale, the rounding of
        // v^2/2 - mu/r alone (~1e-16 mu/R) can exceed the tolerance.
        const double c3Target = m_plan.vinf * m_plan.vinf;
        const double c3Miss = std::abs(m_flight.c3 / c3Target - 1.0);
        if (!(c3Miss <= limits::departureC3Tolerance)) {
            return stop(Status::NotConverged,
                        "the last burn ended at C3 = " + Reason(significant(m_flight.c3, Quantity::C3, 6)) + ", " +
                            ratio(c3Miss, 6) + " relative from the target " + significant(c3Target, Quantity::C3, 6) +
                            " (more than " + ratio(limits::departureC3Tolerance, 6) +
                            "): the energy event could not be resolved in double precision (a target energy of " +
                            ratio(m_targetEnergy, 6) + " mu/R reached with a thrust of " + ratio(m_a0, 6) +
                            " times the parking orbit's gravity)");
        }
        if (!(conicOf(rFinal, vFinal).eccentricity.norm() > 1.0))
            return stop(Status::NoSolution, "the final orbit is not a hyperbola");
        OrbitState far{rFinal, vFinal};
        if (m_field.hasJ2() && !coastOut(at.state, far))
            return stop(Status::NotConverged, "the departure coast did not reach " +
                                                  Reason(decimals(m_options.asymptoteRadius, Quantity::Dimensionless, 6)) +
                                                  " parking radii: " +
                                                  evaluationBudgetReason("the integration", m_options.maxFunctionEvaluations));
        if (!(conicOf(far.position, far.velocity).eccentricity.norm() > 1.0) || !far.position.allFinite() || !far.velocity.allFinite())
            return stop(Status::NoSolution, "the departure coast is not a hyperbola at the read-out radius");
        m_flight.asymptote = asymptoteDirection(1.0, far);
        m_flight.rightAscension = rightAscensionOf(m_flight.asymptote);
        m_flight.declination = declinationOf(m_flight.asymptote);
        m_flight.functionEvaluations = m_integration.evaluations;
        m_flight.status = Status::Ok;
        return m_flight;
    }

    // Delta-V_I in the flight's own field: the one tangential impulse at the point (r_c, v_c)
    // the parking coast reaches at burn 1's thrust centroid that gives the target
    // energy: (v_c + dV)^2/2 + U(r_c) = C3/2 with v_c^2/2 + U(r_c) = E_p, the parking orbit's J2
    // energy, so dV = sqrt(v_c^2 + C3 - 2 E_p) - v_c (docs/departure.md). At the centroid the
    // first-order term of a finite burn's offset cancels, as in Robbins' loss. Without J2 it is
    // Singleton's (2.3-4), sqrt(VE^2 + C3) - V0, to the last bit.
    double impulsiveDeltaV(const ZonalField& siField) const
    {
        const double ve = m_problem.escapeSpeed();
        const double c3 = m_plan.vinf * m_plan.vinf;
        if (!siField.hasJ2())
            return std::sqrt(ve * ve + c3) - m_problem.circularSpeed();
        const OrbitState parking = parkingState(m_problem, m_orientation);
        const double parkingEnergy = siField.energy(parking.position, parking.velocity);
        const double vc = propagateZonal(siField, parking, m_flight.burns.front().centroidTime, m_options.relativeTolerance)
                              .velocity.norm();
        return std::sqrt(vc * vc + c3 - 2.0 * parkingEnergy) - vc;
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

} // namespace

DepartureFlight flyChecked(const EscapeProblem& problem, const FlightPlan& plan, const ParkingOrientation& orientation,
                           const DepartureOptions& options)
{
    return DepartureRun(problem, plan, orientation, options).fly();
}

} // namespace perigee::departure
