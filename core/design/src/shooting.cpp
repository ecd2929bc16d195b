#include "shooting.h"

#include "perigee/astro/kepler.h"
#include "perigee/flight/dynamics.h"
#include "perigee/flight/flight.h"
#include "perigee/flight/integrate.h"

#include <Eigen/Core>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace odeint = boost::numeric::odeint;

namespace perigee::design {

namespace {

// Flight-path angle: the velocity's angle above the local horizontal.
double flightPathAngle(const State& s)
{
    const double r = std::hypot(s[0], s[1]);
    const double radial = (s[0] * s[2] + s[1] * s[3]) / r;
    const double horizontal = (s[0] * s[3] - s[1] * s[2]) / r;
    return std::atan2(radial, horizontal);
}

// Time to the perigee passage at least half a period after (r, v), elliptic only (the one
// verifySchedule places a burn's centroid on).
double timeToNextPerigee(const State& s)
{
    return kepler::timeToNextPerigee(1.0, energyOf(s), std::hypot(s[0], s[1]), s[0] * s[2] + s[1] * s[3]);
}

// The design's steering in the plane: its pitch programme, or along v for the tangent baseline
// (normalised by hypot: the optimiser's finite differences carry any last-bit change of the
// flight into the answer at ~1e-6).
struct ProgrammeOrTangent {
    const PitchProgramme* pitch = nullptr; // null: tangent

    Eigen::Vector2d direction(double t, const Eigen::Vector2d& r, const Eigen::Vector2d& v) const
    {
        if (pitch)
            return pitch->direction(t, r, v);
        return v / std::hypot(v.x(), v.y());
    }
};

// A planar burn in scaled units (mu = 1): flight's equation of motion with the design's steering.
struct BurnRhs {
    double a0 = 0.0;
    double c = 1.0;
    const PitchProgramme* pitch = nullptr; // null: tangent

    void operator()(const State& x, State& dxdt, double t) const
    {
        poweredRates<2>(PointMass{1.0}, ProgrammeOrTangent{pitch}, a0, c, x, dxdt, t);
    }
};

using Stepper = odeint::runge_kutta_fehlberg78<State>;

// One burn on its fixed grid: the stepper, the counted system, the trace it fills and the
// budget it draws on.
class FixedGridBurn {
public:
    FixedGridBurn(Context& ctx, const BurnRhs& rhs, BurnTrace& trace, bool recordPath)
        : m_ctx(ctx), m_system(detail::counted(rhs, ctx.evaluations)), m_trace(trace), m_recordPath(recordPath)
    {
    }

    // A fixed duration: n = ceil(max(L, T) steps/unit) steps. The thrust acceleration grows
    // as 1/m, so the grid is uniform in ln m (each step spends the same fraction of the mass;
    // nearly uniform in time for small mass ratios), with at least stepsPerUnit steps per unit
    // of time and 8 per unit of ln(m_s/m_e).
    void forDuration(double scale, double duration)
    {
        State x = m_trace.start;
        start(x);
        const double massRate = m_ctx.a0 / m_ctx.c;
        const double ms = x[4];
        const double me = ms - massRate * duration;
        const double logRatio = std::log(ms / me);
        const long n = std::max({4L, static_cast<long>(std::ceil(std::max(scale, duration) * m_ctx.stepsPerUnit)),
                                 static_cast<long>(std::ceil(8.0 * logRatio))});
        const double ignition = m_trace.ignition;
        auto timeAt = [&](long i) {
            return i == n ? ignition + duration
                          : ignition - std::expm1(-logRatio * static_cast<double>(i) / static_cast<double>(n)) * ms / massRate;
        };
        m_trace.endTime = detail::integrateOnGrid(m_stepper, m_system, x, ignition, n, timeAt, [this](double time, const State& s) { record(time, s); },
                                                  [this] { charge(); });
        m_trace.end = x;
    }

