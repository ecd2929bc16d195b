// CoppsPanel: vehicle defaults follow from Appendix B (a_T = 0.1 g0 and tau = Isp g0 / a_T =
// 8000 s at the first ignition; later burns from the lighter vehicle m/m0 = exp(-x/c)); the
// readouts show the core's estimate and integrated burn; invalid input names the parameter;
// the meter plays back, pauses and scrubs. The burn and the meter are integrated off the GUI
// thread; an input core refuses is reported at once.

#include "plot_fixtures.h"

#include "perigee/base/constants.h"
#include "perigee/widgets/coppspanel.h"

#include <QPushButton>
#include <qcustomplot.h>
#include <QSlider>

using namespace perigee;
using namespace perigee::widgets;

class TestCoppsPanel : public QObject {
    Q_OBJECT
private slots:
    void vehicleDefaultsFromAppendixB()
    {
        const EscapeProblem problem = fixtures::appendixB();
        const Schedule s = fixtures::figure48Schedule(0.0);
        const double g0 = constants::standardGravity;
        const CoppsInput first = coppsInputForBurn(problem, s, 1);
        QVERIFY(std::abs(first.thrustAcceleration - 0.1 * g0) < 1e-12);      // F/W = 0.1
        QVERIFY(std::abs(first.massTimeConstant - 8000.0) < 1e-9);           // 800 g0 / (0.1 g0)
        QVERIFY(std::abs(first.velocityToBeGained.norm() - s.burns[0].impulse) < 1e-9);
        QVERIFY(std::abs(first.bVector.dot(first.velocityToBeGained)) < 1e-9); // K' = 0
        const CoppsInput third = coppsInputForBurn(problem, s, 3);
        const double c = 800.0 * g0;
        const double massFraction = std::exp(-(s.burns[0].impulse + s.burns[1].impulse) / c); // (3.1-7)
        QVERIFY(std::abs(third.thrustAcceleration - 0.1 * g0 / massFraction) < 1e-9);
        QVERIFY(std::abs(third.massTimeConstant - 8000.0 * massFraction) < 1e-6);
        // Out-of-range burn numbers clamp to the schedule.
        QCOMPARE(coppsInputForBurn(problem, s, 99).velocityToBeGained.x(), s.burns[4].impulse);
    }

    void readoutsShowTheCore()
    {
        CoppsPanel panel;
        const EscapeProblem problem = fixtures::appendixB();
        const Schedule s = fixtures::figure48Schedule(0.0);
        panel.setSchedule(problem, s, 2, UnitSystem::Thesis);
        QVERIFY(panel.isBusy()); // the burn and the meter integrate off the GUI thread
        QVERIFY(panel.waitForResults());
        QVERIFY(panel.fromVehicle());
        QCOMPARE(panel.burnNumber(), 2);
        QVERIFY(panel.inputValid());
        const CoppsEstimate e = estimateTimeToGo(panel.input());
        QVERIFY(e.usable);
        QVERIFY(panel.estimateText().contains(QString::number(e.burnTime, 'f', 3)));
        QVERIFY(panel.estimateText().contains(QString::number(e.deltaV / fixtures::foot, 'f', 2) + QStringLiteral(" ft/s")));
        const CoppsIntegrated a = integrateCoppsBurn(panel.input());
        QVERIFY(panel.integratedText().contains(QString::number(a.burnTime, 'f', 3)));
        QCOMPARE(panel.usableText(), QStringLiteral("yes"));
        QCOMPARE(panel.meter().size(), deltaVRemainingMeter(panel.input(), 200).size());
        QCOMPARE(panel.plot()->graphCount(), 6); // four meter curves, two error curves
        // The error curves are the estimate minus the truth of core's meter, sample by sample.
        const std::vector<MeterSample> meter = deltaVRemainingMeter(panel.input(), 200);
        QCPGraph* dvError = panel.deltaVErrorGraph();
        QCPGraph* timeError = panel.timeToGoErrorGraph();
        QVERIFY(dvError && timeError);
        QCOMPARE(dvError->data()->size(), static_cast<int>(meter.size()));
        QCOMPARE(dvError->keyAxis()->axisRect(), panel.errorAxisRect());
        double largest = 0.0;
        for (std::size_t i = 0; i < meter.size(); ++i) {
            const auto dv = dvError->data()->at(static_cast<int>(i));
            const auto tgo = timeError->data()->at(static_cast<int>(i));
            QCOMPARE(dv->key, meter[i].time);
            const double dvExpected = (meter[i].estimatedDeltaV - meter[i].trueDeltaV) / fixtures::foot;
            QVERIFY(std::abs(dv->value - dvExpected) <= 1e-9 * (1.0 + std::abs(meter[i].trueDeltaV / fixtures::foot)));
            QVERIFY(std::abs(tgo->value - (meter[i].estimatedTimeToGo - meter[i].trueTimeToGo))
                    <= 1e-9 * (1.0 + meter[i].trueTimeToGo));
            largest = std::max(largest, std::abs(dv->value));
        }
        // Visible on its own axes: the error's range holds it, unlike the meter's (top > 1000 ft/s).
        QVERIFY(largest > 0.0);
        QVERIFY(dvError->valueAxis()->range().upper >= largest && dvError->valueAxis()->range().upper < 2.0 * largest);
        QVERIFY(panel.plot()->yAxis->label().contains(QStringLiteral("(ft/s)")));
        // The shared time axis is labelled once, under the error axes.
        QVERIFY(panel.errorAxisRect()->axis(QCPAxis::atBottom)->label().contains(QStringLiteral("(s)")));
        panel.setUnits(UnitSystem::SI);
        QVERIFY(panel.plot()->yAxis->label().contains(QStringLiteral("(m/s)")));
        QVERIFY(panel.estimateText().contains(QStringLiteral(" m/s")));
    }

