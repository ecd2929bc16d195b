#pragma once

// Invariants that every result of the solvers must satisfy, checked from physics rather than
// from the code under test: energy (vis-viva), Tsiolkovsky's rocket equation, Kepler's third
// law and the definitions of the thesis's quantities. Each check returns an empty string when
// the result is valid, else a message naming the first broken invariant. Shared by the fuzz
// harnesses (which abort on a message) and the property tests (which QVERIFY it).

#include "perigee/copps/copps.h"
#include "perigee/singleton/model.h"
#include "perigee/singleton/optimum.h"
#include "perigee/singleton/solver.h"
#include "perigee/singleton/tradeoff.h"
#include "perigee/singleton/verify.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace perigee::checks {

// Relative tolerance of "burns sum to Delta-V_I" and "reaches the required V_inf": the solvers
// refine d_1 with TOMS 748 to a few ulps, and x_N(d_1) is smooth, so 1e-7 leaves 8 digits of
// margin for the summation of up to 200 impulses and the conditioning of x_N(d_1).
inline constexpr double impulseTolerance = 1e-7;
// Relative tolerance of identities that are pure arithmetic on the same numbers (sums).
inline constexpr double sumTolerance = 1e-9;

namespace detail {
inline bool finite(double v) { return std::isfinite(v); }
inline bool near(double a, double b, double rel, double abs = 0.0)
{
    return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + abs;
}
template <typename T>
std::string str(const T& v)
{
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
}
} // namespace detail

// Impulsive Delta-V from the parking circle to excess speed vinf: energy conservation,
// (V0 + dV)^2/2 - mu/R = vinf^2/2 with V0^2 = mu/R (Singleton 2.3-4, derived here from vis-viva).
inline double impulseFor(const EscapeProblem& p, double vinf)
{
    const double mu = p.gravitationalParameter, r = p.parkingRadius;
    return std::sqrt(2.0 * mu / r + vinf * vinf) - std::sqrt(mu / r);
}

// The same for a target energy c3 = v^2 - 2 mu/r of either sign: (V0 + dV)^2 - 2 mu/R = c3.
inline double impulseForC3(const EscapeProblem& p, double c3)
{
    const double mu = p.gravitationalParameter, r = p.parkingRadius;
    return std::sqrt(2.0 * mu / r + c3) - std::sqrt(mu / r);
}