    // To the cut-off (flight::CutOff: the target energy, or an apogee target's apogee): steps
    // of L/n (at most an eighth of the mass time m c/a0) until its gap passes 0, the last step's
    // length its root. An empty string when it got there, else why not.
    std::string toCutOff(double scale)
    {
        State x = m_trace.start;
        start(x);
        const double massRate = m_ctx.a0 / m_ctx.c;
        const long n = std::max(4L, static_cast<long>(std::ceil(scale * m_ctx.stepsPerUnit)));
        const double uniform = scale / static_cast<double>(n);
        // The mass would reach zero at m_s c/a0; stop at 99.9 % of that.
        const double burnout = m_trace.ignition + 0.999 * x[4] * m_ctx.c / m_ctx.a0;
        const flight::CutOff cutOff{m_ctx.targetEnergy, m_ctx.targetApogee};
        auto gapOf = [cutOff](const State& s) {
            const double h = s[0] * s[3] - s[1] * s[2];
            return cutOff.gap(energyOf(s), h * h);
        };
        const double gap = gapOf(x);
        if (gap >= 0.0)
            return "the orbit is already at " + std::string(cutOff.what());
        auto stepFor = [&](const State& s, double t) { return std::min({uniform, 0.125 * s[4] / massRate, burnout - t}); };
        const detail::UntilEvent run = detail::integrateOnGridUntilEvent(m_stepper, m_system, x, m_trace.ignition, gap, stepFor,
                                                                         gapOf, [this](double time, const State& s) { record(time, s); },
                                                  [this] { charge(); });
        if (run.stop != detail::Stop::Event)
            return std::string(cutOff.what()) + " was not reached before the propellant ran out";
        m_trace.end = x;
        m_trace.endTime = run.time;
        return {};
    }

private:
    // The lowest osculating perigee over the step points after ignition (the perigee at
    // ignition is the previous burn's, or R on the circle, constrained already).
    void start(const State& x)
    {
        m_trace.minPerigee = std::numeric_limits<double>::infinity();
        if (m_recordPath)
            m_trace.flightPath.emplace_back(0.0, flightPathAngle(x));
        if (m_ctx.path)
            m_ctx.path->emplace_back(m_trace.ignition, x, true);
    }

    void record(double time, const State& s)
    {
        m_trace.minPerigee = std::min(m_trace.minPerigee, osculate(s).perigee);
        if (m_recordPath)
            m_trace.flightPath.emplace_back(time - m_trace.ignition, flightPathAngle(s));
        if (m_ctx.path)
            m_ctx.path->emplace_back(time, s, true);
    }

    void charge() const
    {
        if (m_ctx.evaluations > m_ctx.budget)
            throw BudgetExceeded{};
    }

    Context& m_ctx;
    Stepper m_stepper;
    decltype(detail::counted(std::declval<const BurnRhs&>(), std::declval<long&>())) m_system;
    BurnTrace& m_trace;
    bool m_recordPath = false;
};

// The coast from the end of the burn before to burn k's ignition: the perigee passage, the
// coast time and the state at ignition (a negative coast is integrated backward by Kepler:
// the trajectory stays defined, and smooth, while the constraint coastTime >= 0 pulls it back).
void coastToIgnition(Context& ctx, const State& x, double t, const BurnControl& control, BurnTrace& trace, Shot& shot)
{
    trace.perigeePassage = t + timeToNextPerigee(x);
    trace.ignition = trace.perigeePassage + control.ignitionOffset;
    shot.coastTimes.push_back(trace.ignition - t);
    if (ctx.path)
        for (int i = 0; i < ctx.coastSamples; ++i) {
            const double dt = (trace.ignition - t) * i / ctx.coastSamples;
            ctx.path->emplace_back(t + dt, coast(x, dt), false);
        }
    trace.start = coast(x, trace.ignition - t);
}

// The first `fromBurn` burns of `base` (fromBurn >= 1).
void copyBurns(const Shot& base, std::size_t fromBurn, Shot& shot)
{
    const auto from = static_cast<std::ptrdiff_t>(fromBurn);
    shot.burns.assign(base.burns.begin(), base.burns.begin() + from);
    shot.floorMargins.assign(base.floorMargins.begin(), base.floorMargins.begin() + from);
    shot.energyMargins.assign(base.energyMargins.begin(), base.energyMargins.begin() + from);
    shot.coastTimes.assign(base.coastTimes.begin(), base.coastTimes.begin() + (from - 1));
}

flight::Outcome failed(Reason reason) { return {Status::NoSolution, std::move(reason)}; }

// flight::flyBurns's steps for the design's shot: the Kepler coast to each ignition, the burn
// on its fixed grid, and its margins.
class Shooting {
public:
    Shooting(Context& ctx, const std::vector<BurnControl>& controls, bool tangent, bool recordPaths, Shot& shot)
        : m_ctx(ctx), m_controls(controls), m_tangent(tangent), m_recordPaths(recordPaths), m_shot(shot)
    {
    }

    flight::Outcome coastToPlacement(int k, bool last, const ShotPoint& from, BurnTrace& trace)
    {
        const BurnControl& control = m_controls[static_cast<std::size_t>(k)];
        if (k == 0) {
            trace.ignition = 0.0;
            trace.start = from.state;
        } else {
            if (!(energyOf(from.state) < 0.0))
                return failed("the orbit escaped after burn " + Reason(count(k)));
            coastToIgnition(m_ctx, from.state, from.time, control, trace, m_shot);
        }
        if (!last && !(control.burnTime > 0.0 && control.burnTime * m_ctx.a0 / (trace.start[4] * m_ctx.c) < 0.999))
            return failed("burn " + Reason(count(k + 1)) + " would spend the whole mass");
        return {};
    }

