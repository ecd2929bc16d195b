#include "perigee/copps/copps.h"

#include "perigee/base/error.h"
#include "perigee/base/target.h"

#include "perigee/flight/integrate.h"

#include <Eigen/Geometry>

#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace odeint = boost::numeric::odeint;

namespace perigee {

void CoppsInput::validate() const
{
    using namespace limits;
    for (int i = 0; i < 3; ++i) {
        requireInRange("velocity to be gained (V_g) component", velocityToBeGained[i], -maxFinite, maxFinite, Quantity::Speed);
        requireInRange("b vector component", bVector[i], -maxFinite, maxFinite, Quantity::Acceleration);
    }
    requireInRange("|V_g| (velocity to be gained)", velocityToBeGained.norm(), minCoppsSpeed, maxCoppsSpeed, Quantity::Speed);
    requireInRange("|b| (b vector)", bVector.norm(), minCoppsB, maxCoppsB, Quantity::Acceleration);
    requireInRange("tau (mass time constant)", massTimeConstant, minMassTimeConstant, maxMassTimeConstant, Quantity::Time);
    requireInRange("a_T (thrust acceleration)", thrustAcceleration, minThrustAcceleration, maxThrustAcceleration, Quantity::Acceleration);
}

namespace {

// The memo's scalars: K' (2) and K''^2 (3), constant along the burn since b = C* V_g with
// V_g fixed in direction.
struct Coefficients {
    double kPrime = 0.0;
    double kSecondSquared = 0.0;
};

Coefficients coefficients(const CoppsInput& in)
{
    const double vv = in.velocityToBeGained.squaredNorm();
    Coefficients c;
    c.kPrime = in.bVector.dot(in.velocityToBeGained) / vv;
    // b.b/V.V - K'^2 = |b x V_g|^2 / |V_g|^4, computed without the cancellation.
    c.kSecondSquared = in.bVector.cross(in.velocityToBeGained).squaredNorm() / (vv * vv);
    return c;
}

// Copps eq. (24) from scalars. With lambda_1 lambda_2 = -K''^2/2 (the product of the roots
// of 9) and omega = K''^2 rho / 2, rho = v_g/a_T, the argument of the log in (24) is
//   lambda_2 (lambda_1 + omega) / (lambda_1 (lambda_2 + omega)) = (1 - rho lambda_2)/(1 - rho lambda_1)
// (K''^2 cancels: no 0/0 at K'' = 0), so with D = lambda_1 - lambda_2 = sqrt((K'-1/tau)^2 + 2K''^2)
//   T = ln[(1 - rho lambda_2)/(1 - rho lambda_1)] / D = (rho/q) phi(rho D/q),  q = 1 - rho lambda_2,
// phi(z) = -ln(1-z)/z, phi(0) = 1. At K'' = 0 this is T = -ln(1 - s rho)/s, s = K' - 1/tau,
// the exact solution of v_g' = K' v_g - a_T0 e^{t/tau}; at s = 0 too, T = rho.
// A burn exists in the model when 1 - rho lambda_1 > 0 (z < 1); in (4) itself the thrust
// must also be able to cancel b across V_g: a_T >= K'' v_g.
CoppsEstimate estimateFromScalars(double speed, const Coefficients& k, double tau, double accel)
{
    CoppsEstimate e;
    e.kPrime = k.kPrime;
    e.kSecond = std::sqrt(k.kSecondSquared);
    const double s = k.kPrime - 1.0 / tau;
    const double d = std::sqrt(s * s + 2.0 * k.kSecondSquared);
    // Roots of (9) without cancellation: take the larger-magnitude one directly.
    if (s < 0.0) {
        e.lambda2 = 0.5 * (s - d);
        e.lambda1 = -0.5 * k.kSecondSquared / e.lambda2;
    } else {
        e.lambda1 = 0.5 * (s + d);
        e.lambda2 = e.lambda1 > 0.0 ? -0.5 * k.kSecondSquared / e.lambda1 : 0.0;
    }
    const double rho = speed / accel;
    e.omega = 0.5 * k.kSecondSquared * rho;
    if (speed == 0.0) {
        e.usable = true;
        return e;
    }
    if (k.kSecondSquared * speed * speed > accel * accel) {
        e.reason = "no burn exists: the thrust acceleration a_T is smaller than K'' v_g, the part of b across V_g "
                   "it must cancel (Copps eq. 4 has a negative square root)";
        return e;
    }
    const double q = 1.0 - rho * e.lambda2;
    const double z = rho * d / q;
    if (!(z < 1.0)) {
        e.reason = "no burn exists: b grows V_g faster than the thrust removes it (the log in Copps eq. 24 has a "
                   "non-positive argument)";
        return e;
    }
    const double phi = z > 0.0 ? -std::log1p(-z) / z : 1.0;
    e.burnTime = rho / q * phi;
    // The memo's a_T(t) = a_T0 e^{t/tau} (12, 15) integrated over the estimated burn: the
    // profile lengthens T but delivers the same delta-v to first order ("does not carry over").
    e.deltaV = accel * tau * std::expm1(e.burnTime / tau);
    e.usable = true;
    return e;
}

using SpeedState = std::array<double, 1>;

// Copps eq. (4) with a constant-thrust engine: v_g' = K' v_g - sqrt(a_T^2 - K''^2 v_g^2),
// a_T(t) = a_T0 / (1 - t/tau). A negative radicand (the steering law fails) is clamped here;
// the caller watches radicand() to flag it.
struct CoppsDynamics {
    Coefficients k;
    double tau = 0.0;
    double accel = 0.0;
    double radicand(const SpeedState& x, double t) const
    {
        const double a = accel / (1.0 - t / tau);
        return a * a - k.kSecondSquared * x[0] * x[0];
    }
    void operator()(const SpeedState& x, SpeedState& dxdt, double t) const
    {
        dxdt[0] = k.kPrime * x[0] - std::sqrt(std::max(0.0, radicand(x, t)));
    }
};

struct CoppsRun {
    CoppsIntegrated result;
    std::vector<std::pair<double, double>> samples; // (t, v_g)
};

// Integrates to v_g = 0; when sampleTimes is non-empty, records v_g at those instants (they
// must be increasing and within the burn).
CoppsRun runCopps(const CoppsInput& in, const std::vector<double>& sampleTimes)
{
    CoppsRun run;
    const Coefficients k = coefficients(in);
    const double speed0 = in.velocityToBeGained.norm();
    const double tau = in.massTimeConstant;
    bool infeasible = false;
    const CoppsDynamics dynamics{k, tau, in.thrustAcceleration};
    auto rhs = [&](const SpeedState& x, SpeedState& dxdt, double t) {
        if (dynamics.radicand(x, t) < 0.0)
            infeasible = true;
        dynamics(x, dxdt, t);
    };
    auto stepper = odeint::make_dense_output(1e-12 * speed0, 1e-12, odeint::runge_kutta_dopri5<SpeedState>());
    const double guess = std::min(speed0 / in.thrustAcceleration, 0.5 * tau);
    stepper.initialize(SpeedState{speed0}, 0.0, guess / 50.0);
    std::size_t next = 0;
    SpeedState probe{};
    auto observe = [&](double tOld, double upTo, auto& dense) {
        for (; next < sampleTimes.size() && sampleTimes[next] <= upTo; ++next) {
            dense.calc_state(std::max(sampleTimes[next], tOld), probe);
            run.samples.emplace_back(sampleTimes[next], std::max(0.0, probe[0]));
        }
    };
    auto failed = [&] { return infeasible || stepper.current_state()[0] > 1e6 * speed0; };
    // The event: v_g reaches 0 (the burn's end), before 0.999 tau (all the mass spent).
    const auto end = detail::integrateUntilEvent<SpeedState>(
        stepper, rhs, 0.999 * tau, [](const SpeedState& x) { return -x[0]; }, observe, failed);
    if (infeasible) {
        run.result.reason = "the thrust acceleration fell below K'' v_g during the burn (Copps eq. 4)";
        return run;
    }
    if (end.stop != detail::Stop::Event) {
        run.result.reason = "v_g is not nulled before the propellant is spent";
        return run;
    }
    run.result.completed = true;
    run.result.burnTime = end.time;
    // int_0^T a_T0/(1 - t/tau) dt = -a_T0 tau ln(1 - T/tau) = c ln(m0/m), c = a_T0 tau.
    run.result.deltaV = -in.thrustAcceleration * tau * std::log1p(-end.time / tau);
    for (; next < sampleTimes.size(); ++next)
        run.samples.emplace_back(sampleTimes[next], 0.0);
    return run;
}

} // namespace

CoppsInput coppsInputForBurn(const EscapeProblem& problem, const Schedule& schedule, int burnNumber)
{
    problem.validate();
    if (schedule.burns.empty())
        throw Error("the schedule has no burns to derive Copps inputs from");
    const int k = std::clamp(burnNumber, 1, schedule.burnCount());
    const Burn& burn = schedule.burns[static_cast<std::size_t>(k - 1)];
    CoppsInput in;
    in.thrustAcceleration = problem.initialAcceleration() / burn.startMassFraction; // F/m_{k-1}
    in.massTimeConstant = problem.exhaustVelocity() / in.thrustAcceleration;        // m c / F
    const double turnRate = std::sqrt(6.0 * gravityLossCoefficient(problem, Target::fromC3(schedule.c3)));
    in.velocityToBeGained = Eigen::Vector3d(burn.impulse, 0.0, 0.0);
    in.bVector = Eigen::Vector3d(0.0, turnRate * burn.impulse, 0.0);
    return in;
}

CoppsEstimate estimateTimeToGo(const CoppsInput& input)
{
    input.validate();
    return estimateFromScalars(input.velocityToBeGained.norm(), coefficients(input), input.massTimeConstant,
                               input.thrustAcceleration);
}

CoppsIntegrated integrateCoppsBurn(const CoppsInput& input)
{
    input.validate();
    return runCopps(input, {}).result;
}

std::vector<MeterSample> deltaVRemainingMeter(const CoppsInput& input, int samples)
{
    input.validate();
    requireInRange("samples", samples, limits::minCurvePoints, limits::maxCurvePoints);
    const CoppsIntegrated truth = runCopps(input, {}).result;
    if (!truth.completed)
        return {};
    std::vector<double> times(static_cast<std::size_t>(samples));
    for (int i = 0; i < samples; ++i)
        times[static_cast<std::size_t>(i)] = truth.burnTime * i / (samples - 1);
    times.back() = truth.burnTime;
    const CoppsRun run = runCopps(input, times);
    const Coefficients k = coefficients(input);
    const double tau0 = input.massTimeConstant;
    const double exhaust = input.thrustAcceleration * tau0; // c = a_T tau
    std::vector<MeterSample> out;
    out.reserve(run.samples.size());
    for (const auto& [t, speed] : run.samples) {
        // At time t the mass time constant is tau - t and a_T = c/(tau - t); K', K'' are constant.
        const double tau = tau0 - t;
        const double accel = exhaust / tau;
        const CoppsEstimate e = estimateFromScalars(speed, k, tau, accel);
        MeterSample m;
        m.time = t;
        m.velocityToBeGained = speed;
        m.usable = e.usable;
        m.estimatedTimeToGo = e.burnTime;
        m.estimatedDeltaV = e.deltaV;
        m.trueTimeToGo = truth.burnTime - t;
        m.trueDeltaV = exhaust * std::log(tau / (tau0 - truth.burnTime));
        out.push_back(m);
    }
    return out;
}

} // namespace perigee
