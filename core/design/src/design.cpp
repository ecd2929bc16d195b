#include "perigee/design/design.h"

#include "caps.h"
#include "controls.h"
#include "nlp.h"
#include "shooting.h"
#include "warmstart.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/base/limits.h"
#include "perigee/base/target.h"
#include "perigee/flight/dynamics.h"
#include "perigee/flight/flight.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

namespace perigee {

using design::BudgetExceeded;
using design::BurnTrace;
using design::Context;
using design::Osculating2;
using design::Shot;
using design::State;

namespace {

constexpr double pi = constants::pi;

void checkOptions(const EscapeProblem& problem, double c3, int burns, const DesignOptions& options)
{
    problem.validate();
    requireAbove("c3", c3, minTargetC3(problem), maxTargetC3(problem), Quantity::C3);
    requireInRange("burns", burns, limits::minBurns, limits::maxBurns);
    requireInRange("bodyRadius", problem.bodyRadius, limits::minBodyRadius, std::nextafter(problem.parkingRadius, 0.0), Quantity::Distance);
    if (options.perigeeFloorAltitude)
        requireInRange(Setting::PerigeeFloor, *options.perigeeFloorAltitude,
                       limits::minPerigeeFloorAltitude, problem.parkingRadius - problem.bodyRadius, Quantity::Distance);
    if (options.totalTime)
        requireAbove(Setting::TotalTime, *options.totalTime, 0.0, limits::maxDuration, Quantity::Hours);
    design::checkCaps(problem, options);
    requireInRange("steeringOrder", options.steeringOrder, limits::minSteeringOrder, limits::maxSteeringOrder);
    requireInRange("stepsPerUnit", options.stepsPerUnit, limits::minStepsPerUnit, limits::maxStepsPerUnit);
    requireInRange("optimizerTolerance", options.optimizerTolerance, limits::minOptimizerTolerance,
                   limits::maxOptimizerTolerance);
    requireInRange("maxIterations", options.maxIterations, limits::minOptimizerIterations, limits::maxOptimizerIterations);
    requireInRange(Setting::MaxEvaluations, static_cast<double>(options.maxFunctionEvaluations),
                   limits::minDesignEvaluations, limits::maxDesignEvaluations);
    requireInRange("samplesPerBurn", options.samplesPerBurn, limits::minCurvePoints, limits::maxDesignSamplesPerBurn);
    requireInRange("parkingPhase", options.parkingPhase, -limits::maxParkingPhase, limits::maxParkingPhase, Quantity::Angle);
}

ScaledUnits unitsOf(const EscapeProblem& problem)
{
    return ScaledUnits::of(problem.gravitationalParameter, problem.parkingRadius);
}

double defaultFloorAltitude(const EscapeProblem& problem, const DesignOptions& options)
{
    return options.perigeeFloorAltitude.value_or(std::min(100.0 * constants::kilometre, 0.5 * (problem.parkingRadius - problem.bodyRadius)));
}

Context contextOf(const EscapeProblem& problem, const Target& target, const DesignOptions& options)
{
    const ScaledUnits sc = unitsOf(problem);
    Context ctx;
    ctx.a0 = problem.initialAcceleration() * sc.time / sc.speed;
    ctx.c = problem.exhaustVelocity() / sc.speed;
    ctx.targetEnergy = 0.5 * target.c3() / (sc.speed * sc.speed);
    if (const std::optional<double> apogee = target.apogeeRadius())
        ctx.targetApogee = *apogee / sc.length;
    ctx.floorRadius = (problem.bodyRadius + defaultFloorAltitude(problem, options)) / sc.length;
    if (const std::optional<double> cap = design::apogeeCapAltitude(problem, options))
        ctx.apogeeCap = (problem.bodyRadius + *cap) / sc.length;
    if (options.maxTotalTime)
        ctx.maxTotalTime = *options.maxTotalTime / sc.time;
    if (options.maxBurnTime)
        ctx.maxBurnTime = *options.maxBurnTime / sc.time;
    ctx.stepsPerUnit = options.stepsPerUnit;
    ctx.phase = options.parkingPhase;
    ctx.budget = options.maxFunctionEvaluations;
    if (problem.ellipticParking()) {
        ctx.elliptic = true;
        ctx.parkingPerigeeSpeed = problem.parkingPerigeeSpeed() / sc.speed;
        ctx.parkingEnergy = 0.5 * problem.parkingC3() / (sc.speed * sc.speed);
        const double impulse = std::sqrt(2.0 + 2.0 * ctx.targetEnergy) - ctx.parkingPerigeeSpeed;
        ctx.firstBurnGuess = ctx.c / ctx.a0 * -std::expm1(-impulse / ctx.c);
    }
    return ctx;
}

// One design's run: the problem, its scaled context and the result being filled.
class DesignRun {
public:
    DesignRun(const EscapeProblem& problem, const Target& target, int burns, const DesignOptions& options,
              const DesignResult* from = nullptr)
        : m_problem(problem), m_options(options), m_units(unitsOf(problem)), m_ctx(contextOf(problem, target, options)),
          m_burns(burns), m_target(target), m_from(from)
    {
        const double c3 = target.c3();
        m_result.burnCount = burns;
        m_result.c3 = c3;
        m_result.apogeeRadius = target.apogeeRadius();
        m_result.totalImpulse = std::sqrt(2.0 * problem.circularSpeed() * problem.circularSpeed() + c3) - problem.parkingPerigeeSpeed();
        m_result.perigeeFloorAltitude = defaultFloorAltitude(problem, options);
        m_result.maxApogeeAltitude = design::apogeeCapAltitude(problem, options);
    }

