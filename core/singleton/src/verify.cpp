#include "perigee/singleton/verify.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/base/limits.h"

#include "perigee/astro/kepler.h"
#include "perigee/astro/scaled.h"
#include "perigee/flight/flight.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

namespace perigee {

using Eigen::Vector3d;





namespace {

using flight::positionOf;
using flight::velocityOf;

// Signed angle from a to b about the axis n (unit).
double signedAngle(const Vector3d& a, const Vector3d& b, const Vector3d& n) { return std::atan2(a.cross(b).dot(n), a.dot(b)); }

void checkOptions(const PropagationOptions& options)
{
    requireInRange("relativeTolerance", options.relativeTolerance, limits::minRelativeTolerance, limits::maxRelativeTolerance);
    if (options.absoluteTolerance > 0.0 || !std::isfinite(options.absoluteTolerance))
        requireInRange("absoluteTolerance", options.absoluteTolerance, limits::minRelativeTolerance, limits::maxRelativeTolerance);
    requireInRange("samplesPerCoast", options.samplesPerCoast, limits::minSamplesPerArc, limits::maxSamplesPerArc);
    requireInRange("samplesPerBurn", options.samplesPerBurn, limits::minSamplesPerArc, limits::maxSamplesPerArc);
    requireInRange("timingOffset", options.timingOffset, -limits::maxTimingOffset, limits::maxTimingOffset, Quantity::Time);
    requireInRange("departureTime", options.departureTime, limits::minDepartureTime, limits::maxDuration, Quantity::Time);
    requireInRange("maxFunctionEvaluations", static_cast<double>(options.maxFunctionEvaluations),
                   static_cast<double>(limits::minFunctionEvaluations), static_cast<double>(limits::maxFunctionEvaluations));
}

// Robbins' loss of one burn under a steering law, and the thrust turn rate it implies.
// Singleton with optimal timing (t_ck = t_k) and alpha the angle from the primer:
//   dV_F - dV_I = (1/2) alpha_c^2 dV + (1/2) (alpha-dot^2 - |lambda|'') M2k,
//   -|lambda|'' = -lambda.G.lambda - |lambda-dot|^2 = mu/R^3 - |lambda-dot|^2   (A-25, 2.1-6)
// with alpha_c = 0 for all three laws (each points along the perigee horizontal at the
// centroid). Primer: alpha-dot = 0, giving (3.1-2). Inertial: the thrust does not turn,
// alpha-dot = -|lambda-dot|, so the loss is (1/2)(mu/R^3) M2k. Tangent: the velocity turns
// at g/V = mu/(R^2 V_c) at perigee (V_c the speed at the centroid), so
// alpha-dot = mu/(R^2 V_c) - |lambda-dot|. The position discontinuity (2.1-4) generalises to
// d = -u-dot M2k: its magnitude is the thrust's turn rate times M2k.
struct BurnPrediction {
    double loss = 0.0;
    double turnRate = 0.0;
};

BurnPrediction predictBurn(const EscapeProblem& problem, const Burn& burn, const Target& target, SteeringLaw law)
{
    const double mu = problem.gravitationalParameter;
    const double radius = problem.parkingRadius;
    const double lamdot = primerRate(problem, target);
    const double gradient = mu / (radius * radius * radius);
    BurnPrediction p;
    switch (law) {
    case SteeringLaw::Primer: p.turnRate = lamdot; break;
    case SteeringLaw::Inertial: p.turnRate = 0.0; break;
    case SteeringLaw::Tangent: {
        const double c = problem.exhaustVelocity();
        const double a0 = problem.initialAcceleration();
        const double ms = burn.startMassFraction;
        const double offset = thrustCentroidOffset(burn.burnTime, a0 / ms, c);
        const double mc = ms - a0 / c * offset;
        const double speedAtCentroid = problem.parkingPerigeeSpeed() + burn.impulseBefore + c * std::log(ms / mc);
        p.turnRate = mu / (radius * radius * speedAtCentroid);
        break;
    }
    }
    const double alphaDot = p.turnRate - lamdot;
    p.loss = 0.5 * (alphaDot * alphaDot + gradient - lamdot * lamdot) * burn.secondMoment;
    return p;
}

VerificationResult fail(VerificationResult result, Status status, Reason reason, long evaluations)
{
    result.functionEvaluations = evaluations;
    result.status = status;
    result.reason = std::move(reason);
    return result;
}

// One integrated burn, in scaled variables (mu = 1).
struct BurnPlan {
    double startTime = 0.0;
    PoweredState start{};
    double duration = 0.0;         // fixed duration, or the first guess when toCutOff
    bool toCutOff = false;
    ThrustSteering steering;
    double sampleSpacing = 0.0;    // > 0: record dense-output samples this far apart
};

// A schedule flown in scaled units, mu = 1 (Singleton 2.2-2: lengths in R, time in
// 1/omega_s = sqrt(R^3/mu), speeds in V0 = R omega_s), from its named steps: place a burn
// (integrating it until its centroid settles at perigee), measure it, sample the coast before
// it and the burn, and after the last burn sample the departure hyperbola.
class ScheduleFlight {
public:
    ScheduleFlight(const EscapeProblem& problem, const Schedule& schedule, const Target& target,
                   std::optional<double> apogeeRadius, const PropagationOptions& options, const TrajectoryObserver& observer)
        : m_problem(problem), m_schedule(schedule), m_options(options), m_observer(observer), m_target(target)
    {
        m_result.steering = options.steering;
        m_result.totalImpulse = requiredImpulse(problem, m_target);
        m_units = ScaledUnits::of(problem.gravitationalParameter, problem.parkingRadius);
        m_exhaust = problem.exhaustVelocity() / m_units.speed;
        m_initialAcceleration = problem.initialAcceleration() * m_units.time / m_units.speed;
        m_integration.relativeTolerance = options.relativeTolerance;
        m_integration.maxEvaluations = options.maxFunctionEvaluations;
        m_integration.absoluteTolerance = options.absoluteTolerance > 0.0 ? options.absoluteTolerance : options.relativeTolerance;
        m_primer = primerRate(problem, m_target) * m_units.time;
        // C3/2 in scaled units; for an escape written from V_inf as before, to the last bit.
        m_cutOff.energy = m_target.isBound() ? 0.5 * schedule.c3 / (m_units.speed * m_units.speed)
                                             : 0.5 * std::pow(schedule.vinf / m_units.speed, 2);
        if (apogeeRadius)
            m_cutOff.apogee = *apogeeRadius / m_units.length;
        if (problem.ellipticParking())
            startOnEllipse(problem.parkingPerigeeSpeed() / m_units.speed);
    }

