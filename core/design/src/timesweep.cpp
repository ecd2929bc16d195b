#include "perigee/design/timesweep.h"

#include "perigee/base/error.h"
#include "perigee/base/limits.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>

namespace perigee {

namespace {

// SLSQP iterations of a swept design with no shorter-time design to start from: the shortest
// times, near the least time N burns can make, where a cold start either converges within
// ~110 iterations (N = 3..6 on Earth) or stalls for 600 (three restarts). Cut at 200, the stall
// costs a third.
constexpr int kColdIterations = 200;
// Relative loss differences below this are the optimiser's (optimizerTolerance 1e-9 on each
// step, KKT residuals to 3e-4 at N = 3..6).
constexpr double kLossTolerance = 1e-6;

void checkTimes(const DesignOptions& options, int minBurns, int maxBurns, const std::vector<double>& times)
{
    if (options.totalTime || options.maxTotalTime)
        throw Error("designTimeSweep sets the total time itself: " + Reason(Setting::TotalTime) + " and " +
                    Reason(Setting::MaxTotalTime) + " must be unset");
    requireInRange("minBurns", minBurns, limits::minBurns, limits::maxBurns);
    requireInRange("maxBurns", maxBurns, minBurns, limits::maxBurns);
    for (std::size_t k = 0; k < times.size(); ++k) {
        requireAbove("the swept total time (" + Reason(Setting::TimeSweep) + ")", times[k], 0.0, limits::maxDuration, Quantity::Hours);
        if (k > 0 && !(times[k] > times[k - 1]))
            throw Error("the swept total times (" + Reason(Setting::TimeSweep) + ") must increase: " +
                        significant(times[k], Quantity::Hours, 6) + " follows " + significant(times[k - 1], Quantity::Hours, 6));
    }
}

DesignTradeoffPoint pointOf(const DesignResult& d, double time, bool timeOpen)
{
    return {d.burnCount, time, d.ok() ? std::optional(d.gravityLoss) : std::nullopt, d.status, timeOpen};
}


class Sweeper {
public:
    Sweeper(const EscapeProblem& problem, const Target& target, const DesignOptions& options, const std::vector<double>& times,
            const DesignProgress& progress, int total)
        : m_problem(problem), m_target(target), m_options(options), m_times(times), m_progress(progress), m_total(total)
    {
    }

    // N's chain up the time axis; false when the progress callback stopped it. Each time starts
    // from the next shorter time's ok design, which meets the longer cap too (`designs` is
    // sized once: `from` points into it).
    bool chain(int burns, DesignTimeSweep& out)
    {
        out.burns = burns;
        out.open = designDeparture(m_problem, m_target, burns, m_options);
        if (!tick())
            return false;
        out.designs.assign(m_times.size(), out.open);
        const DesignResult* from = nullptr;
        for (std::size_t k = 0; k < m_times.size(); ++k) {
            if (out.open.ok() && m_times[k] >= out.open.totalTime)
                break;
            out.designs[k] = designAt(burns, m_times[k], from);
            if (!tick())
                return false;
            if (out.designs[k].ok())
                from = &out.designs[k];
        }
        return true;
    }

    // After every chain, in N order (`fewer`: N - 1's): the warm designs that lose more than
    // N - 1's are redone cold, the chain repaired, the points listed.
    bool reconcile(const DesignTimeSweep* fewer, DesignTimeSweep& out)
    {
        for (std::size_t k = 0; fewer && k < m_times.size(); ++k) {
            DesignResult& d = out.designs[k];
            if (d.start != "warm" || beats(d, fewer->designs[k]))
                continue;
            d = better(std::move(d), designAt(out.burns, m_times[k], nullptr));
            if (!tick())
                return false;
        }
        if (!repair(out))
            return false;
        for (std::size_t k = 0; k < m_times.size(); ++k)
            out.points.push_back(pointOf(out.designs[k], m_times[k], false));
        out.points.push_back(pointOf(out.open, out.open.totalTime, true));
        return true;
    }

private:
    // N burns can fly N - 1's design with one burn of next to nothing, so an N-burn design
    // that loses more than N - 1's within the same time sits on a poorer local optimum (the
    // warm start's, typically N - 1's design continued with a vanishing burn).
    static bool beats(const DesignResult& d, const DesignResult& fewer)
    {
        return !fewer.ok() || (d.ok() && d.gravityLoss <= fewer.gravityLoss * (1.0 + kLossTolerance));
    }

    static DesignResult better(DesignResult a, DesignResult b)
    {
        return b.ok() && (!a.ok() || b.gravityLoss < a.gravityLoss) ? std::move(b) : std::move(a);
    }

    // From a shorter time's ok design; cold where there is none, or where that does not end ok.
    DesignResult designAt(int burns, double time, const DesignResult* from) const
    {
        DesignOptions capped = m_options;
        capped.maxTotalTime = time;
        if (from) {
            DesignResult warm = designDepartureFrom(m_problem, m_target, *from, capped);
            if (warm.ok())
                return warm;
        }
        capped.maxIterations = std::min(capped.maxIterations, kColdIterations);
        return designDeparture(m_problem, m_target, burns, capped);
    }