    DesignResult run()
    {
        if (const std::optional<DesignResult> early = checkFeasible())
            return *early;
        try {
            design::WarmStart start = warmStart();
            if (!start.failure.empty())
                return finish(Status::Infeasible, start.failure);
            if (!start.shot.ok)
                return finish(Status::Infeasible, "no start point reaches the target: " + start.shot.reason);
            return solve(start);
        } catch (const BudgetExceeded&) {
            return finish(Status::NotConverged, evaluationBudgetReason("the design", m_options.maxFunctionEvaluations) +
                                                    " before its start point was found");
        }
    }

private:
    DesignResult finish(Status status, Reason reason)
    {
        m_result.status = status;
        m_result.reason = std::move(reason);
        m_result.functionEvaluations = m_ctx.evaluations;
        m_result.evaluations = m_ctx.shots;
        return m_result;
    }

    // Answers that need no integration: N out of the design's range, a floor no intermediate
    // orbit can keep, a required time shorter than the rocket equation's.
    std::optional<DesignResult> checkFeasible()
    {
        const int burns = m_burns;
        if (burns > limits::maxDesignBurns)
            return finish(Status::OutOfRange, "N = " + Reason(count(burns)) + " burns is out of range: design optimises N = " +
                                                  count(limits::minBurns) + " to " + count(limits::maxDesignBurns) + " (docs/design.md says why)");
        // Burns 1..N-1 must end on orbits with E <= min(E_t, 0) - 0.001 mu/R. A bound orbit of
        // energy E has a = -mu/(2E) and its perigee a(1 - e) <= a, so when even the largest such a
        // lies under the floor, every intermediate orbit breaks it: no N-burn design exists (a target
        // this close above the parking orbit's energy is reached in one burn).
        if (burns > 1) {
            const double cap = std::min(m_ctx.targetEnergy, 0.0) - design::kBoundMargin;
            if (cap < 0.0 && -0.5 / cap < m_ctx.floorRadius) {
                const double largest = -0.5 / cap * m_units.length;
                return finish(Status::Infeasible,
                              "the perigee floor at " + Reason(significant(m_result.perigeeFloorAltitude, Quantity::Distance, 6)) +
                                  " altitude cannot hold in " + count(burns) + " burns: burns 1 to " +
                                  count(burns - 1) + " must end at least 0.001 mu/R below the target energy, on orbits of " +
                                  "semi-major axis at most " + significant(largest, Quantity::Distance, 7) + ", whose perigee (at most a) lies " +
                                  significant(m_problem.bodyRadius + m_result.perigeeFloorAltitude - largest, Quantity::Distance, 4) +
                                  " below the floor; use N = 1 or a lower floor");
            }
        }
        // Every orbit after burns 1..N-1 has an apogee at least the parking orbit's.
        if (burns > 1 && m_problem.ellipticParking() && m_problem.parkingApogeeRadius / m_units.length > m_ctx.apogeeCap)
            return finish(Status::Infeasible,
                          "the apogee cap at " + Reason(significant(*m_result.maxApogeeAltitude, Quantity::Distance, 6)) +
                              " altitude lies below the parking orbit's apogee at " +
                              significant(m_problem.parkingApogeeRadius - m_problem.bodyRadius, Quantity::Distance, 6) +
                              ": raise " + Setting::MaxApogee + " or lower " + Setting::ParkingApogee);
        // The rocket equation's time for Delta-V_I: no N-burn departure burns for less (every
        // finite-burn loss is >= 0), so a shorter required time is infeasible.
        m_impulse = m_result.totalImpulse / m_units.speed;
        m_rocketTime = m_ctx.c / m_ctx.a0 * -std::expm1(-m_impulse / m_ctx.c);
        const std::optional<double> time = m_options.totalTime ? m_options.totalTime : m_options.maxTotalTime;
        if (time && *time / m_units.time < m_rocketTime)
            return finish(Status::Infeasible, "a total time of " + Reason(significant(*time, Quantity::Hours, 4)) +
                                                  " is shorter than the " + significant(m_rocketTime * m_units.time, Quantity::Hours, 4) +
                                                  " the engine needs to deliver Delta-V_I at all: allow more (" +
                                                  (m_options.totalTime ? Setting::TotalTime : Setting::MaxTotalTime) + ")");
        if (m_options.maxBurnTime && burns * *m_options.maxBurnTime / m_units.time < m_rocketTime)
            return finish(Status::Infeasible, count(burns) + Reason(" burns of at most ") +
                                                  significant(*m_options.maxBurnTime, Quantity::Time, 4) + " fire for less than the " +
                                                  significant(m_rocketTime * m_units.time, Quantity::Time, 4) +
                                                  " the engine needs to deliver Delta-V_I: use more burns (" + Setting::Burns +
                                                  ") or a longer " + Setting::MaxBurnTime);
        return std::nullopt;
    }

