#include "perigee/design/design.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/base/target.h"
#include "perigee/flight/dynamics.h"
#include "perigee/singleton/model.h"
#include "perigee/singleton/solver.h"
#include "perigee/singleton/verify.h"

#include "perigee/astro/kepler.h"
#include "perigee/flight/integrate.h"

#include <Eigen/Dense>
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <tuple>

namespace odeint = boost::numeric::odeint;

namespace perigee {

namespace {

// Planar state in scaled units (length R, time sqrt(R^3/mu), so mu = 1 and V0 = 1):
// x, y, vx, vy, m/m0.
using State = std::array<double, 5>;

constexpr double pi = constants::pi;

struct BudgetExceeded {};

// "Bound below the target" for burns 1..N-1 means E <= min(E_t, 0) - 0.001 mu/R: apogee below
// ~2000 R. Without a margin, a time-open optimum far above escape parks burn 1 at E = 0-,
// whose coast (a period of decades) neither flies nor propagates well.
constexpr double kBoundMargin = 1e-3;

struct Osculating2 {
    double energy = 0.0;
    double perigee = 0.0;
    double apogee = std::numeric_limits<double>::infinity(); // open orbits: none
};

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

double energyOf(const State& s) { return 0.5 * (s[2] * s[2] + s[3] * s[3]) - 1.0 / std::hypot(s[0], s[1]); }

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

State coast(const State& s, double dt)
{
    const OrbitState to = keplerPropagate(1.0, {Eigen::Vector3d(s[0], s[1], 0.0), Eigen::Vector3d(s[2], s[3], 0.0)}, dt);
    return {to.position.x(), to.position.y(), to.velocity.x(), to.velocity.y(), s[4]};
}

// A burn's control in scaled units.
struct Control {
    double ignitionOffset = 0.0;
    double burnTime = 0.0;
    std::vector<double> pitch;
    double pitchTimeScale = 1.0;
};

// r' = v, v' = -r/|r|^3 + (a0/m) u, m' = -a0/c (scaled, mu = 1), u at `pitch` above the local
// horizontal (prograde), or along v for tangent steering.
struct BurnRhs {
    double a0 = 0.0;
    double c = 1.0;
    const Control* control = nullptr; // null: tangent
    double ignition = 0.0;

    double pitchAt(double t) const
    {
        const double s = 2.0 * (t - ignition) / control->pitchTimeScale - 1.0;
        double p = 0.0;
        for (auto it = control->pitch.rbegin(); it != control->pitch.rend(); ++it)
            p = p * s + *it;
        return p;
    }

