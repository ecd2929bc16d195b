// libFuzzer harness: designDeparture (the finite-burn optimum) on arbitrary doubles: the
// problem, the body radius, C3 from below -mu/R to past 200 mu/R, N 0-7, the floor, a
// required total time or a cap on it, an apogee cap (past the sphere of influence too, which
// must throw), a burn-time cap and the steering order. An Ok design keeps every cap. Each call ends in a perigee::Error, a Status
// with a reason, or an Ok design that passes the physics below; anything else aborts. The
// evaluation budget is capped at 2e6 right-hand sides so that every input stays bounded
// (about a second under ASan): a slow input is a hang, not honest work.

#include "fuzz_input.h"
#include "fuzz_problem.h"

#include "perigee/base/error.h"
#include "perigee/design/design.h"

#include <cmath>
#include <cstdint>
#include <string>

using namespace perigee;
using perigee::fuzz::fail;

namespace {

// Every cap an Ok design was given holds on its report (limits::designConstraintTolerance).
void checkCaps(const DesignOptions& o, const DesignResult& r)
{
    const double tol = 1.0 + limits::designConstraintTolerance;
    if (o.maxTotalTime && !(r.totalTime <= *o.maxTotalTime * tol))
        fail("design: Ok past --max-total-time");
    for (const DesignedBurn& b : r.burns) {
        if (o.maxBurnTime && !(b.burnTime <= *o.maxBurnTime * tol))
            fail("design: Ok past --max-burn-time");
        if (o.maxApogeeAltitude && b.index < r.burnCount && !(b.apogeeAltitude && *b.apogeeAltitude <= *o.maxApogeeAltitude * tol + 1e-6))
            fail("design: Ok past --max-apogee");
    }
    if (!(r.kktResidual <= limits::maxDesignKktResidual))
        fail("design: Ok past the KKT limit");
}

void checkDesign(const EscapeProblem& p, int burns, bool timeOpen, const DesignResult& r)
{
    for (double x : {r.gravityLoss, r.propellantFraction, r.totalTime, r.kktResidual, r.totalImpulse})
        if (!std::isfinite(x))
            fail("design: a non-finite total");
    if (!r.ok()) {
        if (r.reason.empty())
            fail("design: a failed status without a reason");
        return;
    }
    if (static_cast<int>(r.burns.size()) != burns)
        fail("design: Ok with the wrong number of burns");
    // Rocket equation: the burns deliver c ln(m0/mf) = Delta-V_I + loss, and 1 - mf/m0 is the
    // propellant fraction; Delta-V_I by vis-viva.
    const double v0 = std::sqrt(p.gravitationalParameter / p.parkingRadius);
    const double dvi = std::sqrt(2.0 * v0 * v0 + r.c3) - v0;
    if (!(std::abs(r.totalImpulse - dvi) <= 1e-9 * dvi))
        fail("design: Delta-V_I is not sqrt(VE^2 + C3) - V0");
    double delivered = 0.0;
    for (const DesignedBurn& b : r.burns) {
        for (double x : {b.ignitionTime, b.burnTime, b.deliveredDv, b.gravityLoss, b.perigeeRadius, b.minPerigeeAltitude})
            if (!std::isfinite(x))
                fail("design: a non-finite burn value");
        if (!(b.burnTime > 0.0))
            fail("design: a burn of no length");
        if (b.minPerigeeAltitude < r.perigeeFloorAltitude - 1e-6 * p.parkingRadius)
            fail("design: Ok below the perigee floor");
        delivered += b.deliveredDv;
    }
    if (!(std::abs(delivered - (dvi + r.gravityLoss)) <= 1e-8 * (delivered + 1.0)))
        fail("design: the burns do not deliver Delta-V_I + loss");
    if (!(std::abs(r.propellantFraction + std::expm1(-delivered / p.exhaustVelocity())) <= 1e-9))
        fail("design: the propellant fraction is not the rocket equation's");
    // The baseline is time-open: a required total time may cost more than it.
    if (timeOpen && r.tangentLoss && r.tangentRespectsFloor && r.tangentRespectsCaps && !(r.gravityLoss <= *r.tangentLoss * (1.0 + 1e-9) + 1e-9))
        fail("design: worse than the tangent baseline");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    fuzz::FuzzInput in(data, size);
    const std::uint8_t op = in.byte();
    EscapeProblem p = fuzz::fuzzProblem(in);
    p.bodyRadius = (op & 0x01) ? p.parkingRadius * in.number(0.0, 1.0, false) : 0.0;
    const double muOverR = p.gravitationalParameter / p.parkingRadius;
    const double c3 = (std::isfinite(muOverR) ? muOverR : 1.0) * in.number(-1.2, 210.0, false);
    const int burns = in.integer(1, 6);
    DesignOptions options;
    options.maxFunctionEvaluations = 2'000'000;
    if (op & 0x02)
        options.perigeeFloorAltitude = (p.parkingRadius - p.bodyRadius) * in.number(0.0, 1.1, false);
    if (op & 0x04)
        options.totalTime = in.number(1.0, 1e7);
    if (op & 0x08)
        options.steeringOrder = in.integer(0, limits::maxSteeringOrder);
    if (op & 0x10)
        p.sphereOfInfluence = p.parkingRadius * in.number(0.5, 1e4, false);
    if (op & 0x20)
        options.maxApogeeAltitude = p.parkingRadius * in.number(0.5, 2e4, false) - p.bodyRadius;
    if ((op & 0x40) && !options.totalTime)
        options.maxTotalTime = in.number(1.0, 1e7);
    if (op & 0x80)
        options.maxBurnTime = in.number(1.0, 1e6);
    // A bound C3 given as its apogee (r_a = -2 mu/C3 - R), which the last burn cuts off on.
    const bool asApogee = c3 < 0.0 && in.integer(0, 1) == 1;
    fuzz::context() = "design op mu R F/W Isp bodyR C3 N apogee: " +
                      fuzz::describe(op, p.gravitationalParameter, p.parkingRadius, p.thrustToWeight, p.specificImpulse,
                                     p.bodyRadius, c3, burns, asApogee ? 1 : 0);
    try {
        const Target target = asApogee ? Target::fromApogeeRadius(p, -2.0 * p.gravitationalParameter / c3 - p.parkingRadius)
                                       : Target::fromC3(c3);
        const DesignResult r = designDeparture(p, target, burns, options);
        checkDesign(p, burns, !options.totalTime, r);
        if (r.ok())
            checkCaps(options, r);
        // The flown apogee is the target's, to the cut-off event's precision.
        if (r.ok() && target.apogeeRadius() &&
            !(r.finalOrbit && std::abs(r.finalOrbit->apogeeRadius - *target.apogeeRadius()) <= 1e-5 * *target.apogeeRadius()))
            fail("design: Ok with an apogee target, but the flown apogee is not the target's");
    } catch (const perigee::Error&) {
    }
    return 0;
}