    design::WarmStart warmStart()
    {
        design::WarmStart start =
            design::tangentStart(m_ctx, m_burns, m_options.steeringOrder, m_rocketTime, m_impulse, m_units, m_result);
        if (m_from && design::tryDesignStart(m_ctx, *m_from, m_options.steeringOrder, m_units, m_result, start))
            return start;
        if (start.failure.empty() && m_options.computeBaselines)
            design::trySingletonStart(m_ctx, m_problem, m_target, m_burns, m_options.steeringOrder, m_units, m_result, start);
        return start;
    }

    design::Nlp buildNlp(const design::WarmStart& start)
    {
        design::Nlp nlp;
        nlp.ctx = &m_ctx;
        nlp.layout = {m_burns, m_options.steeringOrder, start.scales};
        nlp.lossScale = std::max(std::abs(start.shot.loss), 1e-14);
        if (m_options.totalTime)
            nlp.requiredTime = *m_options.totalTime / m_units.time;
        nlp.inequalityCount = design::Nlp::inequalitiesOf(m_burns, m_ctx);
        return nlp;
    }

    DesignResult solve(const design::WarmStart& start)
    {
        design::Nlp nlp = buildNlp(start);
        m_lossScale = nlp.lossScale;
        const design::Bounds bounds = design::boundsOf(nlp.layout, m_ctx);
        std::vector<double> x = nlp.layout.pack(start.controls);
        design::Solution solution = design::solveWithRestarts(nlp, x, bounds, m_options);
        if (!nlp.bestX.empty() && !solution.budget && solution.failure.empty() && !solution.maxIterations())
            polish(nlp, x, bounds, solution);
        m_result.iterations = nlp.iterations;
        if (nlp.bestX.empty())
            return finish(solution.budget ? Status::NotConverged : Status::Infeasible,
                          solution.budget ? evaluationBudgetReason("the design", m_options.maxFunctionEvaluations) +
                                                " before any point met the constraints"
                                          : infeasibleReason());
        x = nlp.bestX;
        const std::vector<BurnControl> controls = nlp.layout.unpack(x.data());
        const Shot best = design::shoot(m_ctx, controls, false);
        if (!solution.budget)
            m_result.kktResidual = m_kkt ? *m_kkt : design::kktResidual(nlp, x, bounds);
        assemble(best, controls);
        m_result.activeConstraints = design::activeConstraints(m_problem, m_result, m_options);
        return verdict(solution);
    }

    // Along an active apogee cap the loss falls by less than the relative tolerance per step
    // well before the point is stationary: where the KKT residual fails its limit, SLSQP goes
    // on from the best point at a thousandth of the tolerance (the time-open optimum is left as
    // it was, its residual already far below the limit).
    void polish(design::Nlp& nlp, std::vector<double>& x, const design::Bounds& bounds, design::Solution& solution)
    {
        std::vector<double> best = nlp.bestX;
        try {
            m_kkt = design::kktResidual(nlp, best, bounds);
        } catch (const BudgetExceeded&) {
            solution.budget = true;
            return;
        }
        m_result.kktResidual = *m_kkt;
        if (kktRelativeToLoss() <= limits::maxDesignKktResidual)
            return;
        DesignOptions tighter = m_options;
        tighter.optimizerTolerance = std::max(limits::minOptimizerTolerance, 1e-3 * m_options.optimizerTolerance);
        x = best;
        solution = design::solveWithRestarts(nlp, x, bounds, tighter);
        m_kkt.reset();
    }