    void operator()(const State& x, State& dxdt, double t) const
    {
        const double r2 = x[0] * x[0] + x[1] * x[1];
        const double r = std::sqrt(r2);
        const double g = -1.0 / (r2 * r);
        double ux = 0.0;
        double uy = 0.0;
        if (control) {
            const double theta = pitchAt(t);
            const double cs = std::cos(theta);
            const double sn = std::sin(theta);
            const double rx = x[0] / r;
            const double ry = x[1] / r;
            ux = cs * -ry + sn * rx;
            uy = cs * rx + sn * ry;
        } else {
            const double v = std::hypot(x[2], x[3]);
            ux = x[2] / v;
            uy = x[3] / v;
        }
        const double acc = a0 / x[4];
        dxdt[0] = x[2];
        dxdt[1] = x[3];
        dxdt[2] = g * x[0] + acc * ux;
        dxdt[3] = g * x[1] + acc * uy;
        dxdt[4] = -a0 / c;
    }
};

struct Context {
    double a0 = 0.0;          // scaled F/m0
    double c = 1.0;           // scaled exhaust velocity
    double targetEnergy = 0.0;
    double floorRadius = 0.0; // scaled
    double stepsPerUnit = 8.0;
    double phase = 0.0;
    long budget = 0;
    long evaluations = 0;     // right-hand side
    long shots = 0;           // trajectories
    // designedTrajectory: every step of the burns and sampled coasts, (t, state, thrusting).
    std::vector<std::tuple<double, State, bool>>* path = nullptr;
    int coastSamples = 0;
};

struct BurnTrace {
    double ignition = 0.0;
    double perigeePassage = 0.0; // of the coast before (burns 2..N)
    double endTime = 0.0;
    State start{};
    State end{};
    double minPerigee = 0.0;
    std::vector<std::pair<double, double>> flightPath; // (t since ignition, angle) at each step
};

struct Shot {
    bool ok = false;
    std::string reason;
    double loss = 0.0;          // scaled
    double finalEnergy = 0.0;
    double totalTime = 0.0;
    std::vector<BurnTrace> burns;
    std::vector<double> energyMargins; // burns 1..N-1
    std::vector<double> floorMargins;  // every burn
    std::vector<double> coastTimes;    // burns 2..N
};

struct BurnEnd {
    bool ok = false;
    std::string reason;
};

// Integrates one burn with fixed RKF78 steps (a smooth map of the controls). A fixed
// duration takes n = ceil(max(L, T) steps/unit) equal steps; a burn to the target energy
// steps by L/n until the energy passes the target, then the last step's length is the root
// of E(step(dt)) = E_t (TOMS 748): smooth in the controls too.
BurnEnd integrateBurn(Context& ctx, const BurnRhs& rhs, BurnTrace& trace, double duration, bool toTarget, bool recordPath)
{
    odeint::runge_kutta_fehlberg78<State> stepper;
    const auto system = detail::counted(rhs, ctx.evaluations);
    const double scale = rhs.control ? rhs.control->pitchTimeScale : duration;
    State x = trace.start;
    double t = trace.ignition;
    // The lowest osculating perigee over the step points after ignition (the perigee at
    // ignition is the previous burn's, or R on the circle, constrained already).
    trace.minPerigee = std::numeric_limits<double>::infinity();
    auto record = [&](double time, const State& s) {
        trace.minPerigee = std::min(trace.minPerigee, osculate(s).perigee);
        if (recordPath)
            trace.flightPath.emplace_back(time - trace.ignition, flightPathAngle(s));
        if (ctx.path)
            ctx.path->emplace_back(time, s, true);
    };
    if (recordPath)
        trace.flightPath.emplace_back(0.0, flightPathAngle(x));
    if (ctx.path)
        ctx.path->emplace_back(t, x, true);
    auto charge = [&] {
        if (ctx.evaluations > ctx.budget)
            throw BudgetExceeded{};
    };
    // The thrust acceleration grows as 1/m, so the grid is uniform in ln m (each step spends
    // the same fraction of the mass; nearly uniform in time for small mass ratios), with at
    // least stepsPerUnit steps per unit of time and 8 per unit of ln(m_s/m_e).
    const double massRate = ctx.a0 / ctx.c;
    const double ms = x[4];
    if (!toTarget) {
        const double me = ms - massRate * duration;
        const double logRatio = std::log(ms / me);
        const long n = std::max({4L, static_cast<long>(std::ceil(std::max(scale, duration) * ctx.stepsPerUnit)),
                                 static_cast<long>(std::ceil(8.0 * logRatio))});
        double previous = t;
        for (long i = 1; i <= n; ++i) {
            charge();
            const double next = i == n ? trace.ignition + duration
                                       : trace.ignition - std::expm1(-logRatio * static_cast<double>(i) / static_cast<double>(n)) * ms / massRate;
            stepper.do_step(system, x, previous, next - previous);
            previous = next;
            record(next, x);
        }
        trace.end = x;
        trace.endTime = previous;
        return {true, {}};
    }
    const long n = std::max(4L, static_cast<long>(std::ceil(scale * ctx.stepsPerUnit)));
    const double uniform = scale / static_cast<double>(n);
    // The mass would reach zero at m_s c/a0; stop at 99.9 % of that.
    const double burnout = trace.ignition + 0.999 * x[4] * ctx.c / ctx.a0;
    double gap = energyOf(x) - ctx.targetEnergy;
    if (gap >= 0.0)
        return {false, "the orbit is already at the target energy"};
    while (true) {
        charge();
        // At most an eighth of the current mass time m c/a0 per step.
        const double step = std::min({uniform, 0.125 * x[4] / massRate, burnout - t});
        if (!(step > 0.0))
            return {false, "the target energy was not reached before the propellant ran out"};
        State next = x;
        stepper.do_step(system, next, t, step);
        const double nextGap = energyOf(next) - ctx.targetEnergy;
        if (nextGap >= 0.0) {
            auto f = [&](double dt) {
                charge();
                State probe = x;
                stepper.do_step(system, probe, t, dt);
                return energyOf(probe) - ctx.targetEnergy;
            };
            std::uintmax_t iterations = 60;
            const auto root = boost::math::tools::toms748_solve(f, 0.0, step, gap, nextGap,
                                                                boost::math::tools::eps_tolerance<double>(52), iterations);
            const double dt = 0.5 * (root.first + root.second);
            stepper.do_step(system, x, t, dt);
            t += dt;
            record(t, x);
            trace.end = x;
            trace.endTime = t;
            return {true, {}};
        }
        x = next;
        t += step;
        record(t, x);
        gap = nextGap;
    }
}

// The whole trajectory of `controls` (tangent steering when `tangent`). Burns 2..N start
// ignitionOffset after the perigee passage of the coast before them.
// With `base`, burns before `fromBurn` are taken from it (their controls must be the same):
// a finite-difference probe of burn k's variables only integrates burns k..N.
Shot shoot(Context& ctx, const std::vector<Control>& controls, bool tangent, bool recordPaths = false,
           const Shot* base = nullptr, std::size_t fromBurn = 0)
{
    ++ctx.shots;
    Shot shot;
    const std::size_t count = controls.size();
    State x{std::cos(ctx.phase), std::sin(ctx.phase), -std::sin(ctx.phase), std::cos(ctx.phase), 1.0};
    double t = 0.0;
    if (!base)
        fromBurn = 0;
    if (fromBurn > 0) {
        shot.burns.assign(base->burns.begin(), base->burns.begin() + static_cast<std::ptrdiff_t>(fromBurn));
        shot.floorMargins.assign(base->floorMargins.begin(), base->floorMargins.begin() + static_cast<std::ptrdiff_t>(fromBurn));
        shot.energyMargins.assign(base->energyMargins.begin(), base->energyMargins.begin() + static_cast<std::ptrdiff_t>(fromBurn));
        shot.coastTimes.assign(base->coastTimes.begin(), base->coastTimes.begin() + static_cast<std::ptrdiff_t>(fromBurn - 1));
        x = shot.burns.back().end;
        t = shot.burns.back().endTime;
    }
    for (std::size_t k = fromBurn; k < count; ++k) {
        const Control& control = controls[k];
        const bool last = k + 1 == count;
        BurnTrace trace;
        if (k == 0) {
            trace.ignition = 0.0;
            trace.start = x;
        } else {
            if (!(energyOf(x) < 0.0)) {
                shot.reason = "the orbit escaped after burn " + std::to_string(k);
                return shot;
            }
            trace.perigeePassage = t + timeToNextPerigee(x);
            trace.ignition = trace.perigeePassage + control.ignitionOffset;
            shot.coastTimes.push_back(trace.ignition - t);
            if (ctx.path)
                for (int i = 0; i < ctx.coastSamples; ++i) {
                    const double dt = (trace.ignition - t) * i / ctx.coastSamples;
                    ctx.path->emplace_back(t + dt, coast(x, dt), false);
                }
            // A negative coast is integrated backward by Kepler: the trajectory stays defined
            // (and smooth) while the constraint coastTime >= 0 pulls it back.
            trace.start = coast(x, trace.ignition - t);
        }
        if (!last && !(control.burnTime > 0.0 && control.burnTime * ctx.a0 / (trace.start[4] * ctx.c) < 0.999)) {
            shot.reason = "burn " + std::to_string(k + 1) + " would spend the whole mass";
            return shot;
        }
        const BurnRhs rhs{ctx.a0, ctx.c, tangent ? nullptr : &control, trace.ignition};
        const BurnEnd end = integrateBurn(ctx, rhs, trace, control.burnTime, last, recordPaths);
        if (!end.ok) {
            shot.reason = "burn " + std::to_string(k + 1) + ": " + end.reason;
            return shot;
        }
        shot.floorMargins.push_back(ctx.floorRadius - trace.minPerigee);
        if (!last)
            shot.energyMargins.push_back(energyOf(trace.end) - std::min(ctx.targetEnergy, 0.0));
        x = trace.end;
        t = trace.endTime;
        shot.burns.push_back(std::move(trace));
    }
    shot.finalEnergy = energyOf(x);
    shot.totalTime = t;
    // c ln(m0/mf) - Delta-V_I, Delta-V_I = sqrt(2 + C3) - 1 in units of V0.
    shot.loss = -ctx.c * std::log(x[4]) - (std::sqrt(2.0 + 2.0 * ctx.targetEnergy) - 1.0);
    shot.ok = std::isfinite(shot.loss);
    if (!shot.ok)
        shot.reason = "the integration produced a non-finite state";
    return shot;
}

// Centroid-at-perigee placement of every burn (the tangent baseline's and Singleton's timing):
// the ignition offset is minus the centroid offset of the burn's duration. The last
// burn's duration comes from the target-energy event, so its placement is iterated.
Shot placeAtPerigee(Context& ctx, std::vector<Control>& controls, bool tangent, bool recordPaths)
{
    Shot shot;
    // Masses before each burn follow from the fixed durations: m_k = m_{k-1} - (a0/c) T_k.
    double mass = 1.0;
    for (std::size_t k = 0; k < controls.size(); ++k) {
        Control& control = controls[k];
        if (k > 0)
            control.ignitionOffset = -thrustCentroidOffset(control.burnTime, ctx.a0 / mass, ctx.c);
        if (k + 1 < controls.size())
            mass -= ctx.a0 / ctx.c * control.burnTime;
    }
    for (int iteration = 0; iteration < 20; ++iteration) {
        shot = shoot(ctx, controls, tangent, recordPaths);
        if (!shot.ok || controls.size() == 1)
            return shot;
        Control& last = controls.back();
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

// Least-squares polynomial in s = 2 t/L - 1 through the samples (t, angle).
std::vector<double> fitPitch(const std::vector<std::pair<double, double>>& samples, double scale, int order)
{
    const int rows = static_cast<int>(samples.size());
    Eigen::MatrixXd a(rows, order + 1);
    Eigen::VectorXd b(rows);
    for (int i = 0; i < rows; ++i) {
        const double s = 2.0 * samples[static_cast<std::size_t>(i)].first / scale - 1.0;
        double p = 1.0;
        for (int j = 0; j <= order; ++j, p *= s)
            a(i, j) = p;
        b(i) = samples[static_cast<std::size_t>(i)].second;
    }
    const Eigen::VectorXd coefficients = a.colPivHouseholderQr().solve(b);
    return {coefficients.data(), coefficients.data() + coefficients.size()};
}

// The decision vector: per burn [ignitionOffset (k > 1)] [burnTime (k < N)] pitch[0..order].
struct Layout {
    int burns = 0;
    int order = 0;
    std::vector<double> pitchScales;

    int size() const { return burns * (order + 1) + 2 * (burns - 1); }

    // The burn whose control variable j is.
    std::size_t burnOf(int j) const
    {
        int first = 0;
        for (int k = 0; k < burns; ++k) {
            const int width = (k > 0 ? 1 : 0) + (k + 1 < burns ? 1 : 0) + order + 1;
            if (j < first + width)
                return static_cast<std::size_t>(k);
            first += width;
        }
        return static_cast<std::size_t>(burns - 1);
    }

    std::vector<double> pack(const std::vector<Control>& controls) const
    {
        std::vector<double> x;
        for (int k = 0; k < burns; ++k) {
            const Control& c = controls[static_cast<std::size_t>(k)];
            if (k > 0)
                x.push_back(c.ignitionOffset);
            if (k + 1 < burns)
                x.push_back(c.burnTime);
            for (int j = 0; j <= order; ++j)
                x.push_back(j < static_cast<int>(c.pitch.size()) ? c.pitch[static_cast<std::size_t>(j)] : 0.0);
        }
        return x;
    }

    std::vector<Control> unpack(const double* x) const
    {
        std::vector<Control> controls(static_cast<std::size_t>(burns));
        int i = 0;
        for (int k = 0; k < burns; ++k) {
            Control& c = controls[static_cast<std::size_t>(k)];
            if (k > 0)
                c.ignitionOffset = x[i++];
            if (k + 1 < burns)
                c.burnTime = x[i++];
            c.pitch.assign(x + i, x + i + order + 1);
            i += order + 1;
            c.pitchTimeScale = pitchScales[static_cast<std::size_t>(k)];
        }
        return controls;
    }
};

// The NLP: objective loss/lossScale, inequalities (<= 0) energy margins, floor margins and
// minus the coast times, optionally the total-time equality. Forward-difference gradients;
// the values at the last point are cached because SLSQP asks for f and the constraints apart.
struct Nlp {
    Context* ctx = nullptr;
    Layout layout;
    double lossScale = 1.0;
    std::optional<double> requiredTime; // scaled
    int inequalityCount = 0;

    std::vector<double> cachedX;
    Shot cachedShot;
    bool cachedHasGradient = false;
    double f = 0.0;
    std::vector<double> gradient;
    std::vector<double> inequalities;
    std::vector<double> inequalityJacobian; // row-major m x n
    double equality = 0.0;
    std::vector<double> equalityGradient;
    int iterations = 0;

    // Best feasible point seen.
    std::vector<double> bestX;
    double bestF = std::numeric_limits<double>::infinity();

    void values(const Shot& shot, double& objective, std::vector<double>& g, double& h) const
    {
        g.assign(static_cast<std::size_t>(inequalityCount), 1.0);
        h = 1.0;
        if (!shot.ok) {
            objective = 10.0;
            return;
        }
        objective = shot.loss / lossScale;
        std::size_t i = 0;
        for (double m : shot.energyMargins)
            g[i++] = (m + kBoundMargin) * 1e2;
        for (double m : shot.floorMargins)
            g[i++] = m * 1e2;
        for (double coastTime : shot.coastTimes)
            g[i++] = -coastTime;
        h = requiredTime ? shot.totalTime - *requiredTime : 0.0;
    }

    void evaluate(const double* x, bool needGradient)
    {
        const int n = layout.size();
        const bool same = !cachedX.empty() && std::equal(cachedX.begin(), cachedX.end(), x);
        if (same && (cachedHasGradient || !needGradient))
            return;
        if (!same) {
            cachedX.assign(x, x + n);
            cachedHasGradient = false;
            cachedShot = shoot(*ctx, layout.unpack(x), false);
            const Shot& shot = cachedShot;
            values(shot, f, inequalities, equality);
            const bool feasible = shot.ok && std::all_of(inequalities.begin(), inequalities.end(), [](double g) { return g <= 1e-9; }) &&
                                  (!requiredTime || std::abs(equality) <= 1e-7);
            if (feasible && f < bestF) {
                bestF = f;
                bestX = cachedX;
            }
        }
        if (!needGradient)
            return;
        ++iterations;
        const auto m = static_cast<std::size_t>(inequalityCount);
        gradient.assign(static_cast<std::size_t>(n), 0.0);
        inequalityJacobian.assign(m * static_cast<std::size_t>(n), 0.0);
        equalityGradient.assign(static_cast<std::size_t>(n), 0.0);
        std::vector<double> probe(cachedX);
        std::vector<double> g;
        double fp = 0.0;
        double hp = 0.0;
        for (int j = 0; j < n; ++j) {
            const auto uj = static_cast<std::size_t>(j);
            const double step = 1e-7 * std::max(1.0, std::abs(cachedX[uj]));
            probe[uj] = cachedX[uj] + step;
            const Shot* base = cachedShot.ok ? &cachedShot : nullptr;
            const std::size_t from = layout.burnOf(j);
            Shot shot = shoot(*ctx, layout.unpack(probe.data()), false, false, base, from);
            double used = step;
            if (!shot.ok) {
                probe[uj] = cachedX[uj] - step;
                shot = shoot(*ctx, layout.unpack(probe.data()), false, false, base, from);
                used = -step;
            }
            probe[uj] = cachedX[uj];
            if (!shot.ok)
                continue;
            values(shot, fp, g, hp);
            gradient[uj] = (fp - f) / used;
            for (std::size_t i = 0; i < m; ++i)
                inequalityJacobian[i * static_cast<std::size_t>(n) + uj] = (g[i] - inequalities[i]) / used;
            equalityGradient[uj] = (hp - equality) / used;
        }
        cachedHasGradient = true;
    }

    // NLopt's C++ wrapper turns an exception in a callback into a forced stop only for its
    // own types: the budget becomes nlopt::forced_stop.
    void evaluateOrStop(const double* x, bool needGradient)
    {
        try {
            evaluate(x, needGradient);
        } catch (const BudgetExceeded&) {
            throw nlopt::forced_stop();
        }
    }

    static double objective(unsigned n, const double* x, double* grad, void* data)
    {
        auto* self = static_cast<Nlp*>(data);
        self->evaluateOrStop(x, grad != nullptr);
        if (grad)
            std::copy(self->gradient.begin(), self->gradient.begin() + n, grad);
        return self->f;
    }

    static void inequalityConstraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data)
    {
        auto* self = static_cast<Nlp*>(data);
        self->evaluateOrStop(x, grad != nullptr);
        std::copy(self->inequalities.begin(), self->inequalities.begin() + m, result);
        if (grad)
            std::copy(self->inequalityJacobian.begin(), self->inequalityJacobian.begin() + m * n, grad);
    }

    static double equalityConstraint(unsigned n, const double* x, double* grad, void* data)
    {
        auto* self = static_cast<Nlp*>(data);
        self->evaluateOrStop(x, grad != nullptr);
        if (grad)
            std::copy(self->equalityGradient.begin(), self->equalityGradient.begin() + n, grad);
        return self->equality;
    }
};

void checkOptions(const EscapeProblem& problem, double c3, int burns, const DesignOptions& options)
{
    problem.validate();
    requireAbove("c3", c3, minTargetC3(problem), maxTargetC3(problem), "m^2/s^2");
    requireInRange("burns", burns, 1, limits::maxBurns);
    if (!std::isfinite(problem.bodyRadius) || problem.bodyRadius < 0.0 || !(problem.bodyRadius < problem.parkingRadius))
        throw Error("bodyRadius = " + std::to_string(problem.bodyRadius) +
                    " m is out of range: it must be >= 0 and below the parking radius " +
                    std::to_string(problem.parkingRadius) + " m");
    if (options.perigeeFloorAltitude)
        requireInRange("perigeeFloorAltitude (--perigee-floor)", *options.perigeeFloorAltitude, 0.0,
                       problem.parkingRadius - problem.bodyRadius, "m");
    if (options.totalTime)
        requireAbove("totalTime (--total-time)", *options.totalTime, 0.0, 1.0e9, "s");
    requireInRange("steeringOrder", options.steeringOrder, 0, limits::maxSteeringOrder);
    requireInRange("stepsPerUnit", options.stepsPerUnit, limits::minStepsPerUnit, limits::maxStepsPerUnit);
    requireInRange("optimizerTolerance", options.optimizerTolerance, 1e-14, 1e-2);
    requireInRange("maxIterations", options.maxIterations, 1, 100000);
    requireInRange("maxFunctionEvaluations (--max-evaluations)", static_cast<double>(options.maxFunctionEvaluations),
                   limits::minDesignEvaluations, limits::maxDesignEvaluations);
    requireInRange("samplesPerBurn", options.samplesPerBurn, 2, 10000);
    requireInRange("parkingPhase", options.parkingPhase, -2.0 * pi, 2.0 * pi, "rad");
}

struct Scales {
    double length = 1.0;
    double time = 1.0;
    double speed = 1.0;
};

Scales scalesOf(const EscapeProblem& problem)
{
    Scales s;
    s.length = problem.parkingRadius;
    s.time = std::sqrt(s.length * s.length * s.length / problem.gravitationalParameter);
    s.speed = s.length / s.time;
    return s;
}

double defaultFloorAltitude(const EscapeProblem& problem, const DesignOptions& options)
{
    return options.perigeeFloorAltitude.value_or(std::min(100.0 * constants::kilometre, 0.5 * (problem.parkingRadius - problem.bodyRadius)));
}

Context contextOf(const EscapeProblem& problem, double c3, const DesignOptions& options)
{
    const Scales sc = scalesOf(problem);
    Context ctx;
    ctx.a0 = problem.initialAcceleration() * sc.time / sc.speed;
    ctx.c = problem.exhaustVelocity() / sc.speed;
    ctx.targetEnergy = 0.5 * c3 / (sc.speed * sc.speed);
    ctx.floorRadius = (problem.bodyRadius + defaultFloorAltitude(problem, options)) / sc.length;
    ctx.stepsPerUnit = options.stepsPerUnit;
    ctx.phase = options.parkingPhase;
    ctx.budget = options.maxFunctionEvaluations;
    return ctx;
}

std::vector<Control> scaledControls(const std::vector<BurnControl>& controls, const Scales& sc)
{
    std::vector<Control> out;
    for (const BurnControl& b : controls)
        out.push_back({b.ignitionOffset / sc.time, b.burnTime / sc.time, b.pitch, b.pitchTimeScale / sc.time});
    return out;
}

// The impulsive cost-to-go of an orbit (energy E, perigee r_p): the perigee impulse to the
// target energy, sqrt(2(E_t + 1/r_p)) - sqrt(2(E + 1/r_p)), scaled (see verifySchedule).
double costToGo(double targetEnergy, double energy, double perigee)
{
    return std::sqrt(2.0 * (targetEnergy + 1.0 / perigee)) - std::sqrt(std::max(0.0, 2.0 * (energy + 1.0 / perigee)));
}

std::string formatNumber(double value, int precision = 4)
{
    std::ostringstream os;
    os.precision(precision);
    os << value;
    return os.str();
}

// The KKT residual at x: least-squares multipliers of the active constraints (and bounds),
// then max_j |grad f + sum lambda grad g|_j relative to f (every variable is O(1) scaled).
double kktResidual(Nlp& nlp, const std::vector<double>& x, const std::vector<double>& lower, const std::vector<double>& upper)
{
    nlp.evaluate(x.data(), true);
    const int n = nlp.layout.size();
    std::vector<Eigen::VectorXd> active;
    for (int i = 0; i < nlp.inequalityCount; ++i)
        if (nlp.inequalities[static_cast<std::size_t>(i)] > -1e-7)
            active.emplace_back(Eigen::Map<const Eigen::VectorXd>(&nlp.inequalityJacobian[static_cast<std::size_t>(i * n)], n));
    if (nlp.requiredTime)
        active.emplace_back(Eigen::Map<const Eigen::VectorXd>(nlp.equalityGradient.data(), n));
    for (int j = 0; j < n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        if (x[uj] <= lower[uj] + 1e-12 || x[uj] >= upper[uj] - 1e-12)
            active.push_back(Eigen::VectorXd::Unit(n, j));
    }
    const Eigen::Map<const Eigen::VectorXd> g(nlp.gradient.data(), n);
    Eigen::VectorXd r = g;
    if (!active.empty()) {
        Eigen::MatrixXd a(n, static_cast<Eigen::Index>(active.size()));
        for (std::size_t i = 0; i < active.size(); ++i)
            a.col(static_cast<Eigen::Index>(i)) = active[i];
        const Eigen::VectorXd lambda = a.colPivHouseholderQr().solve(-g);
        r = g + a * lambda;
    }
    return r.cwiseAbs().maxCoeff();
}

} // namespace

DesignEvaluation evaluateDesign(const EscapeProblem& problem, double c3, const std::vector<BurnControl>& controls,
                                const DesignOptions& options)
{
    checkOptions(problem, c3, static_cast<int>(controls.size()), options);
    const Scales sc = scalesOf(problem);
    Context ctx = contextOf(problem, c3, options);
    DesignEvaluation out;
    Shot shot;
    try {
        shot = shoot(ctx, scaledControls(controls, sc), false);
    } catch (const BudgetExceeded&) {
        out.reason = "the integration used its budget of " + std::to_string(options.maxFunctionEvaluations) +
                     " right-hand-side evaluations";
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
    requireInRange("coastSamples", coastSamples, 2, 100000);
    const Scales sc = scalesOf(problem);
    Context ctx = contextOf(problem, design.c3, options);
    std::vector<std::tuple<double, State, bool>> path;
    ctx.path = &path;
    ctx.coastSamples = coastSamples;
    std::vector<BurnControl> controls;
    for (const DesignedBurn& b : design.burns)
        controls.push_back(b.control);
    Shot shot;
    try {
        shot = shoot(ctx, scaledControls(controls, sc), false);
    } catch (const BudgetExceeded&) {
        return {};
    }
    if (!shot.ok)
        return {};
    // After the last burn: the final orbit, one period when bound, else until r passes the
    // reach (3 R, or 1.05 times the largest apogee, as the orbit view frames the coasts).
    State x = shot.burns.back().end;
    const double t0 = shot.burns.back().endTime;
    const Osculating2 after = osculate(x);
    double reach = 3.0;
    for (const BurnTrace& b : shot.burns)
        if (const Osculating2 o = osculate(b.end); std::isfinite(o.apogee))
            reach = std::max(reach, 1.05 * o.apogee);
    if (after.energy < 0.0) {
        const double period = 2.0 * pi * std::pow(-0.5 / after.energy, 1.5);
        for (int i = 1; i <= 4 * coastSamples; ++i)
            path.emplace_back(t0 + period * i / (4 * coastSamples), coast(x, period * i / (4 * coastSamples)), false);
    } else {
        // keplerPropagate is elliptic only: the open leg is integrated thrust-free (RKF78,
        // a parking-orbit period per coastSamples steps, four substeps each; a plot's accuracy).
        odeint::runge_kutta_fehlberg78<State> stepper;
        const BurnRhs thrustFree{0.0, ctx.c, nullptr, t0};
        const auto freeFlight = detail::counted(thrustFree, ctx.evaluations);
        const double step = 2.0 * pi / coastSamples;
        State s = x;
        double t = t0;
        for (int i = 1; i <= 100 * coastSamples; ++i) {
            for (int j = 0; j < 4; ++j, t += 0.25 * step)
                stepper.do_step(freeFlight, s, t, 0.25 * step);
            path.emplace_back(t, s, false);
            if (std::hypot(s[0], s[1]) > reach)
                break;
        }
    }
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

DesignResult designDeparture(const EscapeProblem& problem, double c3, int burns, const DesignOptions& options)
{
    checkOptions(problem, c3, burns, options);
    const Scales sc = scalesOf(problem);
    Context ctx = contextOf(problem, c3, options);
    DesignResult result;
    result.burnCount = burns;
    result.c3 = c3;
    result.totalImpulse = std::sqrt(2.0 * problem.circularSpeed() * problem.circularSpeed() + c3) - problem.circularSpeed();
    result.perigeeFloorAltitude = defaultFloorAltitude(problem, options);
    auto finish = [&](Status status, Reason reason) {
        result.status = status;
        result.reason = std::move(reason);
        result.functionEvaluations = ctx.evaluations;
        result.evaluations = ctx.shots;
        return result;
    };
    if (burns > limits::maxDesignBurns)
        return finish(Status::OutOfRange, "N = " + std::to_string(burns) + " burns is out of range: design optimises N = 1 to " +
                                              std::to_string(limits::maxDesignBurns) + " (docs/design.md says why)");
    // Burns 1..N-1 must end on orbits with E <= min(E_t, 0) - 0.001 mu/R. A bound orbit of
    // energy E has a = -mu/(2E) and its perigee a(1 - e) <= a, so when even the largest such a
    // lies under the floor, every intermediate orbit breaks it: no N-burn design exists (a target
    // this close above the parking orbit's energy is reached in one burn).
    if (burns > 1) {
        const double cap = std::min(ctx.targetEnergy, 0.0) - kBoundMargin;
        if (cap < 0.0 && -0.5 / cap < ctx.floorRadius) {
            const double largest = -0.5 / cap * sc.length;
            return finish(Status::Infeasible,
                          "the perigee floor at " + Reason(significant(result.perigeeFloorAltitude, Quantity::Distance, 6)) +
                              " altitude cannot hold in " + std::to_string(burns) + " burns: burns 1 to " +
                              std::to_string(burns - 1) + " must end at least 0.001 mu/R below the target energy, on orbits of " +
                              "semi-major axis at most " + significant(largest, Quantity::Distance, 7) + ", whose perigee (at most a) lies " +
                              significant(problem.bodyRadius + result.perigeeFloorAltitude - largest, Quantity::Distance, 4) +
                              " below the floor; use N = 1 or a lower floor");
        }
    }
    const double impulse = result.totalImpulse / sc.speed;
    // The rocket equation's time for Delta-V_I: no N-burn departure burns for less (every
    // finite-burn loss is >= 0), so a shorter required time is infeasible.
    const double rocketTime = ctx.c / ctx.a0 * -std::expm1(-impulse / ctx.c);
    if (options.totalTime && *options.totalTime / sc.time < rocketTime)
        return finish(Status::Infeasible, "a total time of " + formatNumber(*options.totalTime / 3600.0) +
                                              " h is shorter than the " + formatNumber(rocketTime * sc.time / 3600.0) +
                                              " h the engine needs to deliver Delta-V_I at all");
    const int order = options.steeringOrder;
    try {
        // ---- Warm start 1: the tangent baseline (burns 1..N-1 of T/N each, centroids at perigee).
        std::vector<Control> tangent(static_cast<std::size_t>(burns));
        for (int k = 0; k < burns; ++k)
            tangent[static_cast<std::size_t>(k)].burnTime = rocketTime / burns;
        Shot tangentShot = placeAtPerigee(ctx, tangent, true, true);
        result.start = "tangent";
        if (tangentShot.ok) {
            result.tangentLoss = tangentShot.loss * sc.speed;
            result.tangentRespectsFloor =
                std::all_of(tangentShot.floorMargins.begin(), tangentShot.floorMargins.end(), [](double m) { return m <= 0.0; });
        } else {
            // Far above escape, (N-1)/N of Delta-V_I already escapes: the baseline does not
            // exist (null). Start instead from tangent burns whose cumulative impulses
            // x_k = (k/N) min(Delta-V_I, 0.9 (sqrt 2 - 1) V0) keep burns 1..N-1 bound; the
            // rocket equation gives their times, (c/a0)(e^(-x_{k-1}/c) - e^(-x_k/c)).
            const double reach = std::min(impulse, 0.9 * (std::sqrt(2.0) - 1.0));
            for (int k = 0; k < burns; ++k)
                tangent[static_cast<std::size_t>(k)].burnTime =
                    ctx.c / ctx.a0 * (std::exp(-reach * k / burns / ctx.c) - std::exp(-reach * (k + 1) / burns / ctx.c));
            const std::string baselineReason = tangentShot.reason;
            tangentShot = placeAtPerigee(ctx, tangent, true, true);
            if (!tangentShot.ok)
                return finish(Status::Infeasible, "no tangent-steered start reaches the target: " + baselineReason +
                                                      (baselineReason == tangentShot.reason ? "" : "; " + tangentShot.reason));
            result.start = "tangent-bound";
        }
        std::vector<Control> start = tangent;
        std::vector<double> scales;
        for (std::size_t k = 0; k < start.size(); ++k) {
            const BurnTrace& b = tangentShot.burns[k];
            start[k].pitchTimeScale = b.endTime - b.ignition;
            start[k].pitch = fitPitch(b.flightPath, start[k].pitchTimeScale, order);
            scales.push_back(start[k].pitchTimeScale);
        }
        Shot startShot = shoot(ctx, start, false);

        // ---- Warm start 2: Singleton's time-open schedule with the primer law, where it holds.
        if (options.computeBaselines) {
            const Target target = Target::fromC3(c3);
            const ScheduleResult singleton = solveForTarget(problem, target, burns, 0.0);
            if (singleton.status == Status::Ok && singleton.schedule && singleton.schedule->shortBurnOk) {
                result.robbinsLoss = singleton.schedule->gravityLoss;
                const VerificationResult verified = verifySchedule(problem, *singleton.schedule);
                if (verified.ok())
                    result.verifyLoss = verified.integratedLoss;
                std::vector<Control> primer(static_cast<std::size_t>(burns));
                const double lamdot = primerRate(problem, target) * sc.time;
                for (int k = 0; k < burns; ++k) {
                    const Burn& b = singleton.schedule->burns[static_cast<std::size_t>(k)];
                    Control& c = primer[static_cast<std::size_t>(k)];
                    c.burnTime = b.burnTime / sc.time;
                    c.pitchTimeScale = c.burnTime;
                    // The primer turns from the perigee horizontal toward the centre at |lambda-dot|
                    // (2.3-5, 2.3-7) while the local horizontal turns at V/R: pitch =
                    // (V/R - |lambda-dot|)(t - t_c), V the mid-burn perigee speed.
                    const double speed = 1.0 + (b.impulseBefore + 0.5 * b.impulse) / sc.speed;
                    const double centroid = thrustCentroidOffset(c.burnTime, ctx.a0 / b.startMassFraction, ctx.c);
                    const double rate = speed - lamdot;
                    const double half = 0.5 * c.burnTime;
                    c.pitch.assign(static_cast<std::size_t>(order + 1), 0.0);
                    c.pitch[0] = rate * (half - centroid);
                    if (order >= 1)
                        c.pitch[1] = rate * half;
                }
                const Shot primerShot = placeAtPerigee(ctx, primer, false, false);
                if (primerShot.ok && (!startShot.ok || primerShot.loss < startShot.loss)) {
                    for (int k = 0; k < burns; ++k)
                        primer[static_cast<std::size_t>(k)].pitchTimeScale = primer[static_cast<std::size_t>(k)].burnTime;
                    start = primer;
                    startShot = shoot(ctx, start, false);
                    scales.clear();
                    for (const Control& c : start)
                        scales.push_back(c.pitchTimeScale);
                    result.start = "singleton";
                }
            }
        }
        if (!startShot.ok)
            return finish(Status::Infeasible, "no start point reaches the target: " + startShot.reason);

        // ---- The NLP.
        Nlp nlp;
        nlp.ctx = &ctx;
        nlp.layout = {burns, order, scales};
        nlp.lossScale = std::max(std::abs(startShot.loss), 1e-14);
        if (options.totalTime)
            nlp.requiredTime = *options.totalTime / sc.time;
        nlp.inequalityCount = 2 * (burns - 1) + burns;
        const int n = nlp.layout.size();
        std::vector<double> x = nlp.layout.pack(start);
        std::vector<double> lower(static_cast<std::size_t>(n));
        std::vector<double> upper(static_cast<std::size_t>(n));
        {
            int i = 0;
            const double burnout = 0.999 * ctx.c / ctx.a0;
            for (int k = 0; k < burns; ++k) {
                const double span = std::max(pi, 2.0 * scales[static_cast<std::size_t>(k)]);
                if (k > 0) {
                    lower[static_cast<std::size_t>(i)] = -span;
                    upper[static_cast<std::size_t>(i++)] = span;
                }
                if (k + 1 < burns) {
                    lower[static_cast<std::size_t>(i)] = 1e-6 * scales[static_cast<std::size_t>(k)];
                    upper[static_cast<std::size_t>(i++)] = burnout;
                }
                for (int j = 0; j <= order; ++j) {
                    lower[static_cast<std::size_t>(i)] = -pi;
                    upper[static_cast<std::size_t>(i++)] = pi;
                }
            }
            for (int j = 0; j < n; ++j) {
                const auto uj = static_cast<std::size_t>(j);
                x[uj] = std::clamp(x[uj], lower[uj], upper[uj]);
            }
        }
        nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
        opt.set_lower_bounds(lower);
        opt.set_upper_bounds(upper);
        opt.set_min_objective(Nlp::objective, &nlp);
        if (nlp.inequalityCount > 0)
            opt.add_inequality_mconstraint(Nlp::inequalityConstraints, &nlp,
                                           std::vector<double>(static_cast<std::size_t>(nlp.inequalityCount), 1e-10));
        if (nlp.requiredTime)
            opt.add_equality_constraint(Nlp::equalityConstraint, &nlp, 1e-9);
        opt.set_ftol_rel(options.optimizerTolerance);
        opt.set_xtol_rel(options.optimizerTolerance * 1e-2);
        opt.set_maxeval(options.maxIterations);
        double fOpt = 0.0;
        nlopt::result code = nlopt::FAILURE;
        bool budget = false;
        std::string failure;
        // SLSQP's line search can stall on a kink (an active floor minimum, the bound margin);
        // a restart from the best feasible point rebuilds its quasi-Newton model. At most two.
        for (int run = 0; run < 3; ++run) {
            const double bestBefore = nlp.bestF;
            failure.clear();
            try {
                code = opt.optimize(x, fOpt);
            } catch (const nlopt::roundoff_limited&) {
                code = nlopt::ROUNDOFF_LIMITED;
            } catch (const nlopt::forced_stop&) {
                budget = true; // the only forced stop is the budget, rethrown through NLopt's wrapper
            } catch (const std::exception& e) {
                failure = e.what();
                code = nlopt::FAILURE;
            }
            const bool stalled = failure.size() > 0 || code == nlopt::ROUNDOFF_LIMITED || code == nlopt::MAXEVAL_REACHED;
            if (budget || !stalled || nlp.bestX.empty() || (run > 0 && !(nlp.bestF < bestBefore)))
                break;
            x = nlp.bestX;
        }
        result.iterations = nlp.iterations;
        if (nlp.bestX.empty())
            return finish(budget ? Status::NotConverged : Status::Infeasible,
                          budget ? "the design used its budget of " + std::to_string(options.maxFunctionEvaluations) +
                                       " right-hand-side evaluations (" + Reason(Setting::MaxEvaluations) + ") before any point met the constraints"
                                 : Reason("no point met the constraints (the perigee floor, bound intermediate orbits, "
                                   "non-negative coasts" + std::string(nlp.requiredTime ? ", the total time" : "") + ")"));
        x = nlp.bestX;

        // ---- The answer at the best feasible point.
        const std::vector<Control> controls = nlp.layout.unpack(x.data());
        const Shot best = shoot(ctx, controls, false);
        if (!budget)
            result.kktResidual = kktResidual(nlp, x, lower, upper);
        const double v0 = sc.speed;
        result.gravityLoss = best.loss * v0;
        result.propellantFraction = 1.0 - best.burns.back().end[4];
        result.totalTime = best.totalTime * sc.time;
        double perigeeBefore = 1.0;
        double energyBefore = -0.5;
        for (int k = 0; k < burns; ++k) {
            const BurnTrace& b = best.burns[static_cast<std::size_t>(k)];
            const Control& c = controls[static_cast<std::size_t>(k)];
            DesignedBurn d;
            d.index = k + 1;
            d.ignitionTime = b.ignition * sc.time;
            const double duration = b.endTime - b.ignition;
            d.burnTime = duration * sc.time;
            if (k > 0)
                d.centroidOffset = (c.ignitionOffset + thrustCentroidOffset(duration, ctx.a0 / b.start[4], ctx.c)) * sc.time;
            d.deliveredDv = ctx.c * std::log(b.start[4] / b.end[4]) * v0;
            const Osculating2 after = osculate(b.end);
            d.gravityLoss = d.deliveredDv - (costToGo(ctx.targetEnergy, energyBefore, perigeeBefore) -
                                             costToGo(ctx.targetEnergy, after.energy, after.perigee)) * v0;
            perigeeBefore = after.perigee;
            energyBefore = after.energy;
            d.perigeeRadius = after.perigee * sc.length;
            d.perigeeAltitude = d.perigeeRadius - problem.bodyRadius;
            // The last burn ends on the target energy: open (no apogee) unless C3 < 0.
            const bool closed = k + 1 < burns ? after.energy < 0.0 : ctx.targetEnergy < 0.0;
            if (closed && std::isfinite(after.apogee) && after.apogee > 0.0) {
                d.apogeeRadius = after.apogee * sc.length;
                d.apogeeAltitude = *d.apogeeRadius - problem.bodyRadius;
            }
            d.minPerigeeAltitude = b.minPerigee * sc.length - problem.bodyRadius;
            d.control = {c.ignitionOffset * sc.time, k + 1 < burns ? c.burnTime * sc.time : d.burnTime, c.pitch,
                         c.pitchTimeScale * sc.time};
            const BurnRhs rhs{ctx.a0, ctx.c, &c, 0.0};
            for (int i = 0; i < options.samplesPerBurn; ++i) {
                const double t = duration * i / (options.samplesPerBurn - 1);
                d.steering.push_back({t * sc.time, rhs.pitchAt(t)});
            }
            result.burns.push_back(std::move(d));
        }
        if (budget)
            return finish(Status::NotConverged, "the design used its budget of " +
                                                    std::to_string(options.maxFunctionEvaluations) +
                                                    " right-hand-side evaluations (" + Reason(Setting::MaxEvaluations) + "); the best point so far is attached");
        if (!failure.empty())
            return finish(Status::NotConverged, "the optimiser stopped: " + failure + "; the best point so far is attached");
        if (code == nlopt::MAXEVAL_REACHED)
            return finish(Status::NotConverged, "the optimiser used its " + std::to_string(options.maxIterations) +
                                                    " iterations; the best point so far is attached");
        // One polynomial per burn cannot follow a burn that spirals out over revolutions: there
        // tangent steering can beat the design, which is then no optimum (time-open only; a
        // required time may rightly cost more than the time-open baseline).
        if (!options.totalTime && result.tangentLoss && result.tangentRespectsFloor &&
            result.gravityLoss > *result.tangentLoss * (1.0 + 1e-9)) {
            double longest = 0.0;
            for (const DesignedBurn& b : result.burns)
                longest = std::max(longest, b.burnTime / sc.time / (2.0 * pi));
            return finish(Status::NotConverged,
                          "the degree-" + std::to_string(order) + " pitch programme loses " +
                              Reason(significant(result.gravityLoss, Quantity::Speed, 6)) + ", more than tangent steering's " +
                              significant(*result.tangentLoss, Quantity::Speed, 6) + ": the longest burn spans " + formatNumber(longest, 3) +
                              " parking-orbit revolutions, more than one polynomial steers well (raise " + Setting::SteeringOrder + " or N)");
        }
        return finish(Status::Ok, {});
    } catch (const BudgetExceeded&) {
        return finish(Status::NotConverged, "the design used its budget of " + std::to_string(options.maxFunctionEvaluations) +
                                                " right-hand-side evaluations (" + Reason(Setting::MaxEvaluations) + ") before its start point was found");
    }
}

} // namespace perigee