    VerificationResult fly()
    {
        const flight::Outcome outcome = flight::flyBurns(0, m_schedule.burnCount(), m_at, *this);
        if (!outcome.ok())
            return fail(m_result, outcome.status, outcome.reason, m_integration.evaluations);
        sampleDeparture();
        const double finalEnergy = kepler::specificEnergy(1.0, positionOf(m_at.state), velocityOf(m_at.state));
        m_result.finalVinf = std::sqrt(std::max(0.0, 2.0 * finalEnergy)) * m_units.speed;
        m_result.finalC3 = 2.0 * finalEnergy * m_units.speed * m_units.speed;
        m_result.propellantFraction = 1.0 - m_at.state[6];
        m_result.totalTime = m_at.time * m_units.time;
        for (const BurnVerification& b : m_result.burns) {
            m_result.integratedLoss += b.integratedLoss;
            m_result.predictedLoss += b.predictedLoss;
        }
        m_result.functionEvaluations = m_integration.evaluations;
        m_result.status = Status::Ok;
        return std::move(m_result);
    }

    // flight::flyBurns's steps. The coast from burn k to burn k + 1: the first duration (the
    // last burn's from the impulse still owed), the centroid on the coast's perigee passage and
    // the frame there.
    flight::Outcome coastToPlacement(int k, bool last, const flight::FlightPoint& from, flight::Placement& placement)
    {
        const int burns = m_schedule.burnCount();
        BurnContext& c = m_burn;
        c.scheduled = &m_schedule.burns[static_cast<std::size_t>(k)];
        c.startMass = from.state[6];
        c.startAcceleration = m_initialAcceleration / c.startMass;
        c.rPrev = positionOf(from.state);
        c.vPrev = velocityOf(from.state);
        c.before = kepler::osculate(1.0, c.rPrev, c.vPrev);
        if (k > 0 && !(c.before.energy < 0.0))
            return {Status::NoSolution, "the orbit escaped after burn " + Reason(count(k)) + " of " + count(burns)};
        if (k > 0 && !(m_cutOff.gap(c.before.energy, c.before.angularMomentum.squaredNorm()) < 0.0))
            return {Status::NoSolution, "the orbit reached " + Reason(m_cutOff.what()) + " after burn " + count(k) + " of " +
                                            count(burns)};
        placement.duration = c.scheduled->burnTime / m_units.time;
        if (last && k > 0) {
            // First guess for the last burn: the impulse still owed plus Robbins' loss for it.
            const double owed = flight::costToGo(m_cutOff, c.before.energy, c.before.perigeeRadius) +
                                predictBurn(m_problem, *c.scheduled, m_target, m_options.steering).loss / m_units.speed;
            placement.duration = flight::burnTimeFor(owed, m_exhaust, c.startAcceleration);
        }
        if (!(placement.duration * c.startAcceleration / m_exhaust < 1.0))
                return {Status::NoSolution, "burn " + Reason(count(k + 1)) + " would spend the whole mass"};
        c.normal = c.before.angularMomentum.normalized();
        if (k == 0) {
            // From the circle every instant is a perigee: burn 1 starts at t = 0 (on an ellipse
            // t = 0 is as far before its perigee as the centroid offset, startOnEllipse).
            placement.centroidTime = thrustCentroidOffset(placement.duration, c.startAcceleration, m_exhaust);
            placement.radial = m_elliptic ? keplerPropagate(1.0, {c.rPrev, c.vPrev}, placement.centroidTime).position
                                          : Vector3d(std::cos(placement.centroidTime) * c.rPrev +
                                                     std::sin(placement.centroidTime) * c.vPrev);
        } else {
            placement.centroidTime =
                from.time + kepler::timeToNextPerigee(1.0, c.rPrev, c.vPrev) + m_options.timingOffset / m_units.time;
            placement.radial = keplerPropagate(1.0, {c.rPrev, c.vPrev}, placement.centroidTime - from.time).position;
        }
        placement.radial.normalize();
        placement.horizontal = c.normal.cross(placement.radial);
        return {};
    }

