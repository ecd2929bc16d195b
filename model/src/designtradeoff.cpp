#include "perigee/model/designtradeoff.h"

#include "perigee/base/target.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>

namespace perigee::model {

std::vector<double> DesignTradeoffRequest::sweptTimes() const
{
    std::vector<double> out;
    for (int k = 1; k <= times; ++k)
        out.push_back(sweepTime * k / times);
    return out;
}

bool DesignTradeoffRequest::sameSweep(const DesignTradeoffRequest& other) const
{
    DesignTradeoffRequest a = *this;
    a.requiredTime = other.requiredTime;
    return a == other;
}

DesignTradeoffResult computeDesignTradeoff(const DesignTradeoffRequest& request, const DesignProgress& progress,
                                           const std::vector<DesignTimeSweep>* cached)
{
    const Target& target = request.target;
    const int burns = request.maxBurns - request.minBurns + 1;
    const int sweepTotal = cached ? 0 : burns * (request.times + 1);
    const int total = sweepTotal + burns + 1;
    DesignTradeoffResult out;
    bool going = true;
    auto tell = [&](int offset) {
        return DesignProgress([&, offset](int done, int) { return going = !progress || progress(offset + done, total); });
    };
    // Each N's chain on the thread pool (the calling thread takes part).
    const TaskRunner runner = [](const std::vector<std::function<void()>>& tasks) {
        std::vector<std::function<void()>> each = tasks;
        QtConcurrent::blockingMap(each, [](const std::function<void()>& task) { task(); });
    };
    out.sweep = cached ? *cached
                       : designTimeSweep(request.problem, target, request.options, request.minBurns, request.maxBurns,
                                         request.sweptTimes(), tell(0), runner);
    if (!going)
        return out;
    DesignOptions within = request.options;
    within.maxTotalTime = request.requiredTime;
    out.choice = designBestWithin(request.problem, target, within, request.minBurns, request.maxBurns, tell(sweepTotal));
    return out;
}

DesignTradeoff::DesignTradeoff(QObject* parent) : QObject(parent)
{
    m_job.onResult([this](DesignTradeoffResult result) {
        m_result = result;
        m_last = std::move(result);
        m_lastRequest = m_request;
    });
    m_job.onProgress([this](int done, int total, const QString& what) { emit progress(done, total, what); });
    m_job.onFinished([this] { emit finished(); });
}

DesignTradeoff::~DesignTradeoff() = default;

void DesignTradeoff::cancel()
{
    if (!m_job.isRunning())
        return;
    m_cancelled = true;
    m_job.cancel();
    emit cancelled();
}

void DesignTradeoff::start(const DesignTradeoffRequest& request)
{
    if (isLive() && request == m_request)
        return;
    std::optional<std::vector<DesignTimeSweep>> cached;
    if (m_last && request.sameSweep(m_lastRequest))
        cached = m_last->sweep;
    cancel();
    m_request = request;
    m_hasRequest = true;
    m_cancelled = false;
    m_result.reset();
    auto job = [request, cached](QPromise<DesignTradeoffResult>& promise) {
        promise.setProgressRange(0, 1000);
        auto progress = [&promise](int done, int total) {
            promise.setProgressValueAndText(1000 * done / std::max(total, 1),
                                            QObject::tr("designing the loss against total time, %1 of %2 designs").arg(done).arg(total));
            return !promise.isCanceled();
        };
        DesignTradeoffResult result = computeDesignTradeoff(request, progress, cached ? &*cached : nullptr);
        if (promise.isCanceled())
            return;
        promise.addResult(std::move(result));
    };
    emit started();
    m_job.run(job);
}

bool DesignTradeoff::waitForFinished(int timeoutMs) { return m_job.waitForFinished(timeoutMs); }

} // namespace perigee::model
