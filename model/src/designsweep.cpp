#include "perigee/model/designsweep.h"

#include "perigee/base/error.h"
#include "perigee/base/target.h"
#include "perigee/singleton/solver.h"


#include <algorithm>

namespace perigee::model {

namespace {

DesignSweepPoint designOne(const DesignSweepRequest& request, int burns)
{
    DesignSweepPoint point;
    point.burns = burns;
    try {
        DesignOptions options = request.options;
        options.maxFunctionEvaluations = std::max(options.maxFunctionEvaluations, sweepOptions(burns).maxFunctionEvaluations);
        point.design = designDeparture(request.problem, request.target, burns, options);
        if (!point.design.burns.empty())
            point.trajectory = designedTrajectory(request.problem, point.design, options);
        const ScheduleResult singleton = solveForTarget(request.problem, request.target, burns, 0.0);
        if (singleton.schedule) {
            point.singletonExists = true;
            point.singletonShortBurnOk = singleton.schedule->shortBurnOk;
            point.singletonLongestBurn = singleton.schedule->longestBurnTime;
            point.maxBurnTime = singleton.schedule->maxBurnTime;
            point.singletonSchedule = singleton.schedule;
        } else {
            point.maxBurnTime = request.problem.maxBurnTime();
        }
    } catch (const Error& e) {
        point.error = e.message();
    }
    return point;
}

} // namespace

DesignOptions sweepOptions(int burns)
{
    DesignOptions options;
    options.maxFunctionEvaluations = std::max(5'000'000L, 1'000'000L * burns);
    return options;
}

DesignSweep::DesignSweep(QObject* parent) : QObject(parent)
{
    m_job.onResult([this](DesignSweepPoint point) {
        const int n = point.burns;
        m_points[n] = std::move(point);
        emit pointReady(n);
    });
    m_job.onProgress([this](int done, int total, const QString& what) { emit progress(done, total, what); });
    m_job.onFinished([this] { emit finished(); });
}

DesignSweep::~DesignSweep() = default;

const DesignSweepPoint* DesignSweep::point(int burns) const
{
    const auto it = m_points.find(burns);
    return it == m_points.end() ? nullptr : &it->second;
}

void DesignSweep::cancel()
{
    if (!m_job.isRunning())
        return;
    m_cancelled = true;
    m_job.cancel();
    emit cancelled();
}

void DesignSweep::start(const DesignSweepRequest& request)
{
    if (isLive() && request == m_request)
        return;
    cancel();
    m_request = request;
    m_hasRequest = true;
    m_cancelled = false;
    ++m_generation;
    m_points.clear();
    const int lo = std::max(1, request.minBurns);
    const int hi = std::max(lo, request.maxBurns);
    auto job = [request, lo, hi](QPromise<DesignSweepPoint>& promise) {
        const int total = hi - lo + 1;
        promise.setProgressRange(0, total);
        for (int n = lo; n <= hi; ++n) {
            if (promise.isCanceled())
                return;
            promise.setProgressValueAndText(n - lo, QObject::tr("designing N = %1 of %2 to %3").arg(n).arg(lo).arg(hi));
            DesignSweepPoint point = designOne(request, n);
            if (promise.isCanceled())
                return;
            promise.addResult(std::move(point));
        }
        promise.setProgressValueAndText(total, QObject::tr("designed N = %1 to %2").arg(lo).arg(hi));
    };
    emit started();
    m_job.run(job);
}

bool DesignSweep::waitForFinished(int timeoutMs) { return m_job.waitForFinished(timeoutMs); }

} // namespace perigee::model
