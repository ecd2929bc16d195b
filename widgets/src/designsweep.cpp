#include "perigee/widgets/designsweep.h"

#include "perigee/base/error.h"
#include "perigee/base/target.h"
#include "perigee/singleton/solver.h"

#include <QEventLoop>
#include <QTimer>
#include <QPromise>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace perigee::widgets {

namespace {

bool sameProblem(const EscapeProblem& a, const EscapeProblem& b)
{
    return a.gravitationalParameter == b.gravitationalParameter && a.parkingRadius == b.parkingRadius &&
           a.thrustToWeight == b.thrustToWeight && a.specificImpulse == b.specificImpulse && a.bodyRadius == b.bodyRadius;
}

bool sameOptions(const DesignOptions& a, const DesignOptions& b)
{
    return a.perigeeFloorAltitude == b.perigeeFloorAltitude && a.totalTime == b.totalTime && a.steeringOrder == b.steeringOrder &&
           a.stepsPerUnit == b.stepsPerUnit && a.optimizerTolerance == b.optimizerTolerance && a.maxIterations == b.maxIterations &&
           a.maxFunctionEvaluations == b.maxFunctionEvaluations && a.samplesPerBurn == b.samplesPerBurn &&
           a.parkingPhase == b.parkingPhase && a.computeBaselines == b.computeBaselines;
}

DesignSweepPoint designOne(const DesignSweepRequest& request, int burns)
{
    DesignSweepPoint point;
    point.burns = burns;
    try {
        DesignOptions options = request.options;
        options.maxFunctionEvaluations = std::max(options.maxFunctionEvaluations, sweepOptions(burns).maxFunctionEvaluations);
        point.design = designDeparture(request.problem, request.c3, burns, options);
        if (!point.design.burns.empty())
            point.trajectory = designedTrajectory(request.problem, point.design, options);
        const ScheduleResult singleton = solveForTarget(request.problem, Target::fromC3(request.c3), burns, 0.0);
        if (singleton.schedule) {
            point.singletonExists = true;
            point.singletonShortBurnOk = singleton.schedule->shortBurnOk;
            point.singletonLongestBurn = singleton.schedule->longestBurnTime;
            point.maxBurnTime = singleton.schedule->maxBurnTime;
        } else {
            point.maxBurnTime = request.problem.maxBurnTime();
        }
    } catch (const Error& e) {
        point.error = QString::fromStdString(e.what());
    }
    return point;
}

} // namespace

bool DesignSweepRequest::operator==(const DesignSweepRequest& other) const
{
    return sameProblem(problem, other.problem) && c3 == other.c3 && minBurns == other.minBurns && maxBurns == other.maxBurns &&
           sameOptions(options, other.options);
}

DesignOptions sweepOptions(int burns)
{
    DesignOptions options;
    options.maxFunctionEvaluations = std::max(5'000'000L, 1'000'000L * burns);
    return options;
}

DesignSweep::DesignSweep(QObject* parent) : QObject(parent) {}

DesignSweep::~DesignSweep()
{
    // The job holds no pointer to this object: it stops at its next N and its points are
    // dropped with the watcher.
    if (m_watcher)
        m_watcher->cancel();
}

const DesignSweepPoint* DesignSweep::point(int burns) const
{
    const auto it = m_points.find(burns);
    return it == m_points.end() ? nullptr : &it->second;
}

void DesignSweep::cancel()
{
    if (!m_watcher)
        return;
    m_cancelled = true;
    // The worker checks isCanceled() between designs; what it still delivers is dropped
    // because this watcher is no longer m_watcher.
    m_watcher->cancel();
    m_watcher->disconnect(this);
    connect(m_watcher, &QFutureWatcher<DesignSweepPoint>::finished, m_watcher, &QObject::deleteLater);
    if (m_watcher->isFinished())
        m_watcher->deleteLater();
    m_watcher = nullptr;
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
    auto* watcher = new QFutureWatcher<DesignSweepPoint>(this);
    m_watcher = watcher;
    connect(watcher, &QFutureWatcher<DesignSweepPoint>::resultReadyAt, this,
            [this, watcher](int index) { onResultReady(watcher, index); });
    connect(watcher, &QFutureWatcher<DesignSweepPoint>::progressValueChanged, this, [this, watcher](int value) {
        if (watcher == m_watcher)
            emit progress(value, watcher->progressMaximum(), watcher->progressText());
    });
    connect(watcher, &QFutureWatcher<DesignSweepPoint>::finished, this, [this, watcher] { onFinished(watcher); });
    emit started();
    watcher->setFuture(QtConcurrent::run(job));
}

void DesignSweep::onResultReady(QFutureWatcher<DesignSweepPoint>* watcher, int index)
{
    if (watcher != m_watcher)
        return; // a cancelled request's point: never shown beside the new problem's
    DesignSweepPoint point = watcher->future().resultAt(index);
    const int n = point.burns;
    m_points[n] = std::move(point);
    emit pointReady(n);
}

void DesignSweep::onFinished(QFutureWatcher<DesignSweepPoint>* watcher)
{
    watcher->deleteLater();
    if (watcher != m_watcher)
        return;
    m_watcher = nullptr;
    emit finished();
}

bool DesignSweep::waitForFinished(int timeoutMs)
{
    if (!m_watcher)
        return true;
    // An event loop that sleeps until the sweep ends (a polling loop would take a core from
    // the worker).
    QEventLoop loop;
    connect(this, &DesignSweep::finished, &loop, &QEventLoop::quit);
    connect(this, &DesignSweep::cancelled, &loop, &QEventLoop::quit);
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    loop.exec();
    return m_watcher == nullptr;
}

} // namespace perigee::widgets