    // Burn k + 1, integrated until its centroid settles at perigee.
    flight::Outcome burn(int k, bool last, const flight::FlightPoint& from, flight::Placement& placement)
    {
        BurnContext& c = m_burn;
        BurnPlan& plan = c.plan;
        plan = {};
        plan.toCutOff = last;
        plan.sampleSpacing = m_observer && m_options.samplesPerBurn > 0 ? placement.duration / m_options.samplesPerBurn : 0.0;
        auto fly = [&](const flight::Placement& p) {
            plan.startTime = p.startTime;
            const OrbitState start = k == 0 ? OrbitState{c.rPrev, c.vPrev}
                                            : keplerPropagate(1.0, {c.rPrev, c.vPrev}, plan.startTime - from.time);
            plan.start = flight::powered(start.position, start.velocity, c.startMass);
            plan.duration = p.duration;
            plan.steering = ThrustSteering{m_options.steering, p.horizontal, p.radial, p.centroidTime, m_primer};
            return integrateBurn(plan);
        };
        double previousCentroid = 0.0;
        double previousRadialSpeed = 0.0;
        auto shift = [&](const flight::Placement& p) {
            if (k == 0 || m_options.timing != PerigeeTiming::OsculatingAtCentroid)
                return 0.0;
            // Root of the osculating radial speed r.v at the centroid as a function of the
            // placement: secant, started with the coast's d(r.v)/dt = v^2 - mu/r = 2E + mu/r.
            const Vector3d rc = positionOf(p.run.centroid);
            const Vector3d vc = velocityOf(p.run.centroid);
            const double radialSpeed = rc.dot(vc);
            double slope = 2.0 * c.before.energy + 1.0 / rc.norm();
            if (p.placements > 1 && p.centroidTime != previousCentroid && radialSpeed != previousRadialSpeed)
                slope = (radialSpeed - previousRadialSpeed) / (p.centroidTime - previousCentroid);
            previousCentroid = p.centroidTime;
            previousRadialSpeed = radialSpeed;
            return -radialSpeed / slope;
        };
        return flight::placeBurn(k, last, from.time, c.startAcceleration, m_exhaust, placement, fly, shift);
    }

