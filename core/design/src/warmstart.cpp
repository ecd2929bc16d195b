#include "warmstart.h"

#include "perigee/base/target.h"
#include "perigee/flight/dynamics.h"
#include "perigee/singleton/model.h"
#include "perigee/singleton/solver.h"
#include "perigee/singleton/verify.h"

#include <algorithm>
#include <cmath>

namespace perigee::design {

namespace {

// Singleton's schedule as pitch programmes: the primer turns from the perigee horizontal toward
// the centre at |lambda-dot| (2.3-5, 2.3-7) while the local horizontal turns at V/R: pitch =
// (V/R - |lambda-dot|)(t - t_c), V the mid-burn perigee speed.
std::vector<BurnControl> primerControls(const Context& ctx, const Schedule& schedule, int burns, double lamdot, int order,
                                        const ScaledUnits& units)
{
    std::vector<BurnControl> primer(static_cast<std::size_t>(burns));
    for (std::size_t k = 0; k < primer.size(); ++k) {
        const Burn& b = schedule.burns[k];
        BurnControl& c = primer[k];
        c.burnTime = b.burnTime / units.time;
        c.pitchTimeScale = c.burnTime;
        const double speed = ctx.parkingPerigeeSpeed + (b.impulseBefore + 0.5 * b.impulse) / units.speed;
        const double centroid = thrustCentroidOffset(c.burnTime, ctx.a0 / b.startMassFraction, ctx.c);
        const double rate = speed - lamdot;
        const double half = 0.5 * c.burnTime;
        c.pitch.assign(static_cast<std::size_t>(order + 1), 0.0);
        c.pitch[0] = rate * (half - centroid);
        if (order >= 1)
            c.pitch[1] = rate * half;
    }
    return primer;
}

// Whether every apogee after burns 1..N-1 of a shot stays under ctx's cap.
bool respectsApogeeCap(const Context& ctx, const Shot& shot)
{
    for (std::size_t k = 0; k + 1 < shot.burns.size(); ++k)
        if (std::isfinite(ctx.apogeeCap) && apogeeMargin(shot.burns[k].end, ctx.apogeeCap) > 0.0)
            return false;
    return true;
}

// Whether a shot keeps ctx's caps: the apogee after burns 1..N-1, the total time, every burn's
// duration.
bool respectsCaps(const Context& ctx, const Shot& shot)
{
    for (const BurnTrace& b : shot.burns)
        if (b.endTime - b.ignition > ctx.maxBurnTime)
            return false;
    return respectsApogeeCap(ctx, shot) && shot.totalTime <= ctx.maxTotalTime;
}


// The cumulative tangent impulse that a bound start may reach after burn N-1: 0.9 of what
// keeps the orbit below the apogee cap (an impulse x at perigee from the parking orbit's perigee
// speed v_p reaches apogee r_a = (v_p + x)^2 / (2 - (v_p + x)^2), so x = sqrt(2 r_a / (1 + r_a)) -
// v_p), or of escape's sqrt 2 - v_p without a cap (v_p = 1 on the circle).
double boundReach(const Context& ctx)
{
    const double cap = ctx.apogeeCap;
    const double vp = ctx.parkingPerigeeSpeed;
    return 0.9 * (std::isfinite(cap) ? std::sqrt(2.0 * cap / (1.0 + cap)) - vp : std::sqrt(2.0) - vp);
}

} // namespace

WarmStart tangentStart(Context& ctx, int burns, int order, double rocketTime, double impulse, const ScaledUnits& units,
                       DesignResult& result)
{
    WarmStart out;
    std::vector<BurnControl> tangent(static_cast<std::size_t>(burns));
    for (int k = 0; k < burns; ++k)
        tangent[static_cast<std::size_t>(k)].burnTime = rocketTime / burns;
    Shot tangentShot = placeAtPerigee(ctx, tangent, true, true);
    result.start = "tangent";
    if (tangentShot.ok) {
        result.tangentLoss = tangentShot.loss * units.speed;
        result.tangentRespectsFloor =
            std::all_of(tangentShot.floorMargins.begin(), tangentShot.floorMargins.end(), [](double m) { return m <= 0.0; });
        result.tangentRespectsCaps = respectsCaps(ctx, tangentShot);
    }
    const bool aboveCap = tangentShot.ok && burns > 1 && !respectsApogeeCap(ctx, tangentShot);
    if (!tangentShot.ok || aboveCap) {
        // Far above escape, (N-1)/N of Delta-V_I already escapes: the baseline does not
        // exist (null); or it passes the apogee cap. Start instead from tangent burns whose
        // cumulative impulses x_k = (k/N) min(Delta-V_I, reach) keep burns 1..N-1 bound (below
        // the cap, reach scaled by N/(N-1) to hold after burn N-1); the rocket equation gives
        // their times, (c/a0)(e^(-x_{k-1}/c) - e^(-x_k/c)).
        const double reach = std::min(impulse, boundReach(ctx) * (aboveCap ? burns / (burns - 1.0) : 1.0));
        std::vector<BurnControl> bound = tangent;
        for (int k = 0; k < burns; ++k)
            bound[static_cast<std::size_t>(k)].burnTime =
                ctx.c / ctx.a0 * (std::exp(-reach * k / burns / ctx.c) - std::exp(-reach * (k + 1) / burns / ctx.c));
        const Reason baselineReason = tangentShot.reason;
        Shot boundShot = placeAtPerigee(ctx, bound, true, true);
        if (boundShot.ok) {
            tangent = bound;
            tangentShot = boundShot;
            result.start = aboveCap ? "tangent-capped" : "tangent-bound";
        } else if (!aboveCap) {
            out.failure = "no tangent-steered start reaches the target: " + baselineReason;
            if (!(baselineReason == boundShot.reason))
                out.failure += "; " + boundShot.reason;
            return out;
        }
    }
    out.controls = tangent;
    for (std::size_t k = 0; k < out.controls.size(); ++k) {
        const BurnTrace& b = tangentShot.burns[k];
        out.controls[k].pitchTimeScale = b.endTime - b.ignition;
        out.controls[k].pitch = fitPitch(b.flightPath, out.controls[k].pitchTimeScale, order);
        out.scales.push_back(out.controls[k].pitchTimeScale);
    }
    out.shot = shoot(ctx, out.controls, false);
    return out;
}

void trySingletonStart(Context& ctx, const EscapeProblem& problem, const Target& target, int burns, int order,
                       const ScaledUnits& units, DesignResult& result, WarmStart& start)
{
    const ScheduleResult singleton = solveForTarget(problem, target, burns, 0.0);
    if (singleton.status != Status::Ok || !singleton.schedule || !singleton.schedule->shortBurnOk)
        return;
    result.robbinsLoss = singleton.schedule->gravityLoss;
    const VerificationResult verified = verifySchedule(problem, *singleton.schedule, target);
    if (verified.ok())
        result.verifyLoss = verified.integratedLoss;
    const double lamdot = primerRate(problem, target) * units.time;
    std::vector<BurnControl> primer = primerControls(ctx, *singleton.schedule, burns, lamdot, order, units);
    const Shot primerShot = placeAtPerigee(ctx, primer, false, false);
    if (!primerShot.ok || (start.shot.ok && !(primerShot.loss < start.shot.loss)) ||
        (start.shot.ok && respectsApogeeCap(ctx, start.shot) && !respectsApogeeCap(ctx, primerShot)))
        return;
    for (BurnControl& c : primer)
        c.pitchTimeScale = c.burnTime;
    start.controls = primer;
    start.shot = shoot(ctx, start.controls, false);
    start.scales.clear();
    for (const BurnControl& c : start.controls)
        start.scales.push_back(c.pitchTimeScale);
    result.start = "singleton";
}

bool tryDesignStart(Context& ctx, const DesignResult& design, int order, const ScaledUnits& units, DesignResult& result,
                    WarmStart& start)
{
    if (design.burns.empty() || static_cast<int>(design.burns.size()) != design.burnCount)
        return false;
    std::vector<BurnControl> si;
    for (const DesignedBurn& b : design.burns) {
        if (static_cast<int>(b.control.pitch.size()) != order + 1)
            return false;
        si.push_back(b.control);
    }
    std::vector<BurnControl> controls = scaledControls(si, units);
    Shot shot = shoot(ctx, controls, false);
    if (!shot.ok)
        return false;
    start.controls = std::move(controls);
    start.shot = std::move(shot);
    start.scales.clear();
    for (const BurnControl& c : start.controls)
        start.scales.push_back(c.pitchTimeScale);
    start.failure.clear();
    result.start = "warm";
    return true;
}

} // namespace perigee::design