    // The result at the best feasible point.
    void assemble(const Shot& best, const std::vector<BurnControl>& controls)
    {
        const double v0 = m_units.speed;
        m_result.gravityLoss = best.loss * v0;
        m_result.propellantFraction = 1.0 - best.burns.back().end[4];
        m_result.totalTime = best.totalTime * m_units.time;
        double perigeeBefore = 1.0;
        double energyBefore = m_ctx.parkingEnergy;
        for (int k = 0; k < m_burns; ++k) {
            const BurnTrace& b = best.burns[static_cast<std::size_t>(k)];
            const BurnControl& c = controls[static_cast<std::size_t>(k)];
            DesignedBurn d = designedBurn(k, b, c);
            const Osculating2 after = design::osculate(b.end);
            const flight::CutOff target{m_ctx.targetEnergy, m_ctx.targetApogee};
            d.gravityLoss = d.deliveredDv - (flight::costToGo(target, energyBefore, perigeeBefore) -
                                             flight::costToGo(target, after.energy, after.perigee)) * v0;
            perigeeBefore = after.perigee;
            energyBefore = after.energy;
            m_result.burns.push_back(std::move(d));
        }
        const State& x = best.burns.back().end;
        m_result.finalState = {Eigen::Vector3d(x[0], x[1], 0.0) * m_units.length, Eigen::Vector3d(x[2], x[3], 0.0) * v0};
        // The last burn ends on the target energy or apogee: a C3 = 0 target rounds to either side.
        if (m_ctx.targetEnergy < 0.0)
            m_result.finalOrbit = kepler::boundOrbitOf(m_problem.gravitationalParameter, m_result.finalState);
    }

    // Burn k's times, orbit after, control and sampled steering (not its loss).
    DesignedBurn designedBurn(int k, const BurnTrace& b, const BurnControl& c) const
    {
        const ScaledUnits& sc = m_units;
        DesignedBurn d;
        d.index = k + 1;
        d.ignitionTime = b.ignition * sc.time;
        const double duration = b.endTime - b.ignition;
        d.burnTime = duration * sc.time;
        if (k > 0)
            d.centroidOffset = (c.ignitionOffset + thrustCentroidOffset(duration, m_ctx.a0 / b.start[4], m_ctx.c)) * sc.time;
        d.deliveredDv = m_ctx.c * std::log(b.start[4] / b.end[4]) * sc.speed;
        const Osculating2 after = design::osculate(b.end);
        d.perigeeRadius = after.perigee * sc.length;
        d.perigeeAltitude = d.perigeeRadius - m_problem.bodyRadius;
        // The last burn ends on the target energy or apogee: open (no apogee) unless C3 < 0.
        const bool closed = k + 1 < m_burns ? after.energy < 0.0 : m_ctx.targetEnergy < 0.0;
        if (closed && std::isfinite(after.apogee) && after.apogee > 0.0) {
            d.apogeeRadius = after.apogee * sc.length;
            d.apogeeAltitude = *d.apogeeRadius - m_problem.bodyRadius;
        }
        d.minPerigeeAltitude = b.minPerigee * sc.length - m_problem.bodyRadius;
        d.control = design::siControl(c, sc);
        if (k + 1 == m_burns)
            d.control.burnTime = d.burnTime;
        const PitchProgramme programme = pitchProgrammeOf(c, 0.0);
        for (int i = 0; i < m_options.samplesPerBurn; ++i) {
            const double t = duration * i / (m_options.samplesPerBurn - 1);
            d.steering.push_back({t * sc.time, programme.pitchAt(t)});
        }
        return d;
    }