    void invalidInputSaysWhich()
    {
        CoppsPanel panel;
        CoppsInput in;
        in.velocityToBeGained = Eigen::Vector3d(100.0, 0.0, 0.0);
        in.bVector = Eigen::Vector3d::Zero();
        in.massTimeConstant = 1000.0;
        in.thrustAcceleration = 0.0; // a_T must be > 0
        panel.setInput(in, UnitSystem::SI);
        QVERIFY(!panel.isBusy()); // refused at once, nothing to integrate
        QVERIFY(!panel.inputValid());
        QVERIFY2(panel.usableText().contains(QStringLiteral("Invalid input")), qPrintable(panel.usableText()));
        QVERIFY(panel.meter().empty());
        QVERIFY(!panel.playButton()->isEnabled());
        QVERIFY(!panel.estimateText().contains(QStringLiteral("nan"), Qt::CaseInsensitive));
    }

    void playPauseScrub()
    {
        CoppsPanel panel;
        panel.setSchedule(fixtures::appendixB(), fixtures::figure48Schedule(0.0), 1, UnitSystem::SI);
        QVERIFY(panel.waitForResults());
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QCOMPARE(panel.playbackIndex(), 0);
        const QString start = panel.meterText();
        panel.play();
        QVERIFY(panel.isPlaying());
        QTRY_VERIFY(panel.playbackIndex() > 3);
        panel.pause();
        QVERIFY(!panel.isPlaying());
        const int paused = panel.playbackIndex();
        QTest::qWait(120);
        QCOMPARE(panel.playbackIndex(), paused);
        QVERIFY(panel.meterText() != start);
        panel.scrubber()->setValue(150);
        QCOMPARE(panel.playbackIndex(), 150);
        const MeterSample& m = panel.meter()[150];
        QVERIFY(panel.meterText().contains(QString::number(m.trueDeltaV, 'f', 2)));
        QVERIFY(panel.meterText().contains(QString::number(m.estimatedDeltaV, 'f', 2)));
        // Playing from the end restarts; the clicks toggle play and pause.
        panel.setPlaybackIndex(static_cast<int>(panel.meter().size()) - 1);
        QTest::mouseClick(panel.playButton(), Qt::LeftButton);
        QVERIFY(panel.isPlaying());
        QVERIFY(panel.playbackIndex() < 5);
        QTest::mouseClick(panel.playButton(), Qt::LeftButton);
        QVERIFY(!panel.isPlaying());
    }

    void stale()
    {
        CoppsPanel panel;
        panel.setStale(true);
        QVERIFY(panel.isStale());
    }
};

QTEST_MAIN(TestCoppsPanel)
#include "test_copps_panel.moc"
