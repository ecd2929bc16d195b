#include "perigee/singleton/model.h"

#include "perigee/base/constants.h"
#include "perigee/base/limits.h"
#include "recursion.h"

#include <cmath>
#include <numeric>

namespace perigee {

double requiredImpulse(const EscapeProblem& problem, const Target& target)
{
    const double ve = problem.escapeSpeed();
    return std::sqrt(ve * ve + target.c3()) - problem.parkingPerigeeSpeed(); // Singleton (2.3-4), V_inf^2 read as C3
}

double vinfFromTotalImpulse(const EscapeProblem& problem, double totalImpulse)
{
    const double vp = problem.parkingPerigeeSpeed() + totalImpulse;
    const double ve = problem.escapeSpeed();
    return vp > ve ? std::sqrt((vp - ve) * (vp + ve)) : 0.0; // Singleton (3.2-14)
}

double correctionFactor(double impulse, double exhaustVelocity)
{
    // Singleton (2.1-3): f = (6/u)(coth(u/2) - 2/u), u = dV/c. From coth's Laurent series,
    // f = 12 sum_{n>=1} B_2n u^(2n-2) / (2n)! (B: Bernoulli numbers), radius 2 pi. Below u = 1
    // ten terms leave < 1e-16 (the next is 6.6e-17 u^20), while the closed form there loses
    // ~12 eps/u^2 to the cancellation of coth(u/2) - 2/u; above, that loss is < 1.3e-15.
    const double u = impulse / exhaustVelocity;
    if (std::abs(u) < 1.0) {
        static constexpr double a[] = {1.0, -1.0 / 60.0, 1.0 / 2520.0, -1.0 / 100800.0, 1.0 / 3991680.0,
                                       -691.0 / 108972864000.0, 1.0 / 6227020800.0, -3617.0 / 889218570240000.0,
                                       43867.0 / 425757851430912000.0, -174611.0 / 66904805224857600000.0};
        const double u2 = u * u;
        double sum = 0.0;
        for (int n = 9; n >= 0; --n)
            sum = sum * u2 + a[n];
        return sum;
    }
    return (6.0 / u) * (1.0 / std::tanh(0.5 * u) - 2.0 / u);
}

double primerRate(const EscapeProblem& problem, const Target& target)
{
    const double mu = problem.gravitationalParameter;
    const double r = problem.parkingRadius;
    const double ve = problem.escapeSpeed();
    return mu / (r * r * std::sqrt(target.c3() + ve * ve)); // Singleton (2.3-7/8): mu / (R^2 V_P)
}

double gravityLossCoefficient(const EscapeProblem& problem, const Target& target)
{
    const double mu = problem.gravitationalParameter;
    const double r = problem.parkingRadius;
    const double v2r = target.c3() * r;
    return mu / (24.0 * r * r * r) * (v2r + mu) / (v2r + 2.0 * mu); // Singleton (3.1-3), V_inf^2 read as C3
}

double burnDuration(const EscapeProblem& problem, double impulseBefore, double impulse)
{
    const double c = problem.exhaustVelocity();
    // Singleton (3.1-6): Tb = (m0 c/F) e^{-x/c} (1 - e^{-dV/c}); expm1 keeps small dV exact.
    return c / problem.initialAcceleration() * std::exp(-impulseBefore / c) * -std::expm1(-impulse / c);
}

namespace {
// R / (2 mu - R v^2) for the coast with perigee speed v at R: a / mu.
double semiMajorAxisOverMu(const EscapeProblem& problem, double totalImpulse)
{
    const double v = problem.parkingPerigeeSpeed() + totalImpulse;
    const double r = problem.parkingRadius;
    return r / (2.0 * problem.gravitationalParameter - r * v * v);
}
} // namespace

double coastSemiMajorAxis(const EscapeProblem& problem, double totalImpulse)
{
    return problem.gravitationalParameter * semiMajorAxisOverMu(problem, totalImpulse);
}

double coastPeriod(const EscapeProblem& problem, double totalImpulse)
{
    const double q = semiMajorAxisOverMu(problem, totalImpulse);
    return 2.0 * constants::pi * problem.gravitationalParameter * q * std::sqrt(q); // Singleton (3.2-7)
}

double coastPeriodDerivative(const EscapeProblem& problem, double totalImpulse)
{
    return detail::coastPeriodSlope(problem.gravitationalParameter, problem.parkingRadius,
                                    problem.parkingPerigeeSpeed() + totalImpulse); // Singleton (3.2-20)
}

Schedule evaluateSchedule(const EscapeProblem& problem, std::span<const double> impulses, double lambda)
{
    Schedule s;
    s.lambda = lambda;
    s.totalImpulse = std::accumulate(impulses.begin(), impulses.end(), 0.0);
    s.vinf = vinfFromTotalImpulse(problem, s.totalImpulse);
    s.c3 = c3FromTotalImpulse(problem, s.totalImpulse);
    s.maxBurnTime = problem.maxBurnTime();
    const double c = problem.exhaustVelocity();
    const Target reached = Target::fromC3(s.c3);
    const double lossCoefficient = gravityLossCoefficient(problem, reached);
    const double rate = primerRate(problem, reached);
    const double ve = problem.escapeSpeed();
    const double v0 = problem.parkingPerigeeSpeed();

    s.burns.reserve(impulses.size());
    s.coasts.reserve(impulses.empty() ? 0 : impulses.size() - 1);
    double before = 0.0;
    s.shortBurnOk = true;
    s.escapeConstraintOk = true;
    for (std::size_t i = 0; i < impulses.size(); ++i) {
        Burn b;
        b.index = static_cast<int>(i) + 1;
        b.impulse = impulses[i];
        b.impulseBefore = before;
        b.burnTime = burnDuration(problem, before, b.impulse);
        b.startMassFraction = std::exp(-before / c);                       // Singleton (3.1-7)
        b.correctionFactor = correctionFactor(b.impulse, c);
        b.secondMoment = b.impulse * b.burnTime * b.burnTime * b.correctionFactor / 12.0; // (2.1-2)
        b.radialDisplacement = rate * b.secondMoment;                        // (2.1-4)
        b.gravityLoss = lossCoefficient * b.impulse * b.correctionFactor * b.burnTime * b.burnTime; // (3.1-2)
        b.shortBurnOk = b.burnTime < s.maxBurnTime;                          // (3.1-11)
        s.shortBurnOk = s.shortBurnOk && b.shortBurnOk;
        s.gravityLoss += b.gravityLoss;
        s.longestBurnTime = std::max(s.longestBurnTime, b.burnTime);
        before += b.impulse;
        s.burns.push_back(b);
        if (i + 1 == impulses.size())
            s.massOk = b.startMassFraction >= limits::minLastBurnMassFraction;
        if (i + 1 < impulses.size()) {
            if (v0 + before >= ve) {
                s.escapeConstraintOk = false; // (3.1-12): escaped before the last burn
                continue;
            }
            Coast coast;
            coast.index = b.index;
            coast.perigeeSpeed = v0 + before;
            coast.semiMajorAxis = coastSemiMajorAxis(problem, before);
            coast.period = coastPeriod(problem, before);
            s.transferTime += coast.period;
            s.coasts.push_back(coast);
        }
    }
    return s;
}

Reason lastBurnMassReason(const Schedule& schedule)
{
    if (schedule.massOk || schedule.burns.empty())
        return {};
    const Burn& last = schedule.burns.back();
    return "burn " + Reason(count(last.index)) + " would start on " + ratio(last.startMassFraction, 3) +
           " of the initial mass, under " + ratio(limits::minLastBurnMassFraction, 3) +
           " (a vehicle over 99 % propellant): a higher Isp (" + Setting::SpecificImpulse + ") or a lower target";
}

double recursionRadicand(const EscapeProblem& problem, double lambda, double previousImpulse, double totalImpulse)
{
    const double c = problem.exhaustVelocity();
    return detail::Kernel(problem).radicand(lambda, previousImpulse, totalImpulse, std::exp(previousImpulse / c),
                                            std::exp(totalImpulse / c)); // Singleton (3.2-19)
}

RecursionResult runRecursion(const EscapeProblem& problem, double firstImpulse, double lambda, int maxBurns)
{
    RecursionResult result;
    const double gap = problem.escapeSpeed() - problem.parkingPerigeeSpeed(); // V0 + x > VE  <=>  x > gap
    result.impulses.reserve(16);
    double impulse = firstImpulse;
    double total = 0.0;
    for (int k = 1; k <= maxBurns; ++k) {
        result.impulses.push_back(impulse);
        total += impulse;
        if (total > gap) {
            result.stop = RecursionStop::Escaped;
            result.vinf = vinfFromTotalImpulse(problem, total);
            return result;
        }
        if (k == maxBurns)
            break;
        const double radicand = recursionRadicand(problem, lambda, impulse, total);
        if (!(radicand > 0.0)) {
            result.stop = RecursionStop::NegativeRadicand;
            return result;
        }
        impulse = std::sqrt(radicand);
    }
    result.stop = RecursionStop::BurnLimit;
    return result;
}

} // namespace perigee
