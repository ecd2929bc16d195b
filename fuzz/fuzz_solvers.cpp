// libFuzzer harness: the schedule solvers (solveForTarget, solveForTransferTime,
// bestForTransferTime, traceTradeoff, solveOptimum, familyRange, transferTimeRange) on
// arbitrary doubles, for targets of either sign of C3. Each call ends in a result that passes the physics checks of
// invariants.h, a Status with a reason, or a perigee::Error; anything else aborts.

#include "fuzz_input.h"
#include "fuzz_problem.h"
#include "invariants.h"

#include "perigee/base/error.h"
#include "perigee/singleton/optimum.h"
#include "perigee/singleton/solver.h"
#include "perigee/singleton/tradeoff.h"

#include <algorithm>
#include <climits>
#include <cstdint>

using namespace perigee;
using namespace perigee::checks;
using perigee::fuzz::check;
using perigee::fuzz::fail;

namespace {

// lo + span, saturated to int (the fuzzer draws any int now and then).
int upTo(int lo, int span)
{
    return static_cast<int>(std::clamp<long long>(static_cast<long long>(lo) + span, INT_MIN, INT_MAX));
}

void run(fuzz::FuzzInput& in)
{
    const std::uint8_t op = in.byte();
    const EscapeProblem p = fuzz::fuzzProblem(in);
    const double c3 = fuzz::fuzzTargetC3(in, p);
    const Target target = Target::fromC3(c3);
    const int burns = in.integer(1, 40);
    const double tbMax = std::sqrt(std::pow(p.parkingRadius, 3) / p.gravitationalParameter);
    const double periodScale = std::isfinite(tbMax) && tbMax > 0.0 ? tbMax : 1.0;
    fuzz::context() = "op " + std::to_string(op % 7) + " mu R F/W Isp C3 N: " +
                      fuzz::describe(p.gravitationalParameter, p.parkingRadius, p.thrustToWeight, p.specificImpulse, c3, burns);
    switch (op % 7) {
    case 0: {
        const double lambda = (op & 0x80) ? in.number(-1e9, 1e9, false) : 0.0;
        const ScheduleResult r = solveForTarget(p, target, burns, lambda);
        check(checkScheduleResultForC3(p, r, c3, burns, &lambda));
        break;
    }
    case 1: {
        const double t = periodScale * in.number(1e-3, 1e4);
        const ScheduleResult r = solveForTransferTime(p, target, burns, t);
        check(checkScheduleResultForC3(p, r, c3, burns, nullptr, t));
        break;
    }
    case 2: {
        const double t = periodScale * in.number(1e-3, 1e4);
        const int lo = in.integer(1, 12);
        const int hi = upTo(lo, in.integer(0, 12));
        const BestResult b = bestForTransferTime(p, target, t, lo, hi);
        check(checkBestForC3(p, b, c3, t, lo, hi));
        break;
    }
    case 3: {
        const int lo = in.integer(1, 12);
        const int hi = upTo(lo, in.integer(0, 6));
        int points = in.integer(2, 60);
        // A valid request's work grows as curves x points (a 175 x 23 000 family takes minutes
        // of honest work): keep valid requests to 20 000 points so that a timeout means a hang.
        const long long curves = static_cast<long long>(hi) - lo + 1;
        if (points >= 2 && lo >= 1 && curves >= 1 && hi <= limits::maxBurns && curves * points > 20000)
            points = static_cast<int>(std::max(2LL, 20000 / curves));
        const TradeoffFamily f = traceTradeoff(p, target, lo, hi, points);
        check(checkTradeoff(p, f));
        break;
    }
    case 4: {
        std::optional<double> t;
        if (op & 0x80)
            t = periodScale * in.number(1e-3, 1e4);
        const int n = 1 + (burns > 0 ? (burns - 1) % 12 : 0); // the optimum is an N-dimensional Newton solve
        const OptimumReport r = solveOptimum(p, target, n, t);
        check(checkScheduleResultForC3(p, r.recursion, c3, n));
        check(checkExactForC3(p, r.firstOrder, c3, n, "first-order"));
        check(checkExactForC3(p, r.trueOptimum, c3, n, "true optimum"));
        break;
    }
    case 5: {
        const double lambda = in.number(-1e9, 1e9, false);
        const FamilyRange f = familyRange(p, burns, lambda);
        for (double v : {f.firstImpulseMin, f.firstImpulseMax, f.minVinf, f.maxVinf, f.minC3, f.maxC3})
            if (!std::isfinite(v))
                fail("familyRange: non-finite bound");
        if (f.exists && !(f.minVinf <= f.maxVinf))
            fail("familyRange: minVinf > maxVinf");
        if ((f.exists || f.reachesBound) && !(f.minC3 <= f.maxC3 && f.minC3 > -p.gravitationalParameter / p.parkingRadius))
            fail("familyRange: C3 reach not an interval above -mu/R");
        break;
    }
    default: {
        const TransferTimeRange t = transferTimeRange(p, target, burns);
        if (!std::isfinite(t.minTransferTime) || !std::isfinite(t.firstImpulseMin) || !std::isfinite(t.firstImpulseMax))
            fail("transferTimeRange: non-finite bound");
        break;
    }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    fuzz::FuzzInput in(data, size);
    try {
        run(in);
    } catch (const perigee::Error&) {
        // A broken precondition, reported as the contract says.
    }
    return 0;
}
