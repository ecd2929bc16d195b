// plotstyle: axis labels carry the unit of their quantity in both systems, the N palette
// tells neighbouring N apart (and N, N + 10 by dash pattern), and numbers never print NaN.

#include "plot_fixtures.h"

#include "perigee/widgets/plotstyle.h"

#include <limits>

using namespace perigee;
using namespace perigee::widgets;

class TestPlotStyle : public QObject {
    Q_OBJECT
private slots:
    void labelsCarryUnits()
    {
        QCOMPARE(plotstyle::axisLabel(QStringLiteral("ΔV*"), UnitSystem::Thesis, Quantity::Speed), QStringLiteral("ΔV* (ft/s)"));
        QCOMPARE(plotstyle::axisLabel(QStringLiteral("ΔV*"), UnitSystem::SI, Quantity::Speed), QStringLiteral("ΔV* (m/s)"));
        QCOMPARE(plotstyle::axisLabel(QStringLiteral("a"), UnitSystem::Thesis, Quantity::Distance), QStringLiteral("a (mi)"));
        QCOMPARE(plotstyle::axisLabel(QStringLiteral("T_s"), UnitSystem::SI, Quantity::Hours), QStringLiteral("T_s (h)"));
        // 5000 ft/s = 1524 m/s exactly (international foot).
        QCOMPARE(plotstyle::quantity(1524.0, UnitSystem::Thesis, Quantity::Speed, 0), QStringLiteral("5000 ft/s"));
    }

    void paletteTellsNApart()
    {
        for (int n = 1; n < 40; ++n) {
            QVERIFY(plotstyle::burnsColor(n) != plotstyle::burnsColor(n + 1));
            const QPen a = plotstyle::burnsPen(n), b = plotstyle::burnsPen(n + 10);
            QVERIFY(a.color() != b.color() || a.style() != b.style());
        }
    }

    void noNaN()
    {
        QCOMPARE(plotstyle::number(std::numeric_limits<double>::quiet_NaN(), 2), QStringLiteral("–"));
        QCOMPARE(plotstyle::number(std::numeric_limits<double>::infinity(), 2), QStringLiteral("–"));
    }
};

QTEST_MAIN(TestPlotStyle)
#include "test_plot_style.moc"