// A schedule of `burns` burns meant to reach the target energy c3 [m^2/s^2], bound or not.
inline std::string checkScheduleForC3(const EscapeProblem& p, const Schedule& s, double c3, int burns)
{
    using namespace detail;
    const double mu = p.gravitationalParameter, r = p.parkingRadius;
    const double v0 = std::sqrt(mu / r), ve = std::sqrt(2.0 * mu / r);
    const double c = p.specificImpulse * 9.80665;     // exhaust velocity, g0 exact (CGPM 1901)
    const double a0 = p.thrustToWeight * 9.80665;     // F/m0
    const double tbMax = std::sqrt(r * r * r / mu);   // Singleton (2.2-3)
    if (s.burnCount() != burns)
        return "burn count " + str(s.burnCount()) + " != requested " + str(burns);
    if (static_cast<int>(s.coasts.size()) != burns - 1)
        return "coast count " + str(s.coasts.size()) + " != N-1 = " + str(burns - 1);
    const bool bound = c3 < 0.0;
    const double vinf = std::sqrt(std::max(c3, 0.0));
    const double vpTarget = std::sqrt(2.0 * mu / r + c3); // the final orbit's perigee speed
    for (double v : {s.vinf, s.c3, s.lambda, s.totalImpulse, s.gravityLoss, s.transferTime, s.longestBurnTime, s.maxBurnTime})
        if (!finite(v))
            return "non-finite schedule total";
    // The impulses and the rocket equation, burn by burn.
    double x = 0.0, loss = 0.0, longest = 0.0;
    bool allShort = true;
    for (int k = 0; k < burns; ++k) {
        const Burn& b = s.burns[k];
        for (double v : {b.impulse, b.impulseBefore, b.burnTime, b.startMassFraction, b.correctionFactor, b.secondMoment,
                         b.radialDisplacement, b.gravityLoss})
            if (!finite(v))
                return "burn " + str(k + 1) + ": non-finite field";
        if (!(b.impulse > 0.0))
            return "burn " + str(k + 1) + ": impulse " + str(b.impulse) + " not > 0";
        if (!near(b.impulseBefore, x, sumTolerance, 1e-12 * v0))
            return "burn " + str(k + 1) + ": impulseBefore " + str(b.impulseBefore) + " != sum of earlier impulses " + str(x);
        // Tsiolkovsky: m_{k-1}/m0 = exp(-x_{k-1}/c); the propellant of burn k over the mass flow
        // F/c gives Tb_k = (c/a0)(exp(-x_{k-1}/c) - exp(-x_k/c)).
        const double massBefore = std::exp(-x / c);
        const double burnTime = c / a0 * massBefore * -std::expm1(-b.impulse / c);
        if (!(b.burnTime > 0.0))
            return "burn " + str(k + 1) + ": burn time " + str(b.burnTime) + " not > 0";
        if (!near(b.burnTime, burnTime, 1e-9))
            return "burn " + str(k + 1) + ": burn time " + str(b.burnTime) + " != rocket equation " + str(burnTime);
        if (!near(b.startMassFraction, massBefore, 1e-9))
            return "burn " + str(k + 1) + ": start mass " + str(b.startMassFraction) + " != exp(-x/c) " + str(massBefore);
        // (2.1-3): f = (6/u)(coth(u/2) - 2/u) lies in (0, 1] for u = dV/c > 0.
        if (!(b.correctionFactor > 0.0 && b.correctionFactor <= 1.0 + 1e-15))
            return "burn " + str(k + 1) + ": correction factor " + str(b.correctionFactor) + " outside (0, 1]";
        if (!(b.gravityLoss >= 0.0))
            return "burn " + str(k + 1) + ": gravity loss " + str(b.gravityLoss) + " < 0";
        loss += b.gravityLoss;
        longest = std::max(longest, b.burnTime);
        allShort = allShort && b.burnTime < tbMax;
        x += b.impulse;
        // The escape constraint (3.1-12): every burn before the last leaves an ellipse, and for
        // a bound target one below the target's energy.
        if (k < burns - 1 && !(v0 + x < std::min(ve, vpTarget) * (1.0 + 1e-12)))
            return "burn " + str(k + 1) + " of " + str(burns) + " already reaches the target or escapes: V0 + x = " +
                   str(v0 + x) + " >= " + str(std::min(ve, vpTarget));
    }
    // Burn N reaches the target's perigee speed (escape speed or more when C3 >= 0), to the
    // solver's impulse tolerance (at C3 = 0, x_N is exactly VE - V0 and may fall short of it).
    const double required = impulseForC3(p, c3);
    if (!(v0 + x >= std::min(ve, vpTarget) - impulseTolerance * required - 1e-12 * v0))
        return "the last burn does not reach the target: V0 + x_N = " + str(v0 + x) + " < " + str(std::min(ve, vpTarget));
    if (!near(s.totalImpulse, x, sumTolerance))
        return "burns sum to " + str(x) + ", total impulse says " + str(s.totalImpulse);
    if (!near(s.totalImpulse, required, impulseTolerance, 1e-12 * v0))
        return "total impulse " + str(s.totalImpulse) + " != Delta-V_I(C3) " + str(required);
    // V_inf reached, from vis-viva at the perigee speed V0 + Delta-V_I. Near V_inf = 0 the
    // speed is ill-conditioned (dV_inf/dx infinite), so compare squares: |vr^2 - v^2| = 2 vp |dx|.
    const double vp = v0 + s.totalImpulse;
    const double energyTolerance = 2.0 * vp * (impulseTolerance * required + 1e-12 * v0) + 1e-12 * v0 * v0;
    const double reachedC3 = vp * vp - 2.0 * mu / r;
    if (!near(bound ? reachedC3 : std::max(0.0, reachedC3), c3, 0.0, energyTolerance))
        return "C3 reached " + str(reachedC3) + " != required " + str(c3);
    if (!near(s.vinf * s.vinf, vinf * vinf, 0.0, energyTolerance))
        return "schedule says V_inf " + str(s.vinf) + ", required " + str(vinf);
    if (!near(s.c3, c3, 0.0, energyTolerance))
        return "schedule says C3 " + str(s.c3) + ", required " + str(c3);
    if (!(s.gravityLoss >= 0.0))
        return "gravity loss " + str(s.gravityLoss) + " < 0";
    if (!near(s.gravityLoss, loss, sumTolerance, 1e-300))
        return "gravity loss " + str(s.gravityLoss) + " != sum of burn losses " + str(loss);
    // Coasts: vis-viva semimajor axis a = 1/(2/R - vp^2/mu) and Kepler's third law.
    double ts = 0.0, xc = 0.0;
    for (int k = 0; k + 1 < burns; ++k) {
        const Coast& co = s.coasts[k];
        xc += s.burns[k].impulse;
        const double v = v0 + xc;
        const double a = 1.0 / (2.0 / r - v * v / mu);
        const double period = 2.0 * 3.14159265358979323846 * std::sqrt(a * a * a / mu);
        if (!finite(co.period) || !(co.period > 0.0))
            return "coast " + str(k + 1) + ": period " + str(co.period) + " not > 0";
        // The ellipse's period is ill-conditioned as vp -> VE: a ~ 1/(VE - vp). Allow for the
        // rounding of vp, relative 1e-15 vp / (VE - vp), amplified 1.5 times by a^{3/2}.
        const double cond = 1e-9 + 3e-15 * v / std::max(ve - v, 1e-300 * ve);
        if (!near(co.period, period, cond))
            return "coast " + str(k + 1) + ": period " + str(co.period) + " != Kepler " + str(period);
        if (!near(co.semiMajorAxis, a, cond))
            return "coast " + str(k + 1) + ": semimajor axis " + str(co.semiMajorAxis) + " != vis-viva " + str(a);
        // Below a bound target's energy, so inside its ellipse: a < -mu/C3.
        if (bound && !(co.semiMajorAxis < -mu / c3 * (1.0 + 1e-9)))
            return "coast " + str(k + 1) + ": semimajor axis " + str(co.semiMajorAxis) + " not below the target's " + str(-mu / c3);
        ts += co.period;
    }
    if (!near(s.transferTime, ts, sumTolerance))
        return "T_s " + str(s.transferTime) + " != sum of coast periods " + str(ts);
    if (!near(s.longestBurnTime, longest, sumTolerance))
        return "longest burn " + str(s.longestBurnTime) + " != max burn time " + str(longest);
    if (!near(s.maxBurnTime, tbMax, 1e-12))
        return "Tb_max " + str(s.maxBurnTime) + " != sqrt(R^3/mu) " + str(tbMax);
    if (s.shortBurnOk != allShort)
        return "shortBurnOk flag " + str(s.shortBurnOk) + " disagrees with the burn times";
    if (!s.escapeConstraintOk)
        return "escape constraint flag false on a schedule whose burns 1..N-1 stay elliptic";
    return {};
}

