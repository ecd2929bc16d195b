// The delta-v-remaining meter: Copps's estimate re-evaluated along the integrated burn.
#include "perigee/base/error.h"
#include "perigee/copps/copps.h"

#include <QtTest>

#include <cmath>

using namespace perigee;

class TestCoppsMeter : public QObject {
    Q_OBJECT
private slots:
    void series()
    {
        const CoppsInput in{{150, 100, 20}, {0.4, -0.9, 0.3}, 300.0, 3.0};
        const std::vector<MeterSample> meter = deltaVRemainingMeter(in, 101);
        QCOMPARE(static_cast<int>(meter.size()), 101);
        const CoppsEstimate first = estimateTimeToGo(in);
        const CoppsIntegrated truth = integrateCoppsBurn(in);
        // At ignition the meter shows the pre-ignition estimate and the whole true burn.
        QVERIFY(std::abs(meter.front().estimatedTimeToGo - first.burnTime) < 1e-12 * first.burnTime);
        QVERIFY(std::abs(meter.front().trueTimeToGo - truth.burnTime) < 1e-9);
        QVERIFY(std::abs(meter.front().trueDeltaV - truth.deltaV) < 1e-9);
        QVERIFY(std::abs(meter.front().velocityToBeGained - in.velocityToBeGained.norm()) < 1e-9);
        // At cut-off everything reads zero (T -> 0 as v_g -> 0: rho = v_g/a_T -> 0 in eq. 24).
        QCOMPARE(meter.back().velocityToBeGained, 0.0);
        QCOMPARE(meter.back().estimatedTimeToGo, 0.0);
        QVERIFY(std::abs(meter.back().trueTimeToGo) < 1e-9);
        QVERIFY(std::abs(meter.back().trueDeltaV) < 1e-9);
        // Truth counts down; the estimate converges onto it: every error is at most the
        // error at ignition, and by mid-burn it is at most half of it (the neglected terms
        // of test_copps_estimate scale with the remaining burn).
        const double initialError = std::abs(meter.front().estimatedDeltaV - meter.front().trueDeltaV);
        for (std::size_t i = 1; i < meter.size(); ++i) {
            QVERIFY(meter[i].usable);
            QVERIFY(meter[i].trueTimeToGo < meter[i - 1].trueTimeToGo);
            QVERIFY(meter[i].trueDeltaV < meter[i - 1].trueDeltaV);
            QVERIFY(std::abs(meter[i].estimatedDeltaV - meter[i].trueDeltaV) <= initialError * (1.0 + 1e-9));
        }
        QVERIFY(std::abs(meter[50].estimatedDeltaV - meter[50].trueDeltaV) <= 0.5 * initialError);
    }

    void badInput()
    {
        QVERIFY_THROWS_EXCEPTION(perigee::Error, deltaVRemainingMeter({{1, 0, 0}, {0, 0, 0}, 100.0, 1.0}, 1));
        // A burn that never completes gives an empty series, not an exception.
        QVERIFY(deltaVRemainingMeter({{100, 0, 0}, {2.0, 0, 0}, 1e9, 1.0}).empty());
    }
};

QTEST_APPLESS_MAIN(TestCoppsMeter)
#include "test_copps_meter.moc"
