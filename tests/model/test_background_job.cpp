// BackgroundJob: results and progress arrive on the owner's thread; a new run supersedes the
// running one (nothing of it is delivered) and starts only once it has stopped; cancel
// delivers nothing and ends a wait.
#include "perigee/model/backgroundjob.h"

#include <QSemaphore>
#include <QThread>
#include <QtTest>

#include <atomic>
#include <vector>

using perigee::model::BackgroundJob;

class TestBackgroundJob : public QObject {
    Q_OBJECT
private slots:
    void resultsAndProgressOnTheOwnersThread()
    {
        QObject owner;
        BackgroundJob<int> job(&owner);
        std::vector<int> results;
        std::vector<std::pair<int, int>> progress;
        QString lastText;
        bool onOwnerThread = true;
        int finished = 0;
        job.onResult([&](int value) {
            onOwnerThread = onOwnerThread && QThread::currentThread() == owner.thread();
            results.push_back(value);
        });
        job.onProgress([&](int done, int total, const QString& what) {
            progress.emplace_back(done, total);
            lastText = what;
        });
        job.onFinished([&] {
            QVERIFY(!job.isRunning());
            ++finished;
        });
        const QThread* gui = QThread::currentThread();
        std::atomic<bool> workerThread = false;
        job.run([gui, &workerThread](QPromise<int>& promise) {
            workerThread = QThread::currentThread() != gui;
            promise.setProgressRange(0, 3);
            for (int k = 1; k <= 3; ++k) {
                promise.setProgressValueAndText(k, QStringLiteral("step"));
                promise.addResult(10 * k);
            }
        });
        QVERIFY(job.isRunning());
        QVERIFY(job.waitForFinished(10000));
        QVERIFY(workerThread);
        QVERIFY(onOwnerThread);
        QCOMPARE(results, (std::vector<int>{10, 20, 30}));
        QVERIFY(!progress.empty());
        QCOMPARE(progress.back(), std::make_pair(3, 3));
        QCOMPARE(lastText, QStringLiteral("step"));
        QCOMPARE(finished, 1);
    }

    void aNewRunSupersedesAndWaitsForTheOldOne()
    {
        QObject owner;
        BackgroundJob<int> job(&owner);
        std::vector<int> results;
        job.onResult([&](int value) { results.push_back(value); });
        QSemaphore release;
        std::atomic<int> running = 0;
        std::atomic<int> mostAtOnce = 0;
        std::atomic<int> started = 0;
        auto blocking = [&](int value) {
            return [&, value](QPromise<int>& promise) {
                ++started;
                mostAtOnce = std::max(mostAtOnce.load(), ++running);
                release.acquire(); // a step that cannot stop midway
                promise.addResult(value);
                --running;
            };
        };
        job.run(blocking(1));
        QTRY_COMPARE(started.load(), 1);
        job.run(blocking(2)); // supersedes 1, waits for it
        job.run(blocking(3)); // replaces 2 while it waits
        QTest::qWait(50);
        QCOMPARE(started.load(), 1);
        release.release(); // 1 returns: its result is dropped; 3 starts
        QTRY_COMPARE(started.load(), 2);
        release.release();
        QVERIFY(job.waitForFinished(10000));
        QCOMPARE(results, std::vector<int>{3});
        QCOMPARE(mostAtOnce.load(), 1);
    }

    void cancelDeliversNothing()
    {
        QObject owner;
        BackgroundJob<int> job(&owner);
        int delivered = 0;
        int finished = 0;
        job.onResult([&](int) { ++delivered; });
        job.onFinished([&] { ++finished; });
        QSemaphore release;
        std::atomic<bool> began = false;
        std::atomic<bool> sawCancel = false;
        job.run([&](QPromise<int>& promise) {
            began = true;
            release.acquire();
            sawCancel = promise.isCanceled();
            promise.addResult(1);
        });
        QTRY_VERIFY(began.load());
        job.cancel();
        QVERIFY(!job.isRunning());
        QVERIFY(job.waitForFinished(10)); // nothing to wait for
        release.release();
        QTRY_VERIFY(sawCancel.load());
        QTest::qWait(50);
        QCOMPARE(delivered, 0);
        QCOMPARE(finished, 0);
    }
};

QTEST_GUILESS_MAIN(TestBackgroundJob)
#include "test_background_job.moc"