    // A design within a shorter time meets every longer one: where it loses less than the
    // longer time's design (a poorer local optimum), that one is redone from it and the better
    // kept, up the time axis and on to the time-open design.
    bool repair(DesignTimeSweep& out)
    {
        for (std::size_t k = 1; k <= m_times.size(); ++k) {
            const DesignResult& shorter = out.designs[k - 1];
            DesignResult& d = k < m_times.size() ? out.designs[k] : out.open;
            if (!shorter.ok() || (d.ok() && !(shorter.gravityLoss < d.gravityLoss)))
                continue;
            DesignOptions options = m_options;
            if (k < m_times.size())
                options.maxTotalTime = m_times[k];
            DesignResult again = designDepartureFrom(m_problem, m_target, shorter, options);
            d = again.ok() && again.gravityLoss < shorter.gravityLoss ? std::move(again) : shorter;
            if (!tick())
                return false;
        }
        return true;
    }

    // Counts a design; false once the progress callback said stop (for every chain).
    bool tick()
    {
        const int done = ++m_done;
        if (m_stopped)
            return false;
        std::lock_guard lock(m_mutex);
        if (m_progress && !m_progress(std::min(done, m_total), m_total))
            m_stopped = true;
        return !m_stopped;
    }

    const EscapeProblem& m_problem;
    const Target& m_target;
    const DesignOptions& m_options;
    const std::vector<double>& m_times;
    const DesignProgress& m_progress;
    int m_total = 0;
    std::atomic<int> m_done = 0;
    std::atomic<bool> m_stopped = false;
    std::mutex m_mutex; // one progress call at a time
};

} // namespace

std::vector<DesignTimeSweep> designTimeSweep(const EscapeProblem& problem, const Target& target, const DesignOptions& options,
                                             int minBurns, int maxBurns, const std::vector<double>& times,
                                             const DesignProgress& progress, const TaskRunner& runner)
{
    checkTimes(options, minBurns, maxBurns, times);
    const int count = maxBurns - minBurns + 1;
    const int total = count * (static_cast<int>(times.size()) + 1);
    Sweeper sweeper(problem, target, options, times, progress, total);
    std::vector<DesignTimeSweep> chains(static_cast<std::size_t>(count));
    std::vector<char> done(chains.size(), 0);
    std::vector<std::exception_ptr> errors(chains.size());
    // Largest N first: the chains of most burns take longest.
    std::vector<std::function<void()>> tasks;
    for (int i = count - 1; i >= 0; --i)
        tasks.emplace_back([&, i] {
            try {
                done[i] = sweeper.chain(minBurns + i, chains[i]);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        });
    if (runner)
        runner(tasks);
    else
        for (const auto& task : tasks)
            task();
    for (const std::exception_ptr& e : errors)
        if (e)
            std::rethrow_exception(e);
    std::vector<DesignTimeSweep> out;
    for (std::size_t i = 0; i < chains.size() && done[i]; ++i) {
        if (!sweeper.reconcile(out.empty() ? nullptr : &out.back(), chains[i]))
            break;
        out.push_back(std::move(chains[i]));
    }
    return out;
}

std::optional<DesignBest> bestOf(const EscapeProblem& problem, const Target& target, const DesignOptions& options,
                                 const std::vector<DesignResult>& designs)
{
    const DesignResult* best = nullptr;
    for (const DesignResult& d : designs)
        if (d.ok() && (!best || d.gravityLoss < best->gravityLoss))
            best = &d;
    if (!best)
        return std::nullopt;
    DesignBest out{best->burnCount, best->gravityLoss, best->totalTime, std::nullopt};
    if (best->burnCount < limits::maxDesignBurns) {
        DesignOptions open = options;
        open.maxTotalTime.reset();
        DesignResult next = designDeparture(problem, target, best->burnCount + 1, open);
        if (next.ok() && next.gravityLoss < best->gravityLoss)
            out.next = std::move(next);
    }
    return out;
}

DesignChoice designBestWithin(const EscapeProblem& problem, const Target& target, const DesignOptions& options, int minBurns,
                              int maxBurns, const DesignProgress& progress)
{
    if (!options.maxTotalTime)
        throw Error("designBestWithin needs options.maxTotalTime (--max-total-time): the time the best N must meet");
    requireInRange("minBurns", minBurns, limits::minBurns, limits::maxBurns);
    requireInRange("maxBurns", maxBurns, minBurns, limits::maxBurns);
    DesignChoice out;
    const int total = maxBurns - minBurns + 2;
    for (int n = minBurns; n <= maxBurns; ++n) {
        out.designs.push_back(designDeparture(problem, target, n, options));
        if (progress && !progress(n - minBurns + 1, total))
            return out;
    }
    out.best = bestOf(problem, target, options, out.designs);
    if (progress)
        progress(total, total);
    return out;
}

} // namespace perigee