    // How the solve ended, once the best point is assembled.
    DesignResult verdict(const design::Solution& solution)
    {
        if (solution.budget)
            return finish(Status::NotConverged, evaluationBudgetReason("the design", m_options.maxFunctionEvaluations) +
                                                    "; the best point so far is attached");
        if (!solution.failure.empty())
            return finish(Status::NotConverged, "the optimiser stopped: " + solution.failure + "; the best point so far is attached");
        if (solution.maxIterations())
            return finish(Status::NotConverged, "the optimiser used its " + Reason(count(m_options.maxIterations)) +
                                                    " iterations; the best point so far is attached");
        // One polynomial per burn cannot follow a burn that spirals out over revolutions: there
        // tangent steering can beat the design, which is then no optimum (time-open only; a
        // required time may rightly cost more than the time-open baseline).
        if (!m_options.totalTime && m_result.tangentLoss && m_result.tangentRespectsFloor && m_result.tangentRespectsCaps &&
            m_result.gravityLoss > *m_result.tangentLoss * (1.0 + 1e-9)) {
            double longest = 0.0;
            for (const DesignedBurn& b : m_result.burns)
                longest = std::max(longest, b.burnTime / m_units.time / (2.0 * pi));
            return finish(Status::NotConverged,
                          "the degree-" + Reason(count(m_options.steeringOrder)) + " pitch programme loses " +
                              significant(m_result.gravityLoss, Quantity::Speed, 6) + ", more than tangent steering's " +
                              significant(*m_result.tangentLoss, Quantity::Speed, 6) + ": the longest burn spans " + ratio(longest, 3) +
                              " parking-orbit revolutions, more than one polynomial steers well (raise " + Setting::SteeringOrder + " or N)");
        }
        if (Reason broken = design::capViolation(m_problem, m_result, m_options); !broken.empty())
            return finish(Status::NotConverged, std::move(broken));
        m_result.kktResidual = kktRelativeToLoss(); // the reported residual is the one checked
        if (!(m_result.kktResidual <= limits::maxDesignKktResidual))
            return finish(Status::NotConverged,
                          "the optimality check failed: the KKT residual " + Reason(ratio(m_result.kktResidual, 3)) + " is above " +
                              ratio(limits::maxDesignKktResidual, 3) + " (the best point so far is attached): use fewer burns (" +
                              Setting::Burns + "), a lower " + Setting::MaxApogee + " or a " + Setting::MaxTotalTime);
        return finish(Status::Ok, {});
    }

    // The KKT residual is relative to the loss; a loss below 1e-5 V0 (a target just above the
    // parking orbit's energy, where every loss is nearly 0) measures it against 1e-5 V0 instead:
    // relative to nothing a gradient is noise, and a residual of the limit then moves the loss
    // by 1e-7 V0 (under a millimetre per second in low orbit) per unit of a variable.
    double kktRelativeToLoss() const { return m_result.kktResidual * m_lossScale / std::max(m_lossScale, 1e-5); }

    // Why no point met the constraints: the ones in force.
    Reason infeasibleReason() const
    {
        Reason why("no point met the constraints (the perigee floor, bound intermediate orbits, non-negative coasts");
        if (m_options.totalTime)
            why += Reason(", the total time (") + Setting::TotalTime + ")";
        if (std::isfinite(m_ctx.apogeeCap))
            why += Reason(", the apogee cap (") + Setting::MaxApogee + ")";
        if (m_options.maxTotalTime)
            why += Reason(", the time cap (") + Setting::MaxTotalTime + ")";
        if (m_options.maxBurnTime)
            why += Reason(", the burn-time cap (") + Setting::MaxBurnTime + ")";
        return why + "): relax one of them or change N";
    }

