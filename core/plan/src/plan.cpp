#include "perigee/plan/plan.h"

#include "perigee/astro/kepler.h"
#include "perigee/astro/scaled.h"
#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/base/limits.h"
#include "perigee/flight/flight.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace perigee {

namespace {

using Eigen::Vector3d;
using flight::positionOf;
using flight::velocityOf;

TrajectorySample sampleOf(double t, const PoweredState& x, bool thrusting)
{
    return TrajectorySample{t, positionOf(x), velocityOf(x), x[6], thrusting};
}

// The plan flown in scaled units, mu = 1 (lengths in R, time in sqrt(R^3/mu), speeds in V0),
// as flight::flyBurns's steps.
class PlanFlight {
public:
    PlanFlight(const EscapeProblem& problem, const std::vector<PlannedBurn>& plan, const PlanOptions& options)
        : m_plan(plan), m_options(options), m_units(ScaledUnits::of(problem.gravitationalParameter, problem.parkingRadius))
    {
        m_exhaust = problem.exhaustVelocity() / m_units.speed;
        m_initialAcceleration = problem.initialAcceleration() * m_units.time / m_units.speed;
        m_integration.relativeTolerance = options.relativeTolerance;
        m_integration.absoluteTolerance = options.relativeTolerance;
        m_integration.maxEvaluations = options.maxFunctionEvaluations;
        if (problem.ellipticParking()) {
            m_elliptic = true;
            m_parkingPerigeeSpeed = problem.parkingPerigeeSpeed() / m_units.speed;
        }
        resolveDurations();
        if (m_elliptic)
            startOnEllipse();
    }

    FlownPlan fly()
    {
        const auto count = static_cast<int>(m_durations.size());
        const flight::Outcome outcome = flight::flyBurns(0, count, m_at, *this);
        if (!outcome.ok()) {
            m_result.status = outcome.status;
            m_result.reason = outcome.reason;
        } else if (!m_runOut.empty()) {
            m_result.status = Status::Infeasible;
            m_result.reason = m_runOut;
        } else if (const Reason under = perigeeUnder(static_cast<int>(m_plan.size())); !under.empty()) {
            m_result.status = Status::NoSolution;
            m_result.reason = under;
        } else {
            m_result.status = Status::Ok;
        }
        if (m_options.segments && !m_result.burns.empty())
            finishSegments();
        m_result.functionEvaluations = m_integration.evaluations;
        return std::move(m_result);
    }

    // The coast to burn k + 1: its duration, and its centroid on the coast's perigee passage
    // plus the offset, with the frame there (Kepler's prediction; placeBurn measures it).
    flight::Outcome coastToPlacement(int k, bool /*last*/, const flight::FlightPoint& from, flight::Placement& placement)
    {
        const Vector3d r = positionOf(from.state);
        const Vector3d v = velocityOf(from.state);
        const kepler::Osculating before = kepler::osculate(1.0, r, v);
        if (k > 0 && !(before.energy < 0.0))
            return {Status::NoSolution, "the orbit escaped after burn " + Reason(count(k)) + " of " +
                                            count(static_cast<long long>(m_plan.size())) + ", before the plan ended"};
        if (const Reason under = perigeeUnder(k); !under.empty())
            return {Status::NoSolution, under};
        m_before = before;
        placement.duration = m_durations[static_cast<std::size_t>(k)];
        const double startAcceleration = m_initialAcceleration / from.state[6];
        if (k == 0) {
            placement.centroidTime = thrustCentroidOffset(placement.duration, startAcceleration, m_exhaust);
            placement.radial = m_elliptic ? keplerPropagate(1.0, {r, v}, placement.centroidTime).position
                                          : Vector3d(std::cos(placement.centroidTime) * r + std::sin(placement.centroidTime) * v);
        } else {
            placement.centroidTime = from.time + kepler::timeToNextPerigee(1.0, r, v) +
                                     m_plan[static_cast<std::size_t>(k)].centroidOffset / m_units.time;
            placement.radial = keplerPropagate(1.0, {r, v}, placement.centroidTime - from.time).position;
        }
        placement.radial.normalize();
        placement.horizontal = before.angularMomentum.normalized().cross(placement.radial);
        return {};
    }

