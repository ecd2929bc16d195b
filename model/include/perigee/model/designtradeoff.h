#pragma once

#include "perigee/base/problem.h"
#include "perigee/design/design.h"
#include "perigee/design/timesweep.h"
#include "perigee/model/backgroundjob.h"

#include <QObject>
#include <QString>

#include <optional>
#include <vector>

namespace perigee::model {

// What the loss-against-total-time view asks core: the tradeoff of N = minBurns..maxBurns at
// `times` allowed total times sweepTime k / times, k = 1..times, plus each time-open design
// (designTimeSweep), and the best N within requiredTime (designBestWithin, the question
// `perigee-cli design --max-total-time H --best` asks). SI: s.
struct DesignTradeoffRequest {
    EscapeProblem problem;
    Target target = Target::fromC3(0.0);
    int minBurns = 1;
    int maxBurns = 6;
    double sweepTime = 48.0 * 3600.0;
    int times = 12;
    double requiredTime = 24.0 * 3600.0;
    DesignOptions options;      // the CLI's defaults: the same answer as perigee-cli design

    std::vector<double> sweptTimes() const;
    // Everything but requiredTime: the sweep a request shares with another.
    bool sameSweep(const DesignTradeoffRequest& other) const;
    bool operator==(const DesignTradeoffRequest&) const = default;
};

struct DesignTradeoffResult {
    std::vector<DesignTimeSweep> sweep; // one per N, minBurns first
    DesignChoice choice;                // within requiredTime
};

// The view's computation, on the calling thread: the sweep (unless `cached` holds it), then the
// best N. `progress` as designTimeSweep's (false stops; the result is then incomplete).
DesignTradeoffResult computeDesignTradeoff(const DesignTradeoffRequest& request, const DesignProgress& progress = {},
                                           const std::vector<DesignTimeSweep>* cached = nullptr);

// Runs computeDesignTradeoff as a BackgroundJob. A new request cancels the running one; a
// cancelled request's result is never delivered. A request that differs from the last
// finished one only in its required time reuses that sweep.
class DesignTradeoff : public QObject {
    Q_OBJECT
public:
    explicit DesignTradeoff(QObject* parent = nullptr);
    ~DesignTradeoff() override;

    // Starts `request`, unless it equals the current one and that one is running or done.
    void start(const DesignTradeoffRequest& request);
    void cancel();
    bool isRunning() const { return m_job.isRunning(); }
    bool isLive() const { return m_hasRequest && !m_cancelled; }
    bool hasRequest() const { return m_hasRequest; }
    const DesignTradeoffRequest& request() const { return m_request; }
    // The result of request(), once finished (none before, or after a cancel).
    const std::optional<DesignTradeoffResult>& result() const { return m_result; }
    // The last finished result, whatever its request (shown dimmed while the next is computed).
    const std::optional<DesignTradeoffResult>& lastResult() const { return m_last; }
    const DesignTradeoffRequest& lastRequest() const { return m_lastRequest; }
    bool waitForFinished(int timeoutMs = 120000);

signals:
    void started();
    void progress(int done, int total, const QString& what);
    void finished();
    void cancelled();

private:
    DesignTradeoffRequest m_request;
    bool m_hasRequest = false;
    bool m_cancelled = false;
    std::optional<DesignTradeoffResult> m_result;
    std::optional<DesignTradeoffResult> m_last;
    DesignTradeoffRequest m_lastRequest;
    BackgroundJob<DesignTradeoffResult> m_job{this};
};

} // namespace perigee::model