// A schedule of `burns` burns meant to reach vinf [m/s].
inline std::string checkSchedule(const EscapeProblem& p, const Schedule& s, double vinf, int burns)
{
    return checkScheduleForC3(p, s, vinf * vinf, burns);
}

// A ScheduleResult for (vinf, burns); lambda is checked when given, the transfer time when > 0.
inline std::string checkScheduleResultForC3(const EscapeProblem& p, const ScheduleResult& res, double c3, int burns,
                                            const double* lambda = nullptr, double transferTime = 0.0)
{
    using namespace detail;
    switch (res.status) {
    case Status::Ok:
    case Status::Infeasible: {
        if (!res.schedule)
            return std::string(statusName(res.status)) + " without a schedule";
        if (res.status == Status::Infeasible && res.reason.empty())
            return "Infeasible without a reason";
        if (std::string e = checkScheduleForC3(p, *res.schedule, c3, burns); !e.empty())
            return std::string(statusName(res.status)) + " schedule: " + e;
        if (res.status == Status::Ok && !res.schedule->shortBurnOk)
            return "Ok but a burn breaks the short-burn limit";
        if (lambda && !near(res.schedule->lambda, *lambda, 1e-12, 1e-300))
            return "schedule lambda " + str(res.schedule->lambda) + " != requested " + str(*lambda);
        if (transferTime > 0.0 && !near(res.schedule->transferTime, transferTime, 1e-6))
            return "T_s " + str(res.schedule->transferTime) + " != requested " + str(transferTime);
        const auto chosen = std::count_if(res.candidates.begin(), res.candidates.end(), [](const ScheduleCandidate& c) { return c.chosen; });
        if (!res.candidates.empty() && chosen != 1)
            return "candidates mark " + str(chosen) + " as chosen";
        for (const ScheduleCandidate& c : res.candidates)
            if (std::string e = checkScheduleForC3(p, c.schedule, c3, burns); !e.empty())
                return "candidate: " + e;
        return {};
    }
    default:
        if (res.reason.empty())
            return std::string(statusName(res.status)) + " without a reason";
        return {};
    }
}

// A ScheduleResult for (vinf, burns); lambda is checked when given, the transfer time when > 0.
inline std::string checkScheduleResult(const EscapeProblem& p, const ScheduleResult& res, double vinf, int burns,
                                       const double* lambda = nullptr, double transferTime = 0.0)
{
    return checkScheduleResultForC3(p, res, vinf * vinf, burns, lambda, transferTime);
}

