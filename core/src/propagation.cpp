#include "perigee/propagation.h"

#include "perigee/constants.h"
#include "perigee/error.h"

#include "integrate.h"

#include <Eigen/Geometry>
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <tuple>
#include <utility>

namespace odeint = boost::numeric::odeint;

namespace perigee {

using Eigen::Vector3d;

const char* steeringLawName(SteeringLaw law)
{
    switch (law) {
    case SteeringLaw::Primer: return "primer";
    case SteeringLaw::Tangent: return "tangent";
    case SteeringLaw::Inertial: return "inertial";
    }
    return "primer";
}

SteeringLaw steeringLawFromString(const std::string& text)
{
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (lower == "primer")
        return SteeringLaw::Primer;
    if (lower == "tangent")
        return SteeringLaw::Tangent;
    if (lower == "inertial")
        return SteeringLaw::Inertial;
    throw Error("steering = '" + text + "' is not a steering law: use primer, tangent or inertial");
}

Vector3d ThrustSteering::direction(double t, const Vector3d& /*position*/, const Vector3d& velocity) const
{
    switch (law) {
    case SteeringLaw::Primer: {
        // Singleton (2.3-5): lambda ~ v and lambda-dot ~ g at the impulse, so the primer turns
        // from the horizontal toward the centre at |lambda-dot| (2.3-7).
        const double angle = primerRate * (t - centroidTime);
        return std::cos(angle) * horizontal - std::sin(angle) * radial;
    }
    case SteeringLaw::Tangent: return velocity.normalized();
    case SteeringLaw::Inertial: return horizontal;
    }
    return horizontal;
}

void PoweredTwoBody::operator()(const PoweredState& x, PoweredState& dxdt, double t) const
{
    if (evaluations)
        ++*evaluations;
    const Vector3d r(x[0], x[1], x[2]);
    const Vector3d v(x[3], x[4], x[5]);
    const double r2 = r.squaredNorm();
    const double gravity = -mu / (r2 * std::sqrt(r2));
    const Vector3d u = steering.direction(t, r, v);
    const double thrust = initialAcceleration / x[6]; // F/m = (F/m0)/(m/m0)
    dxdt[0] = v.x();
    dxdt[1] = v.y();
    dxdt[2] = v.z();
    dxdt[3] = gravity * r.x() + thrust * u.x();
    dxdt[4] = gravity * r.y() + thrust * u.y();
    dxdt[5] = gravity * r.z() + thrust * u.z();
    dxdt[6] = -initialAcceleration / exhaustVelocity; // d(m/m0)/dt = -(F/c)/m0
}

double thrustCentroidOffset(double burnTime, double startAcceleration, double exhaustVelocity)
{
    requireAbove("burnTime", burnTime, 0.0, std::numeric_limits<double>::max(), "s");
    requireAbove("startAcceleration", startAcceleration, 0.0, std::numeric_limits<double>::max(), "m/s^2");
    requireAbove("exhaustVelocity", exhaustVelocity, 0.0, std::numeric_limits<double>::max(), "m/s");
    // A-16 for a(t) = F/(m_s - mdot t): int t a dt = (c/mdot)(m_s ln(m_s/m_e) - (m_s - m_e)),
    // int a dt = c ln(m_s/m_e); their ratio is tau_s - c Tb/dV with tau_s = m_s/mdot = c/a_s.
    const double massTime = exhaustVelocity / startAcceleration; // tau_s, s
    const double x = burnTime / massTime;
    if (!(x < 1.0))
        throw Error("burnTime is out of range: a burn of that length would spend the whole mass (it must be < c/a = " +
                    std::to_string(massTime) + " s)");
    // 1/x + 1/ln(1-x) loses ~eps/x to cancellation; below x = 1e-3 the Gregory series
    // (coefficients of 1/ln(1-x)) truncated after x^4 is exact to ~x^5 < 1e-15.
    double ratio = 0.0;
    if (x < 1e-3)
        ratio = 0.5 + x * (1.0 / 12.0 + x * (1.0 / 24.0 + x * (19.0 / 720.0 + x * 3.0 / 160.0)));
    else
        ratio = 1.0 / x + 1.0 / std::log1p(-x);
    return burnTime * ratio;
}

namespace {

Vector3d positionOf(const PoweredState& x) { return {x[0], x[1], x[2]}; }
Vector3d velocityOf(const PoweredState& x) { return {x[3], x[4], x[5]}; }

double specificEnergy(double mu, const Vector3d& r, const Vector3d& v) { return 0.5 * v.squaredNorm() - mu / r.norm(); }

// Osculating conic of (r, v): angular momentum, eccentricity vector, perigee radius.
struct Osculating {
    double energy = 0.0;
    Vector3d angularMomentum;
    Vector3d eccentricity;
    double perigeeRadius = 0.0;
};

Osculating osculate(double mu, const Vector3d& r, const Vector3d& v)
{
    Osculating o;
    o.energy = specificEnergy(mu, r, v);
    o.angularMomentum = r.cross(v);
    o.eccentricity = v.cross(o.angularMomentum) / mu - r.normalized();
    // r_p = p/(1+e), valid for every conic.
    o.perigeeRadius = o.angularMomentum.squaredNorm() / (mu * (1.0 + o.eccentricity.norm()));
    return o;
}

// Signed angle from a to b about the axis n (unit).
double signedAngle(const Vector3d& a, const Vector3d& b, const Vector3d& n) { return std::atan2(a.cross(b).dot(n), a.dot(b)); }

// Time to the next perigee passage at least half a period away, elliptic orbits only:
// e sin E0 = r.v / sqrt(mu a), e cos E0 = 1 - r/a, M0 = E0 - e sin E0 in (-pi, pi].
double timeToNextPerigee(double mu, const Vector3d& r, const Vector3d& v)
{
    const double a = -mu / (2.0 * specificEnergy(mu, r, v));
    const double n = std::sqrt(mu / (a * a * a));
    const double eSinE = r.dot(v) / std::sqrt(mu * a);
    const double eCosE = 1.0 - r.norm() / a;
    const double meanAnomaly = std::atan2(eSinE, eCosE) - eSinE;
    return (2.0 * constants::pi - meanAnomaly) / n;
}

// Rotates the pair (radial, horizontal) forward by angle about their common normal.
void rotateFrame(Vector3d& radial, Vector3d& horizontal, double angle)
{
    const Vector3d r = std::cos(angle) * radial + std::sin(angle) * horizontal;
    const Vector3d h = std::cos(angle) * horizontal - std::sin(angle) * radial;
    radial = r;
    horizontal = h;
}

// One integrated burn, in scaled variables (mu = 1).
struct BurnPlan {
    double startTime = 0.0;
    PoweredState start{};
    double duration = 0.0;         // fixed duration, or the first guess when toTargetEnergy
    bool toTargetEnergy = false;
    double targetEnergy = 0.0;
    ThrustSteering steering;
    double sampleSpacing = 0.0;    // > 0: record dense-output samples this far apart
};

struct BurnRun {
    bool ok = false;
    bool overBudget = false; // stopped at Integrator::maxEvaluations
    Reason reason;
    double endTime = 0.0;  // startTime + duration
    double duration = 0.0; // from ignition to cut-off, resolved to its own precision
    PoweredState end{};
    PoweredState centroid{};
    std::vector<std::pair<double, PoweredState>> samples;
};

struct Integrator {
    double initialAcceleration = 0.0; // scaled a0
    double exhaustVelocity = 0.0;     // scaled c
    double absoluteTolerance = 0.0;
    double relativeTolerance = 0.0;
    long evaluations = 0;
    long maxEvaluations = 0;