    const EscapeProblem& m_problem;
    const DesignOptions& m_options;
    const ScaledUnits m_units;
    Context m_ctx;
    int m_burns = 0;
    Target m_target;
    const DesignResult* m_from = nullptr; // designDepartureFrom's start
    double m_impulse = 0.0;    // Delta-V_I, scaled
    double m_rocketTime = 0.0; // the rocket equation's time for it, scaled
    std::optional<double> m_kkt; // the KKT residual at the best point, once computed
    double m_lossScale = 1.0;    // the NLP's loss unit (the start's loss), scaled
    DesignResult m_result;
};

// The orbit after the last burn for plotting: one period when bound, else until r passes the
// reach (3 R, or 1.05 times the largest apogee, as the orbit view frames the coasts).
void sampleFinalOrbit(Context& ctx, const Shot& shot, int coastSamples, std::vector<std::tuple<double, State, bool>>& path)
{
    const State x = shot.burns.back().end;
    const double t0 = shot.burns.back().endTime;
    const Osculating2 after = design::osculate(x);
    double reach = 3.0;
    for (const BurnTrace& b : shot.burns)
        if (const Osculating2 o = design::osculate(b.end); std::isfinite(o.apogee))
            reach = std::max(reach, 1.05 * o.apogee);
    if (after.energy < 0.0) {
        const double period = 2.0 * pi * std::pow(-0.5 / after.energy, 1.5);
        for (int i = 1; i <= 4 * coastSamples; ++i)
            path.emplace_back(t0 + period * i / (4 * coastSamples), design::coast(x, period * i / (4 * coastSamples)), false);
    } else {
        // keplerPropagate is elliptic only: the open leg is integrated thrust-free (RKF78,
        // a parking-orbit period per coastSamples steps, four substeps each; a plot's accuracy).
        design::flyOpenCoast(ctx, x, t0, 2.0 * pi / coastSamples, 100 * coastSamples, reach, path);
    }
}

} // namespace

DesignEvaluation evaluateDesign(const EscapeProblem& problem, const Target& target, const std::vector<BurnControl>& controls,
                                const DesignOptions& options)
{
    checkOptions(problem, target.c3(), static_cast<int>(controls.size()), options);
    const ScaledUnits sc = unitsOf(problem);
    Context ctx = contextOf(problem, target, options);
    DesignEvaluation out;
    Shot shot;
    try {
        shot = design::shoot(ctx, design::scaledControls(controls, sc), false);
    } catch (const BudgetExceeded&) {
        out.reason = evaluationBudgetReason("the integration", options.maxFunctionEvaluations, false);
        out.functionEvaluations = ctx.evaluations;
        return out;
    }
    out.functionEvaluations = ctx.evaluations;
    out.ok = shot.ok;
    out.reason = shot.reason;
    if (!shot.ok)
        return out;
    const double v2 = sc.speed * sc.speed;
    out.gravityLoss = shot.loss * sc.speed;
    out.finalC3 = 2.0 * shot.finalEnergy * v2;
    out.totalTime = shot.totalTime * sc.time;
    for (const BurnTrace& b : shot.burns)
        out.burnTimes.push_back((b.endTime - b.ignition) * sc.time);
    for (double m : shot.energyMargins)
        out.endEnergyMargins.push_back(m * v2);
    for (double m : shot.floorMargins)
        out.floorMargins.push_back(m * sc.length);
    for (double t : shot.coastTimes)
        out.coastTimes.push_back(t * sc.time);
    return out;
}

std::vector<TrajectorySample> designedTrajectory(const EscapeProblem& problem, const DesignResult& design,
                                                 const DesignOptions& options, int coastSamples)
{
    if (design.burns.empty())
        return {};
    checkOptions(problem, design.c3, static_cast<int>(design.burns.size()), options);
    requireInRange("coastSamples", coastSamples, limits::minCurvePoints, limits::maxCurvePoints);
    const ScaledUnits sc = unitsOf(problem);
    Context ctx = contextOf(problem, design.apogeeRadius ? Target::fromApogeeRadius(problem, *design.apogeeRadius) : Target::fromC3(design.c3),
                            options);
    std::vector<std::tuple<double, State, bool>> path;
    ctx.path = &path;
    ctx.coastSamples = coastSamples;
    std::vector<BurnControl> controls;
    for (const DesignedBurn& b : design.burns)
        controls.push_back(b.control);
    Shot shot;
    try {
        shot = design::shoot(ctx, design::scaledControls(controls, sc), false);
    } catch (const BudgetExceeded&) {
        return {};
    }
    if (!shot.ok)
        return {};
    sampleFinalOrbit(ctx, shot, coastSamples, path);
    std::vector<TrajectorySample> out;
    out.reserve(path.size());
    for (const auto& [t, s, thrusting] : path) {
        TrajectorySample sample;
        sample.time = t * sc.time;
        sample.position = Eigen::Vector3d(s[0], s[1], 0.0) * sc.length;
        sample.velocity = Eigen::Vector3d(s[2], s[3], 0.0) * sc.speed;
        sample.massFraction = s[4];
        sample.thrusting = thrusting;
        out.push_back(sample);
    }
    return out;
}

DesignResult designDeparture(const EscapeProblem& problem, const Target& target, int burns, const DesignOptions& options)
{
    checkOptions(problem, target.c3(), burns, options);
    return DesignRun(problem, target, burns, options).run();
}

DesignResult designDepartureFrom(const EscapeProblem& problem, const Target& target, const DesignResult& start,
                                 const DesignOptions& options)
{
    const int burns = start.burnCount;
    checkOptions(problem, target.c3(), burns, options);
    return DesignRun(problem, target, burns, options, &start).run();
}

} // namespace perigee
