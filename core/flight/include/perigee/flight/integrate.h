#pragma once
// Internal to perigee::core: "integrate until an event, observe on the way", in odeint's shape:
// the caller passes the stepper, the system (right-hand side) and the observer apart. Adaptive
// (integrateUntilEvent): a dense-output stepper, initialised at its start, stepped until an
// event function crosses zero from below or to a time limit, the crossing located with TOMS 748
// on the dense output, so that the event costs no extra right-hand-side evaluations. Fixed grid
// (integrateOnGrid, integrateOnGridUntilEvent): an explicit stepper on the caller's grid, the
// event's step length its root, so that the flight is a smooth map of its inputs.

#include <boost/math/tools/roots.hpp>

#include <cstdint>

namespace perigee::detail {

enum class Stop {
    Event,   // event(x) reached 0 from below at `time`
    Limit,   // the time limit came first
    Aborted, // abort() returned true before a step
};

// Where it stopped; the state there is the stepper's calc_state(time) (not computed here: not
// every caller needs it).
struct UntilEvent {
    Stop stop = Stop::Limit;
    double time = 0.0;
};

// When an event counts: `Reached`, at the first step ending with event(x) >= 0; `FromBelow`,
// only on a step from event < 0 to event >= 0 (a crossing, so a start at or above zero does
// not count). `FromBelowAtStep` is FromBelow without locating the root: it stops at the
// step's end (time = the step's end, and observe sees the whole step).
enum class Crossing { Reached, FromBelow, FromBelowAtStep };

// No event: run to the limit.
struct NoEvent {
    template <class State>
    double operator()(const State&) const
    {
        return -1.0;
    }
};

// `system` counting its calls into `evaluations`, for the budget checks of the callers.
template <class System>
auto counted(const System& system, long& evaluations)
{
    return [&system, &evaluations](const auto& x, auto& dxdt, double t) {
        ++evaluations;
        system(x, dxdt, t);
    };
}

// Steps `stepper` (a dense-output stepper, initialised) with `system` until the event counts
// (see Crossing) or t >= limit. After each step, observe(tOld, upTo, stepper) may sample the
// dense output on [tOld, upTo] (upTo is the event or limit time on the last step). Before each
// step, abort() returning true stops (at the stepper's current time).
template <class State, Crossing crossing = Crossing::Reached, class Stepper, class System, class Event, class Observe,
          class Abort>
UntilEvent integrateUntilEvent(Stepper& stepper, System&& system, double limit, Event&& event, Observe&& observe,
                                      Abort&& abort)
{
    UntilEvent out;
    State probe{};
    double previousGap = event(stepper.current_state());
    while (true) {
        if (abort()) {
            out.stop = Stop::Aborted;
            out.time = stepper.current_time();
            return out;
        }
        const auto [tOld, tNew] = stepper.do_step(system);
        const double gap = event(stepper.current_state());
        double end = -1.0;
        const bool counts = gap >= 0.0 && (crossing == Crossing::Reached || previousGap < 0.0);
        if (counts && crossing == Crossing::FromBelowAtStep) {
            end = tNew;
            out.stop = Stop::Event;
        } else if (counts) {
            auto g = [&](double t) {
                stepper.calc_state(t, probe);
                return event(probe);
            };
            std::uintmax_t iterations = 60;
            const auto bracket = boost::math::tools::toms748_solve(g, tOld, tNew, previousGap, gap,
                                                                   boost::math::tools::eps_tolerance<double>(50), iterations);
            end = 0.5 * (bracket.first + bracket.second);
            out.stop = Stop::Event;
        } else if (tNew >= limit) {
            end = limit;
            out.stop = Stop::Limit;
        }
        observe(tOld, end >= 0.0 ? end : tNew, stepper);
        if (end >= 0.0) {
            out.time = end;
            return out;
        }
        previousGap = gap;
    }
}

} // namespace perigee::detail

namespace perigee::detail {

// Fixed-grid counterparts of integrateUntilEvent, for an explicit stepper in odeint's shape
// (do_step(system, x, t, dt)) whose steps do not adapt: the flight is then a smooth map of its
// inputs, which finite-difference gradients need. charge() is called before every step
// (probes included) and stops the flight by throwing.

// Steps x from t0 through the grid times timeAt(1..n) (timeAt(n) the end); observe(t, x)
// after each step. Returns the end time.
template <class Stepper, class System, class State, class TimeAt, class Observe, class Charge>
double integrateOnGrid(Stepper& stepper, System&& system, State& x, double t0, long n, TimeAt&& timeAt, Observe&& observe,
                       Charge&& charge)
{
    double previous = t0;
    for (long i = 1; i <= n; ++i) {
        charge();
        const double next = timeAt(i);
        stepper.do_step(system, x, previous, next - previous);
        previous = next;
        observe(next, x);
    }
    return previous;
}

// Steps x from t of stepFor(x, t) each until event(x) >= 0; the last step's length is the root
// of event(step(x, dt)) = 0 (TOMS 748), smooth in the inputs too. Stops at the limit when
// stepFor returns no positive step. `gap` is event(x) at the start (< 0). observe(t, x) after
// each step.
template <class Stepper, class System, class State, class StepFor, class Event, class Observe, class Charge>
UntilEvent integrateOnGridUntilEvent(Stepper& stepper, System&& system, State& x, double t, double gap, StepFor&& stepFor,
                                     Event&& event, Observe&& observe, Charge&& charge)
{
    while (true) {
        charge();
        const double step = stepFor(x, t);
        if (!(step > 0.0))
            return {Stop::Limit, t};
        State next = x;
        stepper.do_step(system, next, t, step);
        const double nextGap = event(next);
        if (nextGap >= 0.0) {
            auto f = [&](double dt) {
                charge();
                State probe = x;
                stepper.do_step(system, probe, t, dt);
                return event(probe);
            };
            std::uintmax_t iterations = 60;
            const auto root = boost::math::tools::toms748_solve(f, 0.0, step, gap, nextGap,
                                                                boost::math::tools::eps_tolerance<double>(52), iterations);
            const double dt = 0.5 * (root.first + root.second);
            stepper.do_step(system, x, t, dt);
            t += dt;
            observe(t, x);
            return {Stop::Event, t};
        }
        x = next;
        t += step;
        observe(t, x);
        gap = nextGap;
    }
}

} // namespace perigee::detail
