#pragma once

#include "perigee/model/workbenchmodel.h"

#include <memory>
#include <optional>

namespace perigee::widgets {

// Where a view takes what it draws from.
enum class Source {
    Unchanged,  // keep what it shows
    Current,    // the model's current results
    LastValid,  // the last results with a valid schedule (shown dimmed)
    Nothing,    // empty it
};

// What each view of the main window draws after one change of the model, and whether it is
// dimmed. A stale flag left empty leaves the view's dimming as it is.
struct ViewPlan {
    Source schedule = Source::Unchanged;       // the schedule chart and the orbit view
    std::optional<bool> scheduleStale;
    bool trajectory = false;                   // the orbit view takes the current trajectory
    Source tradeoffFamily = Source::Unchanged;
    Source tradeoffPoint = Source::Unchanged;  // the current schedule's point on it
    std::optional<bool> tradeoffStale;
    // The families data to draw when it is not what the families chart already shows.
    std::shared_ptr<const FamiliesData> families;
    std::optional<bool> familiesStale;
    Source verification = Source::Unchanged;
    std::optional<bool> verificationStale;
    Source copps = Source::Unchanged;
    std::optional<bool> coppsStale;
};

// Decides what the plots show. With no valid schedule, every plot keeps, dimmed, the last
// valid settings' answer (the model drops that when the problem changes): a function of the
// current and the last valid results only, whatever came between. It remembers what the
// families and verification charts show, so that each draws new data once.
class ResultsPresenter {
public:
    // After WorkbenchModel::resultsChanged.
    ViewPlan planResults(const model::WorkbenchResults& current, const std::optional<model::WorkbenchResults>& lastValid);
    // After WorkbenchModel::backgroundResultsChanged: the worker's fine tradeoff family, the
    // integration and the families scan, all for `current`.
    ViewPlan planBackground(const model::WorkbenchResults& current);

private:
    void planFamilies(const model::WorkbenchResults& current, ViewPlan& plan);

    std::shared_ptr<const FamiliesData> m_shownFamilies;
    // The generation of the results whose integration the verification chart shows; empty
    // when it shows none (emptied, or nothing yet).
    std::optional<quint64> m_shownVerification;
    bool m_verificationEmptied = false;
};

// A click on the tradeoff plot's curve N at lambda: in required-T_s mode it picks N only
// (T_s stays the requirement); otherwise N and lambda, the time-open mode when lambda is 0.
struct TradeoffPick {
    io::WorkbenchSettings settings;
    QString message;  // the status bar's note when the mode changed, else empty
};
TradeoffPick pickTradeoffPoint(const io::WorkbenchSettings& current, int burns, double lambda);

} // namespace perigee::widgets