    // Burn k + 1 for its duration, placed (the centroid is not shifted: the placement
    // re-measures only the frame the steering is referred to).
    flight::Outcome burn(int k, bool last, const flight::FlightPoint& from, flight::Placement& placement)
    {
        const double startMass = from.state[6];
        const SteeringLaw law = m_plan[static_cast<std::size_t>(k)].steering;
        auto fly = [&](const flight::Placement& p) {
            const OrbitState start = k == 0 ? OrbitState{positionOf(from.state), velocityOf(from.state)}
                                            : keplerPropagate(1.0, {positionOf(from.state), velocityOf(from.state)},
                                                              p.startTime - from.time);
            const ThrustSteering steering{law, p.horizontal, p.radial, p.centroidTime - p.startTime, m_primerRate};
            const PoweredTwoBody rhs{1.0, m_initialAcceleration, m_exhaust, steering};
            flight::BurnSpec spec;
            spec.start = flight::powered(start.position, start.velocity, startMass);
            spec.duration = p.duration;
            spec.centroidTime = steering.centroidTime;
            spec.sampleSpacing = m_options.segments ? std::min(ephemerisStep(1.0, start.position, start.velocity),
                                                               p.duration / (ephemerisInterpolationDegree + 1))
                                                    : 0.0;
            spec.sampleTimeOffset = p.startTime;
            flight::BurnRun out = flight::integrateBurn(rhs, m_integration, spec, [](const PoweredState&) { return 0.0; });
            if (out.overBudget)
                out.reason = evaluationBudgetReason("the integration", m_integration.maxEvaluations);
            return out;
        };
        auto noShift = [](const flight::Placement&) { return 0.0; };
        return flight::placeBurn(k, last, from.time, m_initialAcceleration / startMass, m_exhaust, placement, fly, noShift);
    }

    void record(int k, const flight::FlightPoint& from, flight::Placement& placement)
    {
        m_result.burns.push_back(measure(k, from, placement));
        if (!m_options.segments)
            return;
        if (k > 0 && placement.startTime > from.time) {
            const TrajectorySample start = sampleOf(from.time, from.state, false);
            auto stateAt = [&](double t) { return conicAt(1.0, start, t); };
            m_result.segments.push_back({SegmentKind::Coast, k, sampleArc(1.0, from.time, placement.startTime, stateAt, false)});
        }
        FlightSegment burn{SegmentKind::Burn, k + 1, {}};
        for (const auto& [tau, x] : placement.run.samples)
            burn.states.push_back(sampleOf(placement.startTime + tau, x, true));
        burn.states = thinnedNodes(std::move(burn.states));
        m_result.segments.push_back(std::move(burn));
    }

private:
    // An elliptic parking orbit (its perigee at (1, 0, 0)): the flight starts at
    // burn 1's ignition, so far before the perigee that the burn's thrust centroid falls on the
    // perigee passage plus its offset (A-16, as every later burn's).
    void startOnEllipse()
    {
        const OrbitState perigee{Vector3d(1.0, 0.0, 0.0), Vector3d(0.0, m_parkingPerigeeSpeed, 0.0)};
        // No burn fits the load: nothing is flown, and the start is the perigee.
        const double lead = m_durations.empty() ? 0.0
                                                : thrustCentroidOffset(m_durations.front(), m_initialAcceleration, m_exhaust) -
                                                      m_plan.front().centroidOffset / m_units.time;
        const OrbitState start = keplerPropagate(1.0, perigee, -lead);
        m_at.state = flight::powered(start.position, start.velocity, 1.0);
    }

    // Each burn's duration (a delivered Delta-V dv from mass m_s lasts (c/a_s)(1 - e^(-dv/c)),
    // the rocket equation at constant mass flow a0/c), the plan's propellant, and the burns
    // that fit the load: the flight stops before the first that does not.
    void resolveDurations()
    {
        const double dryMass = 1.0 - m_options.propellantFraction;
        double mass = 1.0;
        for (std::size_t k = 0; k < m_plan.size() && mass > 0.0; ++k) {
            const PlannedBurn& b = m_plan[k];
            const double duration = b.byDeltaV ? flight::burnTimeFor(b.amount / m_units.speed, m_exhaust, m_initialAcceleration / mass)
                                               : b.amount / m_units.time;
            mass -= m_initialAcceleration / m_exhaust * duration;
            if (m_runOut.empty() && !(mass > dryMass))
                m_runOut = "burn " + Reason(count(static_cast<long long>(k + 1))) + " of " +
                           count(static_cast<long long>(m_plan.size())) + " needs more propellant than is left";
            if (m_runOut.empty())
                m_durations.push_back(duration);
        }
        m_result.propellantNeeded = 1.0 - mass;
        // Singleton's primer rate mu/(R^2 V_p) (2.3-7), V_p the perigee speed of the final orbit
        // as if the plan's whole Delta-V, c ln(m0/m_final), were delivered at once from the circle.
        const double deliveredTotal = mass > 0.0 ? m_exhaust * std::log(1.0 / mass) : std::numeric_limits<double>::infinity();
        m_primerRate = 1.0 / (m_parkingPerigeeSpeed + deliveredTotal);
    }

    // The perigee under the surface after burn k (none before burn 1): its reason, or empty.
    Reason perigeeUnder(int k) const
    {
        if (k == 0 || !(m_options.surfaceRadius > 0.0))
            return {};
        const FlownBurn& b = m_result.burns[static_cast<std::size_t>(k - 1)];
        if (b.perigeeRadius > m_options.surfaceRadius)
            return {};
        return "burn " + Reason(count(k)) + " took the perigee under the surface, to " +
               decimals(b.perigeeRadius - m_options.surfaceRadius, Quantity::Distance, 1) + " altitude";
    }