    // Burn k + 1 measured, and the coast before it and the burn sampled.
    void record(int k, const flight::FlightPoint& from, flight::Placement& placement)
    {
        const BurnContext& c = m_burn;
        m_result.burns.push_back(measureBurn(k, *c.scheduled, c.before, c.startMass, c.normal, c.plan, placement));
        if (m_observer) {
            if (k > 0)
                sampleCoast({c.rPrev, c.vPrev}, from.time, c.plan.startTime, c.startMass);
            for (const auto& [t, x] : placement.run.samples)
                emit(t, x, true);
        }
    }

private:
    // The burn is integrated in its own time tau = t - startTime, so that its end is resolved to
    // the precision of its duration, however late in the flight it starts.
    flight::BurnRun integrateBurn(const BurnPlan& plan)
    {
        ThrustSteering steering = plan.steering;
        steering.centroidTime -= plan.startTime;
        const PoweredTwoBody rhs{1.0, m_initialAcceleration, m_exhaust, steering};
        flight::BurnSpec spec;
        spec.start = plan.start;
        spec.duration = plan.duration;
        spec.toCutOff = plan.toCutOff;
        spec.cutOff = m_cutOff;
        spec.centroidTime = steering.centroidTime;
        spec.sampleSpacing = plan.sampleSpacing;
        spec.sampleTimeOffset = plan.startTime;
        flight::BurnRun out = flight::integrateBurn(rhs, m_integration, spec, [](const PoweredState& x) {
            return kepler::specificEnergy(1.0, positionOf(x), velocityOf(x));
        });
        if (out.overBudget)
            out.reason = evaluationBudgetReason("the integration", m_integration.maxEvaluations) + " at " +
                         count(static_cast<long long>(out.stoppedAt / (2.0 * constants::pi))) +
                         " parking-orbit revolutions into the burn";
        return out;
    }

    // The integrated burn against the impulsive one and Robbins' prediction.
    BurnVerification measureBurn(int k, const Burn& scheduled, const kepler::Osculating& before, double startMass, const Vector3d& normal,
                                 const BurnPlan& plan, const flight::Placement& placement) const
    {
        const flight::BurnRun& run = placement.run;
        const Vector3d rEnd = positionOf(run.end);
        const Vector3d vEnd = velocityOf(run.end);
        const kepler::Osculating after = kepler::osculate(1.0, rEnd, vEnd);
        const kepler::Osculating atCentroid = kepler::osculate(1.0, positionOf(run.centroid), velocityOf(run.centroid));
        const Vector3d centroidRadial = positionOf(run.centroid).normalized();

        BurnVerification bv;
        bv.index = k + 1;
        bv.startTime = plan.startTime * m_units.time;
        bv.centroidTime = plan.steering.centroidTime * m_units.time;
        bv.burnTime = run.duration * m_units.time;
        bv.impulse = m_exhaust * std::log(startMass / run.end[6]) * m_units.speed;
        const double perigeeBefore = k == 0 && !m_elliptic ? 1.0 : before.perigeeRadius;
        bv.impulsiveEquivalent = (flight::costToGo(m_cutOff, before.energy, perigeeBefore) -
                                  flight::costToGo(m_cutOff, after.energy, after.perigeeRadius)) *
                                 m_units.speed;
        bv.integratedLoss = bv.impulse - bv.impulsiveEquivalent;
        const BurnPrediction prediction = predictBurn(m_problem, scheduled, m_target, m_options.steering);
        bv.predictedLoss = prediction.loss;
        bv.predictedDisplacement = prediction.turnRate * scheduled.secondMoment;
        bv.perigeeDisplacement = (after.perigeeRadius - perigeeBefore) * m_units.length;
        const Vector3d apseBefore = k > 0 ? before.eccentricity.normalized() : m_elliptic ? Vector3d(1.0, 0.0, 0.0) : centroidRadial;
        bv.perigeeDrift = signedAngle(apseBefore, after.eccentricity.normalized(), normal);
        bv.centroidAnomaly = signedAngle(atCentroid.eccentricity.normalized(), centroidRadial, normal);
        bv.timingIterations = placement.placements;
        return bv;
    }

    // The Kepler coast from `from` (at the previous burn's end, `fromTime`) to `until`, to the
    // observer.
    void sampleCoast(const OrbitState& from, double fromTime, double until, double mass) const
    {
        if (!m_options.sampleCoasts || m_options.samplesPerCoast <= 0)
            return;
        // Uniform in eccentric anomaly (dense near perigee, where the orbit curves most);
        // the time of each sample follows from Kepler's equation without solving it.
        const kepler::EllipseGeometry g = kepler::ellipseOf(1.0, from);
        const double sweep = kepler::anomalyChange(g, until - fromTime);
        for (int i = 0; i < m_options.samplesPerCoast; ++i) {
            const double dE = sweep * i / m_options.samplesPerCoast;
            const double dt = kepler::anomalyTime(g, dE);
            const OrbitState s = kepler::ellipseAt(1.0, from, g, dE, dt);
            emit(fromTime + dt, flight::powered(s.position, s.velocity, mass), false);
        }
    }

