// libFuzzer harness: verifySchedule (finite-burn integration) and the Copps estimator, its
// integrated "actual" burn and the Delta-v-remaining meter, on arbitrary doubles. Each call
// ends in a result that passes invariants.h, a Status/usable flag with a reason, or a
// perigee::Error; anything else aborts.

#include "fuzz_input.h"
#include "fuzz_problem.h"
#include "invariants.h"

#include "perigee/base/error.h"
#include "perigee/copps/copps.h"
#include "perigee/singleton/model.h"
#include "perigee/singleton/solver.h"
#include "perigee/singleton/verify.h"

#include <cstdint>
#include <vector>

using namespace perigee;
using namespace perigee::checks;
using perigee::fuzz::check;
using perigee::fuzz::fail;

namespace {

void verifyCase(fuzz::FuzzInput& in, std::uint8_t op)
{
    const EscapeProblem p = fuzz::fuzzProblem(in);
    PropagationOptions options;
    options.steering = static_cast<SteeringLaw>(in.byte() % 3);
    options.relativeTolerance = in.number(1e-14, 1e-3);
    options.absoluteTolerance = (op & 0x40) ? in.number(1e-14, 1e-3) : 0.0;
    options.samplesPerBurn = in.integer(0, 200);
    options.samplesPerCoast = in.integer(0, 200);
    options.sampleCoasts = (op & 0x20) != 0;
    Schedule schedule;
    if (op & 0x80) {
        // An arbitrary impulse list: verify must cope with schedules no solver made.
        const int n = 1 + in.byte() % 8;
        std::vector<double> impulses;
        const double v0 = std::sqrt(p.gravitationalParameter / p.parkingRadius);
        for (int k = 0; k < n; ++k)
            impulses.push_back((std::isfinite(v0) ? v0 : 1.0) * in.number(1e-6, 2.0));
        p.validate();
        schedule = evaluateSchedule(p, impulses, 0.0);
    } else {
        const double c3 = fuzz::fuzzTargetC3(in, p);
        const int burns = 1 + in.byte() % 10;
        const ScheduleResult r = solveForTarget(p, Target::fromC3(c3), burns);
        if (!r.schedule)
            return;
        schedule = *r.schedule;
    }
    fuzz::context() = "verify mu R F/W Isp law rtol atol impulses: " +
                      fuzz::describe(p.gravitationalParameter, p.parkingRadius, p.thrustToWeight, p.specificImpulse,
                                     static_cast<int>(options.steering), options.relativeTolerance, options.absoluteTolerance);
    for (const Burn& b : schedule.burns)
        fuzz::context() += fuzz::describe(b.impulse);
    long samples = 0;
    const VerificationResult v = verifySchedule(p, schedule, options, [&](const TrajectorySample& s) {
        ++samples;
        if (!s.position.allFinite() || !s.velocity.allFinite() || !std::isfinite(s.time) || !std::isfinite(s.massFraction))
            fail("verify: non-finite trajectory sample");
    });
    check(checkVerification(p, schedule, v));
}

void coppsCase(fuzz::FuzzInput& in, std::uint8_t op)
{
    CoppsInput c;
    const double speed = in.number(1e-3, 1e5);
    const double accel = in.number(1e-4, 1e3);
    for (int i = 0; i < 3; ++i)
        c.velocityToBeGained[i] = speed * in.number(-1.0, 1.0, false);
    const double bScale = in.number(1e-6, 10.0) * accel;
    for (int i = 0; i < 3; ++i)
        c.bVector[i] = (op & 0x80) ? 0.0 : bScale * in.number(-1.0, 1.0, false);
    c.massTimeConstant = in.number(1.0, 1e5);
    c.thrustAcceleration = accel;
    fuzz::context() = "copps vg b tau aT: " + fuzz::describe(c.velocityToBeGained[0], c.velocityToBeGained[1], c.velocityToBeGained[2],
                                                              c.bVector[0], c.bVector[1], c.bVector[2], c.massTimeConstant,
                                                              c.thrustAcceleration);
    const CoppsEstimate e = estimateTimeToGo(c);
    check(checkCopps(c, e));
    if (op & 0x40) {
        const CoppsIntegrated r = integrateCoppsBurn(c);
        check(checkCoppsIntegrated(c, r));
        if (op & 0x20) {
            const std::vector<MeterSample> meter = deltaVRemainingMeter(c, in.integer(2, 64));
            for (const MeterSample& m : meter)
                for (double x : {m.time, m.estimatedTimeToGo, m.trueTimeToGo, m.estimatedDeltaV, m.trueDeltaV, m.velocityToBeGained})
                    if (!std::isfinite(x))
                        fail("copps meter: non-finite sample");
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    fuzz::FuzzInput in(data, size);
    const std::uint8_t op = in.byte();
    try {
        if (op % 2 == 0)
            verifyCase(in, op);
        else
            coppsCase(in, op);
    } catch (const perigee::Error&) {
    }
    return 0;
}