    // The burn and the osculating orbit after it. Its impulsive equivalent is the tangential
    // impulse at the perigee radius r_p of the orbit before that changes the specific energy
    // from E_b to E_a, as the burn did: v_p changes from sqrt(2(E_b + mu/r_p)) to
    // sqrt(2(E_a + mu/r_p)) (vis-viva). For a vanishing burn the flown change of orbit is
    // exactly that impulse at perigee, so the loss vanishes with it (as the burn time squared,
    // Robbins A-20).
    FlownBurn measure(int k, const flight::FlightPoint& from, const flight::Placement& placement) const
    {
        const flight::BurnRun& run = placement.run;
        const kepler::Osculating after = kepler::osculate(1.0, positionOf(run.end), velocityOf(run.end));
        const double perigeeBefore = k == 0 && !m_elliptic ? positionOf(from.state).norm() : m_before.perigeeRadius;
        FlownBurn b;
        b.index = k + 1;
        b.ignitionTime = placement.startTime * m_units.time;
        b.burnTime = run.duration * m_units.time;
        b.deliveredDv = m_exhaust * std::log(from.state[6] / run.end[6]) * m_units.speed;
        b.impulsiveDv = (std::sqrt(2.0 * (after.energy + 1.0 / perigeeBefore)) -
                         std::sqrt(2.0 * (m_before.energy + 1.0 / perigeeBefore))) *
                        m_units.speed;
        b.gravityLoss = b.deliveredDv - b.impulsiveDv;
        b.massAfter = run.end[6];
        b.perigeeRadius = after.perigeeRadius * m_units.length;
        b.c3 = 2.0 * after.energy * m_units.speed * m_units.speed;
        const double inf = std::numeric_limits<double>::infinity();
        if (after.energy < 0.0) {
            const double a = -0.5 / after.energy;
            b.apogeeRadius = (2.0 * a - after.perigeeRadius) * m_units.length;
            b.period = 2.0 * constants::pi * std::sqrt(a * a * a) * m_units.time;
        } else {
            b.apogeeRadius = inf;
            b.period = inf;
        }
        return b;
    }

    // The coast after the last burn flown, then everything in SI.
    void finishSegments()
    {
        const TrajectorySample start = sampleOf(m_at.time, m_at.state, false);
        const double end = m_at.time + finalCoastDuration(1.0, {start.position, start.velocity}, 1.0);
        auto stateAt = [&](double t) { return conicAt(1.0, start, t); };
        m_result.segments.push_back({SegmentKind::Coast, static_cast<int>(m_result.burns.size()),
                                     sampleArc(1.0, m_at.time, end, stateAt, false)});
        for (FlightSegment& segment : m_result.segments)
            for (TrajectorySample& s : segment.states) {
                s.time *= m_units.time;
                s.position *= m_units.length;
                s.velocity *= m_units.speed;
            }
    }

    const std::vector<PlannedBurn>& m_plan;
    const PlanOptions& m_options;
    ScaledUnits m_units;
    double m_exhaust = 0.0;             // scaled c
    double m_initialAcceleration = 0.0; // scaled a0
    double m_primerRate = 0.0;          // scaled |lambda-dot|
    bool m_elliptic = false;            // an elliptic parking orbit (startOnEllipse)
    double m_parkingPerigeeSpeed = 1.0; // scaled, V0 = 1 on the circle
    std::vector<double> m_durations;    // scaled, the burns that fit the load
    Reason m_runOut;
    kepler::Osculating m_before;        // the orbit before the burn being flown
    flight::Integration m_integration;
    flight::FlightPoint m_at{{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0}, 0.0}; // the parking circle at t = 0
    FlownPlan m_result;
};

} // namespace

FlownPlan flyPlan(const EscapeProblem& problem, const std::vector<PlannedBurn>& plan, const PlanOptions& options)
{
    problem.validate();
    if (plan.empty() || plan.size() > static_cast<std::size_t>(limits::maxBurns))
        throw Error("the plan must have " + Reason(count(limits::minBurns)) + " .. " + count(limits::maxBurns) + " burns");
    for (const PlannedBurn& b : plan) {
        if (b.byDeltaV)
            requirePositive("planned burn delta-V", b.amount, limits::maxVinfOverEscapeSpeed * problem.escapeSpeed(), Quantity::Speed);
        else
            requirePositive("planned burn time", b.amount, limits::maxDuration, Quantity::Time);
        requireInRange("planned centroid offset", b.centroidOffset, -limits::maxTimingOffset, limits::maxTimingOffset, Quantity::Time);
    }
    requireInRange("relativeTolerance", options.relativeTolerance, limits::minRelativeTolerance, limits::maxRelativeTolerance);
    requireInRange("maxFunctionEvaluations", static_cast<double>(options.maxFunctionEvaluations),
                   static_cast<double>(limits::minFunctionEvaluations), static_cast<double>(limits::maxFunctionEvaluations));
    if (!(options.propellantFraction > 0.0 && options.propellantFraction <= 1.0))
        throw Error("propellantFraction must be in (0, 1]");
    return PlanFlight(problem, plan, options).fly();
}

} // namespace perigee