inline std::string checkBestForC3(const EscapeProblem& p, const BestResult& best, double c3, double transferTime, int minBurns,
                                  int maxBurns)
{
    using namespace detail;
    for (const BestCandidate& c : best.candidates) {
        if (!finite(c.gravityLoss) || !finite(c.lambda))
            return "candidate N=" + str(c.burns) + ": non-finite number";
        if (c.status != Status::Ok && c.reason.empty())
            return "candidate N=" + str(c.burns) + ": failure without a reason";
    }
    if (!best.ok())
        return best.reason.empty() ? "best failed without a reason" : std::string{};
    if (best.burns < minBurns || best.burns > maxBurns)
        return "best N " + str(best.burns) + " outside [" + str(minBurns) + ", " + str(maxBurns) + "]";
    if (!best.best.ok())
        return "best Ok but its schedule is " + std::string(statusName(best.best.status));
    if (std::string e = checkScheduleResultForC3(p, best.best, c3, best.burns, nullptr, transferTime); !e.empty())
        return "best schedule: " + e;
    for (const BestCandidate& c : best.candidates)
        if (c.status == Status::Ok && c.gravityLoss < best.best.schedule->gravityLoss * (1.0 - 1e-9) - 1e-300)
            return "candidate N=" + str(c.burns) + " has less loss " + str(c.gravityLoss) + " than the best " +
                   str(best.best.schedule->gravityLoss);
    return {};
}

inline std::string checkBest(const EscapeProblem& p, const BestResult& best, double vinf, double transferTime, int minBurns, int maxBurns)
{
    return checkBestForC3(p, best, vinf * vinf, transferTime, minBurns, maxBurns);
}

inline std::string checkTradeoff(const EscapeProblem& p, const TradeoffFamily& fam)
{
    using namespace detail;
    const double tbMax = std::sqrt(std::pow(p.parkingRadius, 3) / p.gravitationalParameter);
    for (const TradeoffCurve& curve : fam.curves) {
        if (curve.status != Status::Ok) {
            if (curve.reason.empty())
                return "curve N=" + str(curve.burns) + " failed without a reason";
            continue;
        }
        double previous = -1.0;
        for (const TradeoffPoint& pt : curve.points) {
            for (double v : {pt.lambda, pt.firstImpulse, pt.transferTime, pt.gravityLoss, pt.longestBurnTime})
                if (!finite(v))
                    return "curve N=" + str(curve.burns) + ": non-finite point";
            if (!(pt.gravityLoss >= 0.0) || !(pt.longestBurnTime > 0.0) || !(pt.firstImpulse > 0.0))
                return "curve N=" + str(curve.burns) + ": loss < 0 or burn time/first impulse <= 0";
            if (curve.burns > 1 && !(pt.transferTime > previous))
                return "curve N=" + str(curve.burns) + ": T_s not increasing along the curve (" + str(previous) + " then " +
                       str(pt.transferTime) + ")";
            if (pt.shortBurnOk && pt.longestBurnTime > tbMax * (1.0 + 1e-12))
                return "curve N=" + str(curve.burns) + ": short-burn flag on a burn over Tb_max";
            previous = pt.transferTime;
        }
    }
    return {};
}

inline std::string checkExactForC3(const EscapeProblem& p, const ExactSolution& sol, double c3, int burns, const char* which)
{
    using namespace detail;
    for (double v : {sol.residualNorm, sol.stationarityResidual, sol.constraintResidual, sol.multiplier,
                     sol.maxImpulseDifference, sol.gravityLossDifference})
        if (!finite(v))
            return std::string(which) + ": non-finite number";
    if (sol.status != Status::Ok)
        return sol.reason.empty() ? std::string(which) + ": failure without a reason" : std::string{};
    if (static_cast<int>(sol.impulses.size()) != burns)
        return std::string(which) + ": " + str(sol.impulses.size()) + " impulses for N = " + str(burns);
    double sum = 0.0;
    for (double d : sol.impulses) {
        if (!finite(d) || !(d > 0.0))
            return std::string(which) + ": impulse " + str(d) + " not finite and > 0";
        sum += d;
    }
    if (!near(sum, impulseForC3(p, c3), 1e-6))
        return std::string(which) + ": impulses sum to " + str(sum) + ", Delta-V_I is " + str(impulseForC3(p, c3));
    if (!(sol.residualNorm <= 1e-6))
        return std::string(which) + ": Ok with residual " + str(sol.residualNorm);
    for (double v : {sol.schedule.gravityLoss, sol.schedule.transferTime})
        if (!finite(v) || v < 0.0)
            return std::string(which) + ": schedule loss or T_s not finite and >= 0";
    return {};
}

