#pragma once

#include "perigee/base/problem.h"
#include "perigee/design/design.h"
#include "perigee/model/backgroundjob.h"
#include "perigee/singleton/model.h"
#include "perigee/singleton/verify.h"

#include <QObject>
#include <QString>

#include <map>
#include <optional>
#include <vector>

namespace perigee::model {

// What the loss-against-N sweep designs: one finite-burn optimum (core's designDeparture) per
// N from minBurns to maxBurns, for one problem and target.
struct DesignSweepRequest {
    EscapeProblem problem;
    Target target = Target::fromC3(0.0);
    int minBurns = 1;
    int maxBurns = 10;
    DesignOptions options;      // the workbench's: sweepOptions()

    bool operator==(const DesignSweepRequest&) const = default;
};

// The options the workbench designs N burns with: core's defaults, with a budget of
// max(5e6, 1e6 N) right-hand sides (about 0.3 s per 5e6 here; the thesis case needs 1.5e6 at
// N = 10 and 1.7e7 at N = 24), so a sweep stays within seconds however low F/W is: a burn of
// many revolutions ends NotConverged, saying so, instead. The sweep designs each N with
// request.options, its budget raised to this one's.
DesignOptions sweepOptions(int burns = 0);

// One N of the sweep.
struct DesignSweepPoint {
    int burns = 0;
    DesignResult design;
    std::vector<TrajectorySample> trajectory;   // designedTrajectory, for the orbit view
    // Singleton's time-open schedule for this N (solveForTarget) and core's short-burn check
    // of it: a burn at or over Tb_max = sqrt(R^3/mu) (3.1-11) means Robbins' model fails.
    bool singletonExists = false;
    bool singletonShortBurnOk = false;
    double singletonLongestBurn = 0.0;          // s
    double maxBurnTime = 0.0;                   // s, Tb_max
    std::optional<Schedule> singletonSchedule;  // the schedule itself, where it exists
    Reason error;                               // a broken precondition, as perigee::Error said it
    bool shortBurnBroken() const { return singletonExists && !singletonShortBurnOk; }
};

// Runs the sweep as a BackgroundJob, one N after the other, delivering each point as it is
// designed. A new request cancels the running one; points of a cancelled request are never
// delivered.
class DesignSweep : public QObject {
    Q_OBJECT
public:
    explicit DesignSweep(QObject* parent = nullptr);
    ~DesignSweep() override;

    // Starts designing `request`, unless it equals the current one and that one is running or
    // was done (a cancelled request starts again from scratch).
    void start(const DesignSweepRequest& request);
    void cancel();
    bool isRunning() const { return m_job.isRunning(); }
    // request() is running or was designed to the end: start(request()) would do nothing.
    bool isLive() const { return m_hasRequest && !m_cancelled; }
    bool hasRequest() const { return m_hasRequest; }
    const DesignSweepRequest& request() const { return m_request; }
    quint64 generation() const { return m_generation; }
    // The points delivered so far for request(), by N.
    const std::map<int, DesignSweepPoint>& points() const { return m_points; }
    const DesignSweepPoint* point(int burns) const;
    // Runs the event loop until the current request is done (or timeoutMs passed).
    bool waitForFinished(int timeoutMs = 60000);

signals:
    void started();
    void pointReady(int burns);
    void progress(int done, int total, const QString& what);
    void finished();          // every N of request() delivered
    void cancelled();

private:
    DesignSweepRequest m_request;
    bool m_hasRequest = false;
    bool m_cancelled = false;
    quint64 m_generation = 0;
    std::map<int, DesignSweepPoint> m_points;
    BackgroundJob<DesignSweepPoint> m_job{this};
};

} // namespace perigee::model
