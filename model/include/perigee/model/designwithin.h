#pragma once

#include "perigee/base/problem.h"
#include "perigee/base/reason.h"
#include "perigee/design/design.h"
#include "perigee/model/backgroundjob.h"

#include <QObject>

#include <optional>

namespace perigee::model {

// The finite-burn design of N burns within a total time, the question
// `perigee-cli design --burns N --max-total-time H` asks (core's designDeparture with the CLI's
// default options and maxTotalTime = H). The workbench asks it with H = the required T_s, where
// Singleton's schedule of N breaks the short-burn limit. SI: s.
struct DesignWithinRequest {
    EscapeProblem problem;
    Target target = Target::fromC3(0.0);
    int burns = 1;
    double maxTotalTime = 0.0;  // s, from burn 1's ignition to the end of burn N

    bool operator==(const DesignWithinRequest&) const = default;
};

struct DesignWithinAnswer {
    DesignResult design;
    Reason error;               // a broken precondition, as perigee::Error said it
};

// The design, on the calling thread.
DesignWithinAnswer designWithin(const DesignWithinRequest& request);

// Runs designWithin as a BackgroundJob. A new request supersedes the running one, whose answer
// is never delivered.
class DesignWithin : public QObject {
    Q_OBJECT
public:
    explicit DesignWithin(QObject* parent = nullptr);
    ~DesignWithin() override;

    // Starts `request`, unless it equals the current one and that one is running or done.
    void start(const DesignWithinRequest& request);
    void cancel();
    bool isRunning() const { return m_job.isRunning(); }
    bool hasRequest() const { return m_hasRequest; }
    const DesignWithinRequest& request() const { return m_request; }
    // The answer to request(), once finished (none before, or after a cancel).
    const std::optional<DesignWithinAnswer>& answer() const { return m_answer; }
    bool waitForFinished(int timeoutMs = 60000) { return m_job.waitForFinished(timeoutMs); }

signals:
    void finished();

private:
    DesignWithinRequest m_request;
    bool m_hasRequest = false;
    std::optional<DesignWithinAnswer> m_answer;
    BackgroundJob<DesignWithinAnswer> m_job{this};
};

} // namespace perigee::model
