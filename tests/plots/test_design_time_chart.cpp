// The loss-against-total-time view: wiring only (the tradeoff's numbers are checked in
// tests/design). Each curve must be what the view's request asked core (designTimeSweep), the
// ringed best N core's designBestWithin for the same question, asked here on its own, "Use N"
// must offer and send that N, and a change of case must dim the old curves, cancel and restart.
// The Mars case, Earth 407 km, F/W 0.15, Isp 900 s, C3 10 km^2/s^2, N = 4 and 5, within 24 h.
#include "perigee/design/timesweep.h"
#include "perigee/widgets/designtimechart.h"

#include <qcustomplot.h>

#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>

using namespace perigee;
using namespace perigee::widgets;

namespace {

constexpr double hour = 3600.0;

EscapeProblem marsCase()
{
    const CentralBody* earth = findBody("earth");
    EscapeProblem p{earth->gravitationalParameter, earth->radius + 407.0e3, 0.15, 900.0, earth->radius};
    p.sphereOfInfluence = earth->sphereOfInfluence;
    p.defaultMaxApogeeAltitude = earth->defaultMaxApogeeAltitude;
    return p;
}

QCPGraph* graphNamed(QCustomPlot* plot, const QString& prefix)
{
    for (int i = 0; i < plot->graphCount(); ++i)
        if (plot->graph(i)->name().startsWith(prefix))
            return plot->graph(i);
    return nullptr;
}

} // namespace

class TestDesignTimeChart : public QObject {
    Q_OBJECT
private slots:
    void showsCoresTradeoffAndBestN()
    {
        DesignTimeChart chart;
        chart.resize(900, 600);
        chart.findChild<QSpinBox*>(QStringLiteral("designTimeMinBurns"))->setValue(4);
        chart.findChild<QSpinBox*>(QStringLiteral("designTimeMaxBurns"))->setValue(5);
        chart.findChild<QDoubleSpinBox*>(QStringLiteral("designTimeSweepTo"))->setValue(24.0);
        chart.requiredTimeBox()->setValue(24.0);
        chart.setCase(marsCase(), Target::fromC3(10.0e6));
        chart.show();
        QVERIFY(chart.waitForTradeoff());
        QVERIFY(chart.isCurrent());
        QVERIFY(!chart.isStale());

        // The curves: each ok point of the sweep, in the user's units (m/s) against hours.
        const auto& result = *chart.tradeoff()->result();
        QCOMPARE(result.sweep.size(), std::size_t(2));
        for (const DesignTimeSweep& n : result.sweep) {
            const QCPGraph* g = graphNamed(chart.plot(), QStringLiteral("N = %1").arg(n.burns));
            QVERIFY(g);
            int ok = 0;
            for (const DesignTradeoffPoint& t : n.points)
                if (t.gravityLoss) {
                    ++ok;
                    const auto it = g->data()->findBegin(t.totalTime / hour - 1e-9, false);
                    QVERIFY(it != g->data()->constEnd());
                    QCOMPARE(it->value, *t.gravityLoss);
                }
            QCOMPARE(g->dataCount(), ok);
        }

        // The best N within 24 h, asked of core here.
        DesignOptions within;
        within.maxTotalTime = 24.0 * hour;
        const DesignChoice core = designBestWithin(marsCase(), Target::fromC3(10.0e6), within, 4, 5);
        QVERIFY(core.best);
        QCOMPARE(chart.bestBurns(), core.best->burns);
        const QCPGraph* ring = graphNamed(chart.plot(), QStringLiteral("best within 24.0 h: N = %1").arg(core.best->burns));
        QVERIFY(ring && ring->dataCount() == 1);
        QCOMPARE(ring->data()->constBegin()->value, core.best->gravityLoss);
        QCOMPARE(chart.useButton()->text(), QStringLiteral("Use N = %1").arg(core.best->burns));
        QSignalSpy used(&chart, &DesignTimeChart::useBurns);
        chart.useButton()->click();
        QCOMPARE(used.count(), 1);
        QCOMPARE(used.at(0).at(0).toInt(), core.best->burns);
        QVERIFY(chart.statusLabel()->text().contains(QStringLiteral("N = %1").arg(core.best->burns)));

        // Another case: the old curves dimmed, no best offered, and Cancel stops the new one.
        chart.setCase(marsCase(), Target::fromC3(12.0e6));
        QVERIFY(!chart.isCurrent());
        QVERIFY(chart.isStale());
        QVERIFY(!chart.useButton()->isEnabled());
        QCOMPARE(chart.cancelButton()->text(), QStringLiteral("Cancel"));
        chart.cancelButton()->click();
        QVERIFY(!chart.tradeoff()->isRunning());
        QCOMPARE(chart.cancelButton()->text(), QStringLiteral("Design"));
    }
};

QTEST_MAIN(TestDesignTimeChart)
#include "test_design_time_chart.moc"
