// FamiliesChart shows the families data core computes (tests/core/test_families.cpp checks the
// data against the thesis): one graph per N and per V_inf, in labelled axes.

#include "appendixbfamilies.h"
#include "plot_fixtures.h"

#include "perigee/base/error.h"
#include "perigee/widgets/familieschart.h"

#include <QTabWidget>

using namespace perigee;
using namespace perigee::widgets;

class TestFamiliesChart : public QObject {
    Q_OBJECT
private:
    FamiliesData m_data;

private slots:
    void initTestCase()
    {
        m_data = familiestest::appendixBFamilies({fixtures::vinf5000, fixtures::vinf10000, 15000.0 * fixtures::foot});
        QVERIFY(!m_data.cancelled);
    }

    void widgetShowsTheData()
    {
        FamiliesChart chart;
        chart.setData(m_data, UnitSystem::Thesis);
        using P = FamiliesChart::Panel;
        QCOMPARE(chart.plot(P::VinfVsFirstImpulse)->graphCount(), static_cast<int>(m_data.scan.size()));
        QCOMPARE(chart.plot(P::TransferTimeVsFirstImpulse)->graphCount(), static_cast<int>(m_data.scan.size()));
        QCOMPARE(chart.plot(P::LossVsBurns)->graphCount(), 2 * static_cast<int>(m_data.byBurns.size()));
        const FamilyScanCurve* five = familiestest::scanCurve(m_data, 5);
        QCPGraph* g = chart.scanGraph(P::VinfVsFirstImpulse, 5);
        QVERIFY(g);
        QCOMPARE(g->dataCount(), static_cast<int>(five->points.size()));
        const auto d = g->data()->at(3);
        QCOMPARE(d->key, five->points[3].firstImpulse / fixtures::foot);
        QCOMPARE(d->value, five->points[3].vinf / fixtures::foot);
        QCPGraph* t = chart.scanGraph(P::TransferTimeVsFirstImpulse, 5);
        QCOMPARE(t->data()->at(3)->value, five->points[3].transferTime / 3600.0);
        QVERIFY(chart.optimalGraph(P::TransferTimeVsBurns, 0)->dataCount() > 0);
        QVERIFY(chart.approximateGraph(P::LossVsBurns, 0)->dataCount() > 0);
        for (UnitSystem u : {UnitSystem::Thesis, UnitSystem::SI}) {
            chart.setUnits(u);
            const QString speed = QStringLiteral("(%1)").arg(QString::fromUtf8(unitName(u, Quantity::Speed)));
            QVERIFY(chart.plot(P::VinfVsFirstImpulse)->xAxis->label().contains(speed));
            QVERIFY(chart.plot(P::VinfVsFirstImpulse)->yAxis->label().contains(speed));
            QVERIFY(chart.plot(P::TransferTimeVsFirstImpulse)->yAxis->label().contains(QStringLiteral("(h)")));
            QVERIFY(chart.plot(P::LossVsBurns)->yAxis->label().contains(speed));
            QVERIFY(chart.plot(P::TransferTimeVsBurns)->yAxis->label().contains(QStringLiteral("(h)")));
        }
        QCOMPARE(chart.scanGraph(P::VinfVsFirstImpulse, 5)->data()->at(3)->value, five->points[3].vinf);
        QCOMPARE(chart.plots().size(), 4);
        QCOMPARE(chart.plotNames().size(), 4);
        chart.setStale(true);
        for (QCustomPlot* p : chart.plots())
            QVERIFY(p->graphicsEffect());
    }

};

QTEST_MAIN(TestFamiliesChart)
#include "test_families_chart.moc"