inline std::string checkExact(const EscapeProblem& p, const ExactSolution& sol, double vinf, int burns, const char* which)
{
    return checkExactForC3(p, sol, vinf * vinf, burns, which);
}

inline std::string checkVerification(const EscapeProblem& p, const Schedule& s, const VerificationResult& v)
{
    using namespace detail;
    for (double x : {v.totalImpulse, v.predictedLoss, v.integratedLoss, v.finalVinf, v.propellantFraction, v.totalTime})
        if (!finite(x))
            return "verify: non-finite total";
    if (v.status != Status::Ok)
        return v.reason.empty() ? "verify failed without a reason" : std::string{};
    if (static_cast<int>(v.burns.size()) != s.burnCount())
        return "verify: " + str(v.burns.size()) + " burns for a schedule of " + str(s.burnCount());
    for (const BurnVerification& b : v.burns)
        for (double x : {b.startTime, b.centroidTime, b.burnTime, b.impulse, b.impulsiveEquivalent, b.integratedLoss,
                         b.predictedLoss, b.perigeeDisplacement, b.predictedDisplacement, b.perigeeDrift, b.centroidAnomaly})
            if (!finite(x))
                return "verify: burn " + str(b.index) + " has a non-finite field";
    if (!(v.propellantFraction > 0.0 && v.propellantFraction < 1.0))
        return "verify: propellant fraction " + str(v.propellantFraction) + " outside (0, 1)";
    // Tsiolkovsky: the impulse actually burned is c ln(m0/mf) = Delta-V_I + integrated loss.
    const double c = p.specificImpulse * 9.80665;
    if (!near(-c * std::log1p(-v.propellantFraction), v.totalImpulse + v.integratedLoss, 1e-8, 1e-9 * c))
        return "verify: c ln(m0/mf) != Delta-V_I + integrated loss";
    // The last burn stops on the target energy: V_inf^2 = 2 E. Compare energies (squares), the
    // speed itself being ill-conditioned at V_inf -> 0.
    const double ve2 = 2.0 * p.gravitationalParameter / p.parkingRadius;
    if (!near(v.finalVinf * v.finalVinf, s.vinf * s.vinf, 1e-6, 1e-8 * ve2))
        return "verify: final V_inf " + str(v.finalVinf) + " != target " + str(s.vinf);
    // The same for any target: the final energy C3 = 2 E, bound or not.
    if (!near(v.finalC3, s.c3, 1e-6, 1e-8 * ve2))
        return "verify: final C3 " + str(v.finalC3) + " != target " + str(s.c3);
    return {};
}

inline std::string checkCopps(const CoppsInput& in, const CoppsEstimate& e)
{
    using namespace detail;
    for (double x : {e.burnTime, e.deltaV, e.kPrime, e.kSecond, e.lambda1, e.lambda2, e.omega})
        if (!finite(x))
            return "copps estimate: non-finite output";
    if (!e.usable)
        return e.reason.empty() ? "copps: unusable without a reason" : std::string{};
    if (!(e.burnTime > 0.0) || !(e.deltaV > 0.0))
        return "copps: usable with burn time " + str(e.burnTime) + ", delta-v " + str(e.deltaV);
    (void)in;
    return {};
}

inline std::string checkCoppsIntegrated(const CoppsInput& in, const CoppsIntegrated& r)
{
    using namespace detail;
    if (!finite(r.burnTime) || !finite(r.deltaV))
        return "copps integration: non-finite output";
    if (!r.completed)
        return r.reason.empty() ? "copps integration: incomplete without a reason" : std::string{};
    const double tau = in.massTimeConstant;
    if (!(r.burnTime > 0.0 && r.burnTime < tau))
        return "copps integration: burn time " + str(r.burnTime) + " outside (0, tau)";
    // delta-v of a constant-thrust engine: integral of a_T0/(1 - t/tau) = -a_T0 tau ln(1 - T/tau).
    const double dv = -in.thrustAcceleration * tau * std::log1p(-r.burnTime / tau);
    if (!near(r.deltaV, dv, 1e-9))
        return "copps integration: delta-v " + str(r.deltaV) + " != -a tau ln(1 - T/tau) " + str(dv);
    return {};
}

} // namespace perigee::checks