    flight::Outcome burn(int k, bool last, const ShotPoint&, BurnTrace& trace)
    {
        const BurnControl& control = m_controls[static_cast<std::size_t>(k)];
        const PitchProgramme programme = pitchProgrammeOf(control, trace.ignition);
        const BurnRhs rhs{m_ctx.a0, m_ctx.c, m_tangent ? nullptr : &programme};
        FixedGridBurn burn(m_ctx, rhs, trace, m_recordPaths);
        const double scale = m_tangent ? control.burnTime : control.pitchTimeScale;
        if (!last) {
            burn.forDuration(scale, control.burnTime);
        } else if (const std::string why = burn.toCutOff(scale); !why.empty()) {
            return failed("burn " + Reason(count(k + 1)) + ": " + why);
        }
        return {};
    }

    void record(int k, const ShotPoint&, BurnTrace& trace)
    {
        m_shot.floorMargins.push_back(m_ctx.floorRadius - trace.minPerigee);
        if (static_cast<std::size_t>(k) + 1 < m_controls.size())
            m_shot.energyMargins.push_back(energyOf(trace.end) - std::min(m_ctx.targetEnergy, 0.0));
        m_shot.burns.push_back(std::move(trace));
    }

private:
    Context& m_ctx;
    const std::vector<BurnControl>& m_controls;
    bool m_tangent = false;
    bool m_recordPaths = false;
    Shot& m_shot;
};

} // namespace

Osculating2 osculate(const State& s)
{
    const double r = std::hypot(s[0], s[1]);
    const double h = s[0] * s[3] - s[1] * s[2];
    Osculating2 o;
    o.energy = 0.5 * (s[2] * s[2] + s[3] * s[3]) - 1.0 / r;
    const double e = std::sqrt(std::max(0.0, 1.0 + 2.0 * o.energy * h * h));
    o.perigee = h * h / (1.0 + e); // p/(1+e), every conic
    if (o.energy < 0.0)
        o.apogee = h * h / (1.0 - e);
    return o;
}

double apogeeMargin(const State& s, double cap)
{
    const double h = s[0] * s[3] - s[1] * s[2];
    return energyOf(s) * cap + 1.0 - 0.5 * h * h / cap;
}

double energyOf(const State& s) { return 0.5 * (s[2] * s[2] + s[3] * s[3]) - 1.0 / std::hypot(s[0], s[1]); }

State coast(const State& s, double dt)
{
    const OrbitState to = keplerPropagate(1.0, {Eigen::Vector3d(s[0], s[1], 0.0), Eigen::Vector3d(s[2], s[3], 0.0)}, dt);
    return {to.position.x(), to.position.y(), to.velocity.x(), to.velocity.y(), s[4]};
}

namespace {

// Burn 1's ignition on the parking orbit: on the circle at angle phase; on the ellipse the
// thrust centroid offset of a burn of firstBurnTime before its perigee at angle phase.
State parkingStart(const Context& ctx, double firstBurnTime)
{
    const double c = std::cos(ctx.phase);
    const double s = std::sin(ctx.phase);
    if (!ctx.elliptic)
        return {c, s, -s, c, 1.0};
    const double v = ctx.parkingPerigeeSpeed;
    return coast({c, s, -s * v, c * v, 1.0}, -thrustCentroidOffset(firstBurnTime, ctx.a0, ctx.c));
}

Shot shootFrom(Context& ctx, const std::vector<BurnControl>& controls, bool tangent, bool recordPaths, const Shot* base,
               std::size_t fromBurn, double firstBurnTime)
{
    ++ctx.shots;
    Shot shot;
    ShotPoint at{parkingStart(ctx, firstBurnTime), 0.0};
    if (!base)
        fromBurn = 0;
    if (fromBurn > 0) {
        copyBurns(*base, fromBurn, shot);
        at = endOf(shot.burns.back());
    }
    Shooting steps(ctx, controls, tangent, recordPaths, shot);
    const flight::Outcome outcome =
        flight::flyBurns<BurnTrace>(static_cast<int>(fromBurn), static_cast<int>(controls.size()), at, steps);
    if (!outcome.ok()) {
        shot.reason = outcome.reason;
        return shot;
    }
    shot.finalEnergy = energyOf(at.state);
    shot.totalTime = at.time;
    // c ln(m0/mf) - Delta-V_I, Delta-V_I = sqrt(2 + C3) - v_p in units of V0 (v_p = 1 on the circle).
    shot.loss = -ctx.c * std::log(at.state[4]) - (std::sqrt(2.0 + 2.0 * ctx.targetEnergy) - ctx.parkingPerigeeSpeed);
    shot.ok = std::isfinite(shot.loss);
    if (!shot.ok)
        shot.reason = "the integration produced a non-finite state";
    return shot;
}

} // namespace

Shot shoot(Context& ctx, const std::vector<BurnControl>& controls, bool tangent, bool recordPaths, const Shot* base,
           std::size_t fromBurn)
{
    if (!ctx.elliptic || controls.size() > 1 || controls.empty())
        return shootFrom(ctx, controls, tangent, recordPaths, base, fromBurn, controls.empty() ? 0.0 : controls.front().burnTime);
    // One burn from the ellipse: its duration comes from the target-energy event, and its
    // placement from its duration; iterated to a fixed point (the change shrinks as the
    // centroid's sensitivity to the start, a small fraction per iteration).
    double duration = controls.front().burnTime > 0.0 ? controls.front().burnTime : ctx.firstBurnGuess;
    Shot shot;
    {
        // The iterations record no path; the flight at the fixed point does.
        struct Restore {
            Context& ctx;
            std::vector<std::tuple<double, State, bool>>* path;
            ~Restore() { ctx.path = path; }
        } restore{ctx, ctx.path};
        ctx.path = nullptr;
        for (int iteration = 0; iteration < 30; ++iteration) {
            shot = shootFrom(ctx, controls, tangent, false, nullptr, 0, duration);
            if (!shot.ok)
                return shot;
            const double flown = shot.burns.back().endTime - shot.burns.back().ignition;
            const bool settled = std::abs(flown - duration) < 1e-13 * std::max(1.0, flown);
            duration = flown;
            if (settled)
                break;
        }
    }
    return recordPaths || ctx.path ? shootFrom(ctx, controls, tangent, recordPaths, nullptr, 0, duration) : shot;
}

Shot placeAtPerigee(Context& ctx, std::vector<BurnControl>& controls, bool tangent, bool recordPaths)
{
    Shot shot;
    // Masses before each burn follow from the fixed durations: m_k = m_{k-1} - (a0/c) T_k.
    double mass = 1.0;
    for (std::size_t k = 0; k < controls.size(); ++k) {
        BurnControl& control = controls[k];
        // A burn that would spend the whole mass has no centroid: an outcome, as in shoot
        // (99.9 % for burns 1..N-1; the last one's guess only where A-16 has no answer).
        if (!(control.burnTime * ctx.a0 / (mass * ctx.c) < (k + 1 < controls.size() ? 0.999 : 1.0))) {
            shot.reason = Reason("burn ") + count(static_cast<long long>(k) + 1) + " would spend the whole mass";
            return shot;
        }
        if (k > 0)
            control.ignitionOffset = -thrustCentroidOffset(control.burnTime, ctx.a0 / mass, ctx.c);
        if (k + 1 < controls.size())
            mass -= ctx.a0 / ctx.c * control.burnTime;
    }
    for (int iteration = 0; iteration < 20; ++iteration) {
        shot = shoot(ctx, controls, tangent, recordPaths);
        if (!shot.ok || controls.size() == 1)
            return shot;
        BurnControl& last = controls.back();
        const double duration = shot.burns.back().endTime - shot.burns.back().ignition;
        const double offset = -thrustCentroidOffset(duration, ctx.a0 / shot.burns.back().start[4], ctx.c);
        const double change = std::abs(offset - last.ignitionOffset);
        last.ignitionOffset = offset;
        last.burnTime = duration;
        if (change < 1e-12)
            return shoot(ctx, controls, tangent, recordPaths);
    }
    return shot;
}

void flyOpenCoast(Context& ctx, const State& s0, double t0, double step, int count, double reach,
                  std::vector<std::tuple<double, State, bool>>& out)
{
    Stepper stepper;
    const BurnRhs thrustFree{0.0, ctx.c, nullptr};
    const auto freeFlight = detail::counted(thrustFree, ctx.evaluations);
    State s = s0;
    double t = t0;
    for (int i = 1; i <= count; ++i) {
        for (int j = 0; j < 4; ++j, t += 0.25 * step)
            stepper.do_step(freeFlight, s, t, 0.25 * step);
        out.emplace_back(t, s, false);
        if (std::hypot(s[0], s[1]) > reach)
            break;
    }
}

} // namespace perigee::design
