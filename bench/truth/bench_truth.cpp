// QBENCHMARK medians: verifySchedule on the thesis's 5-burn time-open case (V_inf = 5000 ft/s,
// Appendix B) at the default tolerance, per steering law, and one Copps estimate / integration.
#include "perigee/copps/copps.h"
#include "perigee/singleton/verify.h"
#include "thesisschedule.h"

#include <QtTest>

using namespace perigee;

class BenchTruth : public QObject {
    Q_OBJECT
    EscapeProblem m_problem = appendixBProblem();
    Schedule m_schedule;
private slots:
    void initTestCase() { m_schedule = truthtest::thesisFiveBurnSchedule(); }

    void verify_data()
    {
        QTest::addColumn<int>("law");
        QTest::newRow("primer") << static_cast<int>(SteeringLaw::Primer);
        QTest::newRow("tangent") << static_cast<int>(SteeringLaw::Tangent);
        QTest::newRow("inertial") << static_cast<int>(SteeringLaw::Inertial);
    }
    void verify()
    {
        QFETCH(int, law);
        PropagationOptions options;
        options.steering = static_cast<SteeringLaw>(law);
        VerificationResult r;
        QBENCHMARK { r = verifySchedule(m_problem, m_schedule, options); }
        QVERIFY(r.ok());
    }

    // With the observer taking every sample (what the GUI does): 100 per burn, 200 per coast.
    void verifyWithTrajectory()
    {
        std::vector<TrajectorySample> samples;
        samples.reserve(2000);
        QBENCHMARK {
            samples.clear();
            verifySchedule(m_problem, m_schedule, {}, [&](const TrajectorySample& s) { samples.push_back(s); });
        }
        QVERIFY(!samples.empty());
    }

    void coppsEstimate()
    {
        const CoppsInput in{{150, 100, 20}, {-0.2, 0.5, 0.1}, 390.0, 8.0};
        CoppsEstimate e;
        QBENCHMARK { e = estimateTimeToGo(in); }
        QVERIFY(e.usable);
    }

    void coppsIntegrated()
    {
        const CoppsInput in{{150, 100, 20}, {-0.2, 0.5, 0.1}, 390.0, 8.0};
        CoppsIntegrated t;
        QBENCHMARK { t = integrateCoppsBurn(in); }
        QVERIFY(t.completed);
    }
};

QTEST_APPLESS_MAIN(BenchTruth)
#include "bench_truth.moc"
