#pragma once

#include <QElapsedTimer>
#include <QEventLoop>
#include <QFutureWatcher>
#include <QObject>
#include <QPromise>
#include <QString>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace perigee::model {

// One owner's background computation: the work runs on Qt's thread pool and reports through a
// QPromise (progress, results, isCanceled()); the owner's callbacks run on the owner's thread.
//
// A new run() supersedes the current job: that job is cancelled (its work sees isCanceled()
// at its next check) and nothing it still reports reaches the callbacks. The new job starts
// once the superseded one has stopped, and a run() arriving meanwhile replaces the waiting one,
// so an owner never has more than one job running: a step that cannot stop midway (one
// aimDeparture, one designDeparture) costs one thread, not one per edit of a dragged control.
template <class Result>
class BackgroundJob {
public:
    using Work = std::function<void(QPromise<Result>&)>;

    explicit BackgroundJob(QObject* owner) : m_owner(owner) {}
    ~BackgroundJob()
    {
        // The work holds no pointer to the owner: it stops at its next check, and the watchers
        // (the owner's children) go with the owner.
        cancel();
        for (QFutureWatcher<Result>* w : m_stopping)
            QObject::disconnect(w, nullptr, m_owner, nullptr);
    }
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;

    // Each result the current job adds, as it arrives.
    void onResult(std::function<void(Result)> callback) { m_onResult = std::move(callback); }
    // Its progress: the value, the range's maximum and the text the work set.
    void onProgress(std::function<void(int, int, const QString&)> callback) { m_onProgress = std::move(callback); }
    // The current job ended without being cancelled or superseded (isRunning() is false by then).
    void onFinished(std::function<void()> callback) { m_onFinished = std::move(callback); }

    void run(Work work)
    {
        retire();
        if (m_stopping.empty())
            start(std::move(work));
        else
            m_waiting = std::move(work);
    }

    // The current job and a waiting one: nothing more of them is delivered.
    void cancel()
    {
        m_waiting.reset();
        retire();
        wake();
    }

    // A job is running for the owner or waiting to.
    bool isRunning() const { return m_current != nullptr || m_waiting.has_value(); }

    // Runs the owner's event loop (sleeping between events) until no job is running, or
    // timeoutMs passed. For headless use and tests.
    bool waitForFinished(int timeoutMs)
    {
        QElapsedTimer clock;
        clock.start();
        while (isRunning() && clock.elapsed() < timeoutMs) {
            QEventLoop loop;
            m_wake = [&loop] { loop.quit(); };
            QTimer::singleShot(static_cast<int>(timeoutMs - clock.elapsed()), &loop, &QEventLoop::quit);
            loop.exec();
            m_wake = nullptr;
        }
        return !isRunning();
    }

private:
    void start(Work work)
    {
        auto* watcher = new QFutureWatcher<Result>(m_owner);
        m_current = watcher;
        QObject::connect(watcher, &QFutureWatcher<Result>::resultReadyAt, m_owner, [this, watcher](int index) {
            if (watcher == m_current && m_onResult)
                m_onResult(watcher->future().resultAt(index));
        });
        QObject::connect(watcher, &QFutureWatcher<Result>::progressValueChanged, m_owner, [this, watcher](int value) {
            if (watcher == m_current && m_onProgress)
                m_onProgress(value, watcher->progressMaximum(), watcher->progressText());
        });
        QObject::connect(watcher, &QFutureWatcher<Result>::finished, m_owner, [this, watcher] {
            watcher->deleteLater();
            if (watcher != m_current)
                return;
            m_current = nullptr;
            if (m_onFinished)
                m_onFinished();
            wake();
        });
        watcher->setFuture(QtConcurrent::run(std::move(work)));
    }

    // Cancels the current job and keeps its watcher until the work has stopped.
    void retire()
    {
        QFutureWatcher<Result>* watcher = m_current;
        if (!watcher)
            return;
        m_current = nullptr;
        watcher->cancel();
        QObject::disconnect(watcher, nullptr, m_owner, nullptr);
        if (watcher->isFinished()) {
            watcher->deleteLater();
            return;
        }
        m_stopping.push_back(watcher);
        QObject::connect(watcher, &QFutureWatcher<Result>::finished, m_owner, [this, watcher] {
            watcher->deleteLater();
            std::erase(m_stopping, watcher);
            if (m_stopping.empty() && m_waiting) {
                Work work = std::move(*m_waiting);
                m_waiting.reset();
                start(std::move(work));
            }
        });
    }

    void wake()
    {
        if (m_wake)
            m_wake();
    }

    QObject* m_owner;
    QFutureWatcher<Result>* m_current = nullptr;
    std::vector<QFutureWatcher<Result>*> m_stopping; // cancelled, their work not yet returned
    std::optional<Work> m_waiting;                   // starts when m_stopping is empty
    std::function<void(Result)> m_onResult;
    std::function<void(int, int, const QString&)> m_onProgress;
    std::function<void()> m_onFinished;
    std::function<void()> m_wake;                    // ends a waitForFinished loop
};

} // namespace perigee::model
