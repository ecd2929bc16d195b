// VerificationChart: per-burn and total bars for each steering law hold the predicted and
// integrated losses in the display unit, a failed integration is listed with its reason and
// drawn without bars, and the axes carry units. Inputs are hand-made results (the chart is a
// view; the physics of verifySchedule is tested in tests/truth).

#include "plot_fixtures.h"

#include "perigee/widgets/verificationchart.h"

using namespace perigee;
using namespace perigee::widgets;

namespace {
VerificationResult result(SteeringLaw law, std::vector<double> predicted, std::vector<double> integrated)
{
    VerificationResult r;
    r.status = Status::Ok;
    r.steering = law;
    for (std::size_t i = 0; i < predicted.size(); ++i) {
        BurnVerification b;
        b.index = static_cast<int>(i) + 1;
        b.predictedLoss = predicted[i];
        b.integratedLoss = integrated[i];
        r.predictedLoss += predicted[i];
        r.integratedLoss += integrated[i];
        r.burns.push_back(b);
    }
    return r;
}
} // namespace

class TestVerificationChart : public QObject {
    Q_OBJECT
private slots:
    void barsHoldTheLosses()
    {
        std::vector<VerificationResult> results{result(SteeringLaw::Primer, {6.1, 6.0, 5.9}, {6.0, 5.8, 6.3}),
                                                result(SteeringLaw::Tangent, {7.0, 6.5, 6.1}, {6.9, 6.4, 6.6})};
        VerificationResult failed;
        failed.status = Status::NotConverged;
        failed.steering = SteeringLaw::Inertial;
        failed.reason = "step size underflow at burn 2";
        results.push_back(failed);
        VerificationChart chart;
        chart.setResults(results, UnitSystem::Thesis);
        QCOMPARE(chart.resultCount(), 3);
        for (int law = 0; law < 2; ++law) {
            QCPBars* p = chart.predictedBars(law);
            QCPBars* i = chart.integratedBars(law);
            QVERIFY(p && i);
            QCOMPARE(p->dataCount(), 3);
            for (int k = 0; k < 3; ++k) {
                const BurnVerification& b = results[static_cast<std::size_t>(law)].burns[static_cast<std::size_t>(k)];
                QCOMPARE(p->data()->at(k)->key, double(k + 1));
                QCOMPARE(p->data()->at(k)->value, b.predictedLoss / fixtures::foot);
                QCOMPARE(i->data()->at(k)->value, b.integratedLoss / fixtures::foot);
            }
            QCOMPARE(chart.predictedTotalBars(law)->data()->at(0)->value, results[static_cast<std::size_t>(law)].predictedLoss / fixtures::foot);
            QCOMPARE(chart.integratedTotalBars(law)->data()->at(0)->value, results[static_cast<std::size_t>(law)].integratedLoss / fixtures::foot);
            QVERIFY(p->brush().style() != i->brush().style()); // prediction hatched, integration solid
        }
        QVERIFY(!chart.predictedBars(2)); // the failed law draws nothing ...
        QVERIFY(chart.notes().contains(QStringLiteral("inertial")));  // ... and says why
        QVERIFY(chart.notes().contains(QStringLiteral("step size underflow")));
        // 3 laws shown x 2 bars in each rect.
        QCOMPARE(chart.plot()->plottableCount(), 2 * 2 * 2);
        const QString ft = QStringLiteral("(ft/s)");
        QVERIFY(chart.perBurnRect()->axis(QCPAxis::atLeft)->label().contains(ft));
        QVERIFY(chart.totalRect()->axis(QCPAxis::atLeft)->label().contains(ft));
        chart.setUnits(UnitSystem::SI);
        QVERIFY(chart.perBurnRect()->axis(QCPAxis::atLeft)->label().contains(QStringLiteral("(m/s)")));
        QCOMPARE(chart.integratedBars(0)->data()->at(2)->value, 6.3);
    }

    void emptyAndStale()
    {
        VerificationChart chart;
        chart.setResults({}, UnitSystem::SI);
        QCOMPARE(chart.plot()->plottableCount(), 0);
        chart.setStale(true);
        QVERIFY(chart.isStale());
        QVERIFY(chart.plot()->graphicsEffect());
        chart.resize(700, 400);
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        QCoreApplication::processEvents();
        QVERIFY(fixtures::distinctColours(chart.grab().toImage()) > 2); // axes and the "not yet" note
    }
};

QTEST_MAIN(TestVerificationChart)
#include "test_verification_chart.moc"
