// The accuracy asked of verifySchedule: halving the integration tolerance changes the integrated
// loss by less than 0.01 ft/s, for every steering law, at the default tolerance and around it.
#include "perigee/singleton/verify.h"
#include "thesisschedule.h"

#include <QtTest>

#include <cmath>

using namespace perigee;

class TestToleranceHalving : public QObject {
    Q_OBJECT
private slots:
    void halving_data()
    {
        QTest::addColumn<int>("law");
        QTest::addColumn<double>("tolerance");
        for (SteeringLaw law : {SteeringLaw::Primer, SteeringLaw::Tangent, SteeringLaw::Inertial})
            for (double tol : {PropagationOptions{}.relativeTolerance, 1e-8, 1e-10})
                QTest::newRow(qPrintable(QString("%1 %2").arg(steeringLawName(law)).arg(tol))) << static_cast<int>(law) << tol;
    }
    void halving()
    {
        QFETCH(int, law);
        QFETCH(double, tolerance);
        const EscapeProblem problem = appendixBProblem();
        const Schedule schedule = truthtest::thesisFiveBurnSchedule();
        PropagationOptions o;
        o.steering = static_cast<SteeringLaw>(law);
        o.relativeTolerance = tolerance;
        const VerificationResult coarse = verifySchedule(problem, schedule, o);
        o.relativeTolerance = tolerance / 2.0;
        const VerificationResult fine = verifySchedule(problem, schedule, o);
        QVERIFY(coarse.ok() && fine.ok());
        const double change = std::abs(coarse.integratedLoss - fine.integratedLoss);
        qInfo("change %.2e ft/s (%ld -> %ld evaluations)", change / constants::foot, coarse.functionEvaluations,
              fine.functionEvaluations);
        QVERIFY(change < 0.01 * constants::foot);
        QVERIFY(fine.functionEvaluations > coarse.functionEvaluations);
    }
};

QTEST_APPLESS_MAIN(TestToleranceHalving)
#include "test_tolerance_halving.moc"