    // The departure hyperbola after the last burn, for options.departureTime, to the observer.
    void sampleDeparture() const
    {
        const Vector3d rFinal = positionOf(m_at.state);
        const Vector3d vFinal = velocityOf(m_at.state);
        if (!m_observer || !m_options.sampleCoasts || m_options.samplesPerCoast <= 0 || !(m_options.departureTime > 0.0) ||
            !(kepler::osculate(1.0, rFinal, vFinal).eccentricity.norm() > 1.0))
            return;
        const double span = m_options.departureTime / m_units.time;
        for (int i = 1; i <= m_options.samplesPerCoast; ++i) {
            const double dt = span * i / m_options.samplesPerCoast;
            const OrbitState s = kepler::hyperbolaPropagate(1.0, rFinal, vFinal, dt);
            emit(m_at.time + dt, flight::powered(s.position, s.velocity, m_at.state[6]), false);
        }
    }

    // An elliptic parking orbit, its perigee at (1, 0, 0) with speed vp (scaled): the flight
    // starts at burn 1's ignition, its scheduled duration's centroid offset before the
    // perigee. (With N = 1 the flown duration differs from the schedule's by its loss, and the
    // centroid from the perigee by half that, which costs the loss to second order.)
    void startOnEllipse(double vp)
    {
        m_elliptic = true;
        const double duration = m_schedule.burns.front().burnTime / m_units.time;
        const OrbitState start = keplerPropagate(1.0, {Vector3d(1.0, 0.0, 0.0), Vector3d(0.0, vp, 0.0)},
                                                 -thrustCentroidOffset(duration, m_initialAcceleration, m_exhaust));
        m_at.state = flight::powered(start.position, start.velocity, 1.0);
    }

    void emit(double t, const PoweredState& x, bool thrusting) const
    {
        TrajectorySample s;
        s.time = t * m_units.time;
        s.position = positionOf(x) * m_units.length;
        s.velocity = velocityOf(x) * m_units.speed;
        s.massFraction = x[6];
        s.thrusting = thrusting;
        m_observer(s);
    }

    const EscapeProblem& m_problem;
    const Schedule& m_schedule;
    const PropagationOptions& m_options;
    const TrajectoryObserver& m_observer;
    const Target m_target;
    VerificationResult m_result;
    ScaledUnits m_units;
    double m_exhaust = 0.0;             // scaled c
    double m_initialAcceleration = 0.0; // scaled a0
    double m_primer = 0.0;              // scaled |lambda-dot|
    flight::CutOff m_cutOff; // the last burn's: the target energy, or an apogee target's r_A
    bool m_elliptic = false;            // an elliptic parking orbit (startOnEllipse)
    flight::Integration m_integration;
    flight::FlightPoint m_at{{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0}, 0.0}; // the parking circle at t = 0
    // The burn being flown, from its coast to its record.
    struct BurnContext {
        const Burn* scheduled = nullptr;
        double startMass = 1.0;
        double startAcceleration = 0.0;
        Vector3d rPrev;
        Vector3d vPrev;
        kepler::Osculating before;
        Vector3d normal;
        BurnPlan plan;
    };
    BurnContext m_burn;
};

} // namespace

VerificationResult verifySchedule(const EscapeProblem& problem, const Schedule& schedule,
                                  const PropagationOptions& options, const TrajectoryObserver& observer)
{
    return verifySchedule(problem, schedule, Target::fromC3(schedule.c3), options, observer);
}

VerificationResult verifySchedule(const EscapeProblem& problem, const Schedule& schedule, const Target& goal,
                                  const PropagationOptions& options, const TrajectoryObserver& observer)
{
    problem.validate();
    checkOptions(options);
    if (schedule.burns.empty())
        throw Error("schedule has no burns: it must have " + Reason(count(limits::minBurns)) + " .. " + count(limits::maxBurns));
    const Target target = Target::fromC3(schedule.c3);
    requireAbove("schedule.c3", schedule.c3, minTargetC3(problem), maxTargetC3(problem), Quantity::C3);
    for (const Burn& b : schedule.burns) {
        requirePositive("schedule burn time", b.burnTime, limits::maxDuration, Quantity::Time);
        requirePositive("schedule burn start mass fraction", b.startMassFraction, limits::maxMassFraction);
    }
    // A last burn on under limits::minLastBurnMassFraction of m0 is an outcome, not a flight:
    // its mass can be 1e-58 of m0 (Isp 1 s), where the thrust acceleration overflows.
    if (!(schedule.burns.back().startMassFraction >= limits::minLastBurnMassFraction)) {
        VerificationResult out;
        out.status = Status::Infeasible;
        Schedule flagged = schedule;
        flagged.massOk = false;
        out.reason = lastBurnMassReason(flagged);
        return out;
    }
    return ScheduleFlight(problem, schedule, target, goal.apogeeRadius(), options, observer).fly();
}

} // namespace perigee
