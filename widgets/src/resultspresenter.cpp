#include "perigee/widgets/resultspresenter.h"

#include "perigee/widgets/plotstyle.h"

#include <QCoreApplication>

namespace perigee::widgets {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("ResultsPresenter", text); }
} // namespace

ViewPlan ResultsPresenter::planResults(const model::WorkbenchResults& r, const std::optional<model::WorkbenchResults>& lastValid)
{
    ViewPlan plan;
    const bool ok = r.scheduleOk;
    const bool lastSchedule = lastValid && lastValid->schedule.schedule;

    // With no valid schedule the schedule chart and the orbit view keep the last valid one,
    // dimmed, and are emptied when there is none.
    plan.schedule = ok ? Source::Current : lastValid ? Source::Unchanged : Source::Nothing;
    plan.scheduleStale = !ok;

    // The current family, else (no curve reaches the target) the last valid settings'; the
    // point of the current schedule, else of the last valid one.
    plan.tradeoffFamily = r.inputsValid && !r.tradeoff.curves.empty()         ? Source::Current
                          : lastValid && !lastValid->tradeoff.curves.empty() ? Source::LastValid
                                                                              : Source::Nothing;
    plan.tradeoffPoint = ok ? Source::Current : lastSchedule ? Source::LastValid : Source::Nothing;
    plan.tradeoffStale = !r.inputsValid || r.tradeoff.curves.empty() || !ok;

    planFamilies(r, plan);

    // The integration of new inputs comes from the worker: until then the chart is dimmed.
    // With no valid schedule it shows the last valid settings' integration, or nothing when
    // theirs did not finish: never an older setting's.
    plan.verificationStale = true;
    if (!ok) {
        const bool integrated = lastValid && lastValid->verificationDone && !lastValid->verification.empty();
        if (integrated && m_shownVerification != lastValid->generation) {
            plan.verification = Source::LastValid;
            m_shownVerification = lastValid->generation;
            m_verificationEmptied = false;
        } else if (!integrated && !m_verificationEmptied) {
            plan.verification = Source::Nothing;
            m_shownVerification.reset();
            m_verificationEmptied = true;
        }
    }

    plan.copps = ok ? Source::Current : lastSchedule ? Source::LastValid : Source::Nothing;
    plan.coppsStale = !ok;
    return plan;
}

ViewPlan ResultsPresenter::planBackground(const model::WorkbenchResults& r)
{
    ViewPlan plan;
    plan.trajectory = r.scheduleOk && !r.trajectory.empty();
    if (r.tradeoffFine && !r.tradeoff.curves.empty()) {
        plan.tradeoffFamily = Source::Current;
        if (r.scheduleOk)
            plan.tradeoffPoint = Source::Current;
    }
    planFamilies(r, plan);
    if (r.scheduleOk && !r.verification.empty()) {
        plan.verification = Source::Current;
        plan.verificationStale = false;
        m_shownVerification = r.generation;
        m_verificationEmptied = false;
    }
    return plan;
}

void ResultsPresenter::planFamilies(const model::WorkbenchResults& r, ViewPlan& plan)
{
    // The scan depends on the problem only: drawn when it arrives, kept while it stays.
    if (r.families && r.families != m_shownFamilies)
        plan.families = r.families;
    m_shownFamilies = r.families;
    plan.familiesStale = !r.inputsValid || !r.families;
}

TradeoffPick pickTradeoffPoint(const io::WorkbenchSettings& current, int burns, double lambda)
{
    TradeoffPick pick{current, {}};
    io::WorkbenchSettings& next = pick.settings;
    next.burns = burns;
    if (next.mode != io::ScheduleMode::FixedTransferTime) {
        next.mode = lambda == 0.0 ? io::ScheduleMode::TimeOpen : io::ScheduleMode::FixedLambda;
        if (lambda != 0.0)
            next.lambda = lambda;
    }
    if (next.mode != current.mode)
        pick.message = next.mode == io::ScheduleMode::FixedLambda
                           ? tr("Selected N = %1 at \u03BB = %2: fixed-\u03BB mode")
                                 .arg(burns)
                                 .arg(plotstyle::quantity(lambda, next.units, Quantity::Lambda, 0))
                           : tr("Selected N = %1 at \u03BB = 0: time-open mode").arg(burns);
    return pick;
}

} // namespace perigee::widgets
