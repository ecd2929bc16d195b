#include "perigee/departure/departure.h"

#include "common.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/base/limits.h"
#include "perigee/singleton/solver.h"

#include "perigee/astro/kepler.h"
#include "perigee/flight/flight.h"
#include "perigee/flight/integrate.h"

#include <Eigen/Geometry>
#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace odeint = boost::numeric::odeint;

namespace perigee {

using Eigen::Vector3d;

using namespace departure;

namespace departure {

void checkOptions(const DepartureOptions& options, const EscapeProblem& problem)
{
    requireInRange("relativeTolerance", options.relativeTolerance, limits::minRelativeTolerance, limits::maxRelativeTolerance);
    requireInRange("asymptoteRadius (in parking radii)", options.asymptoteRadius, limits::minAsymptoteRadius,
                   limits::maxAsymptoteRadius);
    requireInRange("maxFunctionEvaluations", static_cast<double>(options.maxFunctionEvaluations),
                   static_cast<double>(limits::minFunctionEvaluations), static_cast<double>(limits::maxFunctionEvaluations));
    validateZonalField({problem.gravitationalParameter, options.j2, options.j2ReferenceRadius});
}

} // namespace departure


double rightAscensionOf(const Vector3d& d) { return wrapTwoPi(std::atan2(d.y(), d.x())); }
double declinationOf(const Vector3d& d) { return std::atan2(d.z(), std::hypot(d.x(), d.y())); }

std::vector<Eigen::Vector2d> planeTrack(double inclination, double raan, int count)
{
    requireInRange("inclination", inclination, limits::minInclination, limits::maxInclination, Quantity::Angle);
    requireInRange("raan", raan, -limits::maxUnreducedAngle, limits::maxUnreducedAngle, Quantity::Angle);
    requireInRange("count", count, limits::minCurvePoints, limits::maxTrackPoints);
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
    requirePositive("mu", mu, limits::maxFinite, Quantity::GravitationalParameter);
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
    requireInRange("inclination", o.inclination, limits::minInclination, limits::maxInclination, Quantity::Angle);
    requireInRange("raan", o.raan, -limits::maxUnreducedAngle, limits::maxUnreducedAngle, Quantity::Angle);
    requireInRange("ignition argument of latitude", o.ignitionArgumentOfLatitude,
                   -limits::maxUnreducedAngle, limits::maxUnreducedAngle, Quantity::Angle);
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
        flight.finalState = {Vector3d::Zero(), Vector3d::Zero()};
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
        throw Error("schedule has no burns: it must have " + Reason(count(limits::minBurns)) + " .. " + count(limits::maxBurns));
    requirePositive("schedule.vinf", schedule.vinf, limits::maxVinfOverEscapeSpeed * problem.escapeSpeed(), Quantity::Speed);
    for (const Burn& b : schedule.burns) {
        requirePositive("schedule burn time", b.burnTime, limits::maxDuration, Quantity::Time);
        requirePositive("schedule burn start mass fraction", b.startMassFraction, limits::maxMassFraction);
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
        throw Error("design has " + Reason(count(static_cast<long long>(design.burns.size()))) + " burns: it must have " +
                    count(limits::minBurns) + " .. " + count(limits::maxBurns));
    const double maxVinf = limits::maxVinfOverEscapeSpeed * problem.escapeSpeed();
    requirePositive("design.c3", design.c3, maxVinf * maxVinf, Quantity::C3);
    for (const DesignedBurn& b : design.burns) {
        requirePositive("design burn time", b.control.burnTime, limits::maxDuration, Quantity::Time);
        requirePositive("design pitch time scale", b.control.pitchTimeScale, limits::maxDuration, Quantity::Time);
        requireInRange("design ignition offset", b.control.ignitionOffset, -limits::maxDuration,
                       limits::maxDuration, Quantity::Time);
        if (b.control.pitch.empty())
            throw Error("design burn " + Reason(count(b.index)) + " has no pitch programme");
        for (double c : b.control.pitch)
            requireInRange("design pitch coefficient", c, -limits::maxPitchCoefficient, limits::maxPitchCoefficient, Quantity::Angle);
    }
    FlightPlan plan;
    plan.vinf = std::sqrt(design.c3);
    plan.design = &design;
    return flyPlan(problem, plan, orientation, options);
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
    requireInRange("RAAN at epoch", epoch.raan, -limits::maxUnreducedAngle, limits::maxUnreducedAngle, Quantity::Angle);
    requireInRange("argument of latitude at epoch", epoch.argumentOfLatitude,
                   -limits::maxUnreducedAngle, limits::maxUnreducedAngle, Quantity::Angle);
    problem.validate();
    checkOptions(options, problem);
    requireInRange("inclination", inclination, limits::minInclination, limits::maxInclination, Quantity::Angle);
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
    throw Error("loiterRates: no two nodal passages were found: " +
                evaluationBudgetReason("the integration", options.maxFunctionEvaluations));
}
} // namespace

std::vector<DepartureWindow> departureWindows(const EscapeProblem& problem, const DepartureAim& aim, double inclination,
                                              const LoiterState& epoch, double windowLength, const DepartureOptions& options,
                                              int maxWindows)
{
    requirePositive("window length", windowLength, limits::maxDuration, Quantity::Time);
    requireInRange("RAAN at epoch", epoch.raan, -limits::maxUnreducedAngle, limits::maxUnreducedAngle, Quantity::Angle);
    requireInRange("argument of latitude at epoch", epoch.argumentOfLatitude,
                   -limits::maxUnreducedAngle, limits::maxUnreducedAngle, Quantity::Angle);
    requireInRange("maxWindows", maxWindows, limits::minWindows, limits::maxWindows);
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