    // The burn is integrated in its own time tau = t - startTime, so that its end is resolved to
    // the precision of its duration, however late in the flight it starts.
    BurnRun run(const BurnPlan& plan)
    {
        BurnRun out;
        ThrustSteering steering = plan.steering;
        steering.centroidTime -= plan.startTime;
        const PoweredTwoBody rhs{1.0, initialAcceleration, exhaustVelocity, steering, &evaluations};
        auto stepper = odeint::make_dense_output(absoluteTolerance, relativeTolerance,
                                                 odeint::runge_kutta_dopri5<PoweredState>());
        // The mass reaches zero at m_s c/a0; stop well before (the burn cannot finish).
        const double burnout = plan.start[6] * exhaustVelocity / initialAcceleration;
        const double limit = plan.toTargetEnergy ? std::min(4.0 * plan.duration, 0.999 * burnout) : plan.duration;
        stepper.initialize(plan.start, 0.0, std::min(0.05, plan.duration / 8.0));
        const double tc = steering.centroidTime;
        bool haveCentroid = false;
        int sampleIndex = 0;
        PoweredState probe{};
        auto observe = [&](double tOld, double upTo, auto& dense) {
            if (!haveCentroid && tc <= upTo) {
                dense.calc_state(std::max(tc, tOld), out.centroid);
                haveCentroid = true;
            }
            if (plan.sampleSpacing > 0.0)
                // Uniform samples i h short of the end (which is recorded exactly below).
                for (double ts = sampleIndex * plan.sampleSpacing; ts < upTo - 1e-9 * plan.sampleSpacing;
                     ts = (++sampleIndex) * plan.sampleSpacing) {
                    dense.calc_state(std::max(ts, tOld), probe);
                    out.samples.emplace_back(plan.startTime + ts, probe);
                }
        };
        auto overBudget = [&] { return evaluations > maxEvaluations; };
        auto energyGap = [&](const PoweredState& x) {
            return specificEnergy(1.0, positionOf(x), velocityOf(x)) - plan.targetEnergy;
        };
        const auto run = plan.toTargetEnergy
                             ? detail::integrateUntilEvent<PoweredState>(stepper, rhs, limit, energyGap, observe, overBudget)
                             : detail::integrateUntilEvent<PoweredState>(stepper, rhs, limit, detail::NoEvent{}, observe, overBudget);
        if (run.stop == detail::Stop::Aborted) {
            out.overBudget = true;
            out.reason = "the integration used its budget of " + std::to_string(maxEvaluations) +
                         " right-hand-side evaluations (" + Reason(Setting::MaxEvaluations) + ") at " +
                         std::to_string(static_cast<long long>(run.time / (2.0 * constants::pi))) +
                         " parking-orbit revolutions into the burn";
            return out;
        }
        if (plan.toTargetEnergy && run.stop == detail::Stop::Limit) {
            out.reason = "the target energy was not reached before the propellant ran out";
            return out;
        }
        stepper.calc_state(run.time, out.end);
        out.duration = run.time;
        out.endTime = plan.startTime + run.time;
        if (plan.sampleSpacing > 0.0)
            out.samples.emplace_back(out.endTime, out.end);
        if (!haveCentroid) {
            out.reason = "the burn ended before its planned centroid";
            return out;
        }
        out.ok = true;
        return out;
    }
};

void checkOptions(const PropagationOptions& options)
{
    requireInRange("relativeTolerance", options.relativeTolerance, limits::minRelativeTolerance, limits::maxRelativeTolerance);
    if (options.absoluteTolerance > 0.0 || !std::isfinite(options.absoluteTolerance))
        requireInRange("absoluteTolerance", options.absoluteTolerance, limits::minRelativeTolerance, limits::maxRelativeTolerance);
    requireInRange("samplesPerCoast", options.samplesPerCoast, 0, 100000);
    requireInRange("samplesPerBurn", options.samplesPerBurn, 0, 100000);
    requireInRange("timingOffset", options.timingOffset, -1.0e5, 1.0e5, "s");
    requireInRange("departureTime", options.departureTime, 0.0, 1.0e9, "s");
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
        const double speedAtCentroid = problem.circularSpeed() + burn.impulseBefore + c * std::log(ms / mc);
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


// The departure hyperbola dt after (r, v) (energy > 0, e > 1), by the hyperbolic anomaly:
// e sinh F - F = n (t - t_p), e cosh F = 1 - r/a, e sinh F = r.v / sqrt(-mu a) (a < 0).
OrbitState hyperbolaPropagate(double mu, const Vector3d& r0, const Vector3d& v0, double dt)
{
    const Osculating o = osculate(mu, r0, v0);
    const double a = -mu / (2.0 * o.energy); // negative
    const double e = o.eccentricity.norm();
    const double n = std::sqrt(mu / -(a * a * a));
    const double f0 = std::asinh(r0.dot(v0) / (std::sqrt(-mu * a) * e));
    const double target = e * std::sinh(f0) - f0 + n * dt;
    auto kepler = [&](double f) {
        return std::make_tuple(e * std::sinh(f) - f - target, e * std::cosh(f) - 1.0, e * std::sinh(f));
    };
    // |F| <= asinh(|M|/(e-1)) since e sinh F - F >= (e-1) sinh F for F >= 0.
    const double bound = std::asinh(std::abs(target) / (e - 1.0)) + 1.0;
    std::uintmax_t iterations = 100;
    const double f = boost::math::tools::halley_iterate(kepler, std::asinh(target / e), -bound, bound,
                                                        std::numeric_limits<double>::digits - 4, iterations);
    const Vector3d p = o.eccentricity / e;
    const Vector3d q = o.angularMomentum.normalized().cross(p);
    const double b = -a * std::sqrt(e * e - 1.0);
    const double radius = -a * (e * std::cosh(f) - 1.0);
    return {-a * (e - std::cosh(f)) * p + b * std::sinh(f) * q,
            std::sqrt(-mu * a) / radius * (-std::sinh(f) * p + std::sqrt(e * e - 1.0) * std::cosh(f) * q)};
}
} // namespace

namespace {

// An elliptic orbit's state after its eccentric anomaly has advanced by dE from (r0, v0), and
// the time that takes: Kepler's equation in difference form,
//   n dt = dE + e sinE0 (1 - cos dE) - e cosE0 sin dE,  e sinE0 = r.v/sqrt(mu a), e cosE0 = 1 - r/a,
// with the f and g functions (exact for e = 0).
struct EllipseGeometry {
    double a = 0.0;
    double n = 0.0;
    double eSinE0 = 0.0;
    double eCosE0 = 0.0;
    double radius0 = 0.0;
};

EllipseGeometry ellipseOf(double mu, const OrbitState& state)
{
    EllipseGeometry g;
    g.radius0 = state.position.norm();
    g.a = -mu / (2.0 * specificEnergy(mu, state.position, state.velocity));
    g.n = std::sqrt(mu / (g.a * g.a * g.a));
    g.eSinE0 = state.position.dot(state.velocity) / std::sqrt(mu * g.a);
    g.eCosE0 = 1.0 - g.radius0 / g.a;
    return g;
}

double anomalyTime(const EllipseGeometry& g, double dE)
{
    return (dE + g.eSinE0 * (1.0 - std::cos(dE)) - g.eCosE0 * std::sin(dE)) / g.n;
}

OrbitState ellipseAt(double mu, const OrbitState& state, const EllipseGeometry& g, double dE, double dt)
{
    const double s = std::sin(dE);
    const double c = std::cos(dE);
    const double radius = g.a + (g.radius0 - g.a) * c + g.eSinE0 * g.a * s;
    const double f = 1.0 - g.a / g.radius0 * (1.0 - c);
    const double gg = dt - (dE - s) / g.n;
    const double fDot = -std::sqrt(mu * g.a) * s / (radius * g.radius0);
    const double gDot = 1.0 - g.a / radius * (1.0 - c);
    return {f * state.position + gg * state.velocity, fDot * state.position + gDot * state.velocity};
}

// Solves the difference form for dE given dt: its root lies within 2e of n dt and its
// derivative r/a is positive (Boost.Math Halley).
double anomalyChange(const EllipseGeometry& g, double dt)
{
    const double meanMotion = g.n * dt;
    auto kepler = [&](double x) {
        const double s = std::sin(x);
        const double c = std::cos(x);
        return std::make_tuple(x + g.eSinE0 * (1.0 - c) - g.eCosE0 * s - meanMotion, 1.0 + g.eSinE0 * s - g.eCosE0 * c,
                               g.eSinE0 * c + g.eCosE0 * s);
    };
    const double margin = 2.0 * std::hypot(g.eSinE0, g.eCosE0) + 1e-12 * (1.0 + std::abs(meanMotion));
    std::uintmax_t iterations = 50;
    return boost::math::tools::halley_iterate(kepler, meanMotion, meanMotion - margin, meanMotion + margin,
                                              std::numeric_limits<double>::digits - 4, iterations);
}

} // namespace

OrbitState keplerPropagate(double mu, const OrbitState& state, double dt)
{
    requireAbove("mu", mu, 0.0, std::numeric_limits<double>::max(), "m^3/s^2");
    if (!(specificEnergy(mu, state.position, state.velocity) < 0.0) || !std::isfinite(dt))
        throw Error("keplerPropagate: the orbit must be elliptic (specific energy < 0) and dt finite");
    const EllipseGeometry g = ellipseOf(mu, state);
    return ellipseAt(mu, state, g, anomalyChange(g, dt), dt);
}

VerificationResult verifySchedule(const EscapeProblem& problem, const Schedule& schedule,
                                  const PropagationOptions& options, const TrajectoryObserver& observer)
{
    problem.validate();
    checkOptions(options);
    if (schedule.burns.empty())
        throw Error("schedule has no burns: it must have 1 .. " + std::to_string(limits::maxBurns));
    const Target target = Target::fromC3(schedule.c3);
    requireAbove("schedule.c3", schedule.c3, minTargetC3(problem), maxTargetC3(problem), "m^2/s^2");
    for (const Burn& b : schedule.burns) {
        requireAbove("schedule burn time", b.burnTime, 0.0, 1.0e9, "s");
        requireAbove("schedule burn start mass fraction", b.startMassFraction, 0.0, 1.0);
    }

    VerificationResult result;
    result.steering = options.steering;
    result.totalImpulse = requiredImpulse(problem, target);

    // Scales: R, 1/omega_s = sqrt(R^3/mu), V0 = R omega_s (Singleton 2.2-2); mu = 1.
    const double lengthUnit = problem.parkingRadius;
    const double timeUnit = std::sqrt(lengthUnit * lengthUnit * lengthUnit / problem.gravitationalParameter);
    const double speedUnit = lengthUnit / timeUnit;
    const double exhaust = problem.exhaustVelocity() / speedUnit;
    Integrator integrator;
    integrator.initialAcceleration = problem.initialAcceleration() * timeUnit / speedUnit;
    integrator.exhaustVelocity = exhaust;
    integrator.relativeTolerance = options.relativeTolerance;
    integrator.maxEvaluations = options.maxFunctionEvaluations;
    auto stop = [&](Status status, Reason reason) {
        return fail(result, status, std::move(reason), integrator.evaluations);
    };
    integrator.absoluteTolerance = options.absoluteTolerance > 0.0 ? options.absoluteTolerance : options.relativeTolerance;
    const double primer = primerRate(problem, target) * timeUnit;
    // C3/2 in scaled units; for an escape written from V_inf as before, to the last bit.
    const double targetEnergy = target.isBound() ? 0.5 * schedule.c3 / (speedUnit * speedUnit)
                                                 : 0.5 * std::pow(schedule.vinf / speedUnit, 2);
    // Placement converges when the centroid moves by less than this (scaled time and rad);
    // a miss of 1e-8 changes the loss by ~1e-16 of dV (A-20 is quadratic in it).
    // Placement iterates until the reference direction turns by less than this (rad) and the
    // centroid moves by less than this (scaled time); a miss of 1e-5 changes the loss by
    // ~(1/2)(1e-5)^2 dV < 1e-7 m/s (A-20 is quadratic in both).
    const double placementTolerance = 1e-5;
    const int maxPlacements = 12;

    auto emit = [&](double t, const PoweredState& x, bool thrusting) {
        TrajectorySample s;
        s.time = t * timeUnit;
        s.position = positionOf(x) * lengthUnit;
        s.velocity = velocityOf(x) * speedUnit;
        s.massFraction = x[6];
        s.thrusting = thrusting;
        observer(s);
    };
    // The impulsive cost-to-go of an orbit: the perigee impulse that takes it to the target
    // energy, sqrt(2(E_t + mu/r_p)) - sqrt(2(E + mu/r_p)). Coasts keep it; it is Delta-V_I on
    // the parking circle and 0 at the target, so the burns' drops of it sum to Delta-V_I.
    auto costToGo = [targetEnergy](double energy, double perigee) {
        return std::sqrt(2.0 * (targetEnergy + 1.0 / perigee)) - std::sqrt(std::max(0.0, 2.0 * (energy + 1.0 / perigee)));
    };

    PoweredState previous{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0}; // the parking circle at t = 0
    double previousTime = 0.0;
    const int count = schedule.burnCount();
    for (int k = 0; k < count; ++k) {
        const Burn& scheduled = schedule.burns[static_cast<std::size_t>(k)];
        const bool last = k == count - 1;
        const double startMass = previous[6];
        const double startAcceleration = integrator.initialAcceleration / startMass;
        const Vector3d rPrev = positionOf(previous);
        const Vector3d vPrev = velocityOf(previous);
        const Osculating before = osculate(1.0, rPrev, vPrev);
        if (k > 0 && !(before.energy < 0.0))
            return stop(Status::NoSolution,
                        "the orbit escaped after burn " + std::to_string(k) + " of " + std::to_string(count));
        if (k > 0 && !(before.energy < targetEnergy))
            return stop(Status::NoSolution, "the orbit reached the target energy after burn " + std::to_string(k) +
                                                " of " + std::to_string(count));

        double duration = scheduled.burnTime / timeUnit;
        if (last && k > 0) {
            // First guess for the last burn: the impulse still owed plus Robbins' loss for it.
            const double owed = costToGo(before.energy, before.perigeeRadius) +
                                predictBurn(problem, scheduled, target, options.steering).loss / speedUnit;
            duration = exhaust / startAcceleration * -std::expm1(-owed / exhaust);
        }
        if (!(duration * startAcceleration / exhaust < 1.0))
                return stop(Status::NoSolution, "burn " + std::to_string(k + 1) + " would spend the whole mass");
        const Vector3d normal = before.angularMomentum.normalized();
        double centroidTime = 0.0;
        Vector3d radial;
        if (k == 0) {
            // From the circle every instant is a perigee: burn 1 starts at t = 0.
            centroidTime = thrustCentroidOffset(duration, startAcceleration, exhaust);
            radial = std::cos(centroidTime) * rPrev + std::sin(centroidTime) * vPrev;
        } else {
            centroidTime = previousTime + timeToNextPerigee(1.0, rPrev, vPrev) + options.timingOffset / timeUnit;
            radial = keplerPropagate(1.0, {rPrev, vPrev}, centroidTime - previousTime).position;
        }
        radial.normalize();
        Vector3d horizontal = normal.cross(radial);

        BurnPlan plan;
        plan.toTargetEnergy = last;
        plan.targetEnergy = targetEnergy;
        plan.sampleSpacing = observer && options.samplesPerBurn > 0 ? duration / options.samplesPerBurn : 0.0;
        BurnRun run;
        int placements = 0;
        bool converged = false;
        double previousCentroid = 0.0;
        double previousRadialSpeed = 0.0;
        while (placements < maxPlacements) {
            ++placements;
            const double offset = thrustCentroidOffset(duration, startAcceleration, exhaust);
            plan.startTime = k == 0 ? 0.0 : centroidTime - offset;
            if (k == 0)
                centroidTime = offset;
            if (k > 0 && !(plan.startTime > previousTime))
                return stop(Status::NoSolution,
                            "burn " + std::to_string(k + 1) + " would start before burn " + std::to_string(k) + " ends");
            const OrbitState start = k == 0 ? OrbitState{rPrev, vPrev}
                                            : keplerPropagate(1.0, {rPrev, vPrev}, plan.startTime - previousTime);
            plan.start = {start.position.x(), start.position.y(), start.position.z(),
                          start.velocity.x(), start.velocity.y(), start.velocity.z(), startMass};
            plan.duration = duration;
            plan.steering = ThrustSteering{options.steering, horizontal, radial, centroidTime, primer};
            run = integrator.run(plan);
            if (!run.ok)
                return stop(run.overBudget ? Status::NotConverged : Status::NoSolution,
                            "burn " + std::to_string(k + 1) + ": " + run.reason);

            const Vector3d rc = positionOf(run.centroid);
            const Vector3d vc = velocityOf(run.centroid);
            const Vector3d measuredRadial = rc.normalized();
            const Vector3d measuredHorizontal = rc.cross(vc).normalized().cross(measuredRadial);
            const double turn = std::atan2(horizontal.cross(measuredHorizontal).norm(), horizontal.dot(measuredHorizontal));
            double shift = 0.0;
            if (k > 0 && options.timing == PerigeeTiming::OsculatingAtCentroid) {
                // Root of the osculating radial speed r.v at the centroid as a function of the
                // placement: secant, started with the coast's d(r.v)/dt = v^2 - mu/r = 2E + mu/r.
                const double radialSpeed = rc.dot(vc);
                double slope = 2.0 * before.energy + 1.0 / rc.norm();
                if (placements > 1 && centroidTime != previousCentroid && radialSpeed != previousRadialSpeed)
                    slope = (radialSpeed - previousRadialSpeed) / (centroidTime - previousCentroid);
                previousCentroid = centroidTime;
                previousRadialSpeed = radialSpeed;
                shift = -radialSpeed / slope;
            }
            const double newDuration = run.duration;
            const bool durationSettled = !last || std::abs(newDuration - duration) < placementTolerance;
            radial = measuredRadial;
            horizontal = measuredHorizontal;
            rotateFrame(radial, horizontal, rc.cross(vc).norm() / rc.squaredNorm() * shift);
            centroidTime += shift;
            duration = newDuration;
            if (std::abs(shift) < placementTolerance && turn < placementTolerance && durationSettled) {
                converged = true;
                break;
            }
        }
        if (!converged)
            return stop(Status::NotConverged,
                        "burn " + std::to_string(k + 1) + ": the centroid did not settle at perigee in " +
                            std::to_string(maxPlacements) + " placements");

        const Vector3d rEnd = positionOf(run.end);
        const Vector3d vEnd = velocityOf(run.end);
        const Osculating after = osculate(1.0, rEnd, vEnd);
        const Osculating atCentroid = osculate(1.0, positionOf(run.centroid), velocityOf(run.centroid));
        const Vector3d centroidRadial = positionOf(run.centroid).normalized();

        BurnVerification bv;
        bv.index = k + 1;
        bv.startTime = plan.startTime * timeUnit;
        bv.centroidTime = plan.steering.centroidTime * timeUnit;
        bv.burnTime = run.duration * timeUnit;
        bv.impulse = exhaust * std::log(startMass / run.end[6]) * speedUnit;
        const double perigeeBefore = k == 0 ? 1.0 : before.perigeeRadius;
        bv.impulsiveEquivalent = (costToGo(before.energy, perigeeBefore) - costToGo(after.energy, after.perigeeRadius)) * speedUnit;
        bv.integratedLoss = bv.impulse - bv.impulsiveEquivalent;
        const BurnPrediction prediction = predictBurn(problem, scheduled, target, options.steering);
        bv.predictedLoss = prediction.loss;
        bv.predictedDisplacement = prediction.turnRate * scheduled.secondMoment;
        bv.perigeeDisplacement = (after.perigeeRadius - perigeeBefore) * lengthUnit;
        const Vector3d apseBefore = k == 0 ? centroidRadial : before.eccentricity.normalized();
        bv.perigeeDrift = signedAngle(apseBefore, after.eccentricity.normalized(), normal);
        bv.centroidAnomaly = signedAngle(atCentroid.eccentricity.normalized(), centroidRadial, normal);
        bv.timingIterations = placements;
        result.burns.push_back(bv);

        if (observer) {
            if (k > 0 && options.sampleCoasts && options.samplesPerCoast > 0) {
                // Uniform in eccentric anomaly (dense near perigee, where the orbit curves most);
                // the time of each sample follows from Kepler's equation without solving it.
                const OrbitState from{rPrev, vPrev};
                const EllipseGeometry g = ellipseOf(1.0, from);
                const double sweep = anomalyChange(g, plan.startTime - previousTime);
                for (int i = 0; i < options.samplesPerCoast; ++i) {
                    const double dE = sweep * i / options.samplesPerCoast;
                    const double dt = anomalyTime(g, dE);
                    const OrbitState s = ellipseAt(1.0, from, g, dE, dt);
                    emit(previousTime + dt, {s.position.x(), s.position.y(), s.position.z(), s.velocity.x(),
                                             s.velocity.y(), s.velocity.z(), startMass},
                         false);
                }
            }
            for (const auto& [t, x] : run.samples)
                emit(t, x, true);
        }
        previous = run.end;
        previousTime = run.endTime;
    }

    const Vector3d rFinal = positionOf(previous);
    const Vector3d vFinal = velocityOf(previous);
    const double finalEnergy = specificEnergy(1.0, rFinal, vFinal);
    if (observer && options.sampleCoasts && options.samplesPerCoast > 0 && options.departureTime > 0.0 &&
        osculate(1.0, rFinal, vFinal).eccentricity.norm() > 1.0) {
        const double span = options.departureTime / timeUnit;
        for (int i = 1; i <= options.samplesPerCoast; ++i) {
            const double dt = span * i / options.samplesPerCoast;
            const OrbitState s = hyperbolaPropagate(1.0, rFinal, vFinal, dt);
            emit(previousTime + dt, {s.position.x(), s.position.y(), s.position.z(), s.velocity.x(), s.velocity.y(),
                                     s.velocity.z(), previous[6]},
                 false);
        }
    }
    result.finalVinf = std::sqrt(std::max(0.0, 2.0 * finalEnergy)) * speedUnit;
    result.finalC3 = 2.0 * finalEnergy * speedUnit * speedUnit;
    result.propellantFraction = 1.0 - previous[6];
    result.totalTime = previousTime * timeUnit;
    for (const BurnVerification& b : result.burns) {
        result.integratedLoss += b.integratedLoss;
        result.predictedLoss += b.predictedLoss;
    }
    result.functionEvaluations = integrator.evaluations;
    result.status = Status::Ok;
    return result;
}

} // namespace perigee
