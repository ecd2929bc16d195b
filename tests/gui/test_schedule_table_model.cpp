// io::ScheduleTableModel, the workbench's schedule table: Singleton's Figure 4.8 schedule
// (V_inf = 5000 ft/s, N = 5, lambda = 0, computed by the thesis recursion in test_support, not
// by the solver) shown in thesis and SI units. The printed figure gives the cells; the model's
// columns are the schedule CSV's and its clipboard TSV is its cells.

#include "thesisschedule.h"

#include "perigee/base/constants.h"
#include "perigee/io/report.h"
#include "perigee/io/schedule_table_model.h"

#include <QtTest>

#include <cmath>

using namespace perigee;
using io::ScheduleTableModel;

namespace {

const double ft = constants::foot;

Schedule figure48()
{
    return truthtest::thesisSchedule(appendixBProblem(), 5000.0 * ft, 5);
}

// The column whose CSV name starts with `key` ("dv" -> "dv_ft_s").
int column(const ScheduleTableModel& model, const QString& key)
{
    for (int c = 0; c < model.columnCount(); ++c) {
        const QString name = model.headerData(c, Qt::Horizontal, ScheduleTableModel::KeyRole).toString();
        if (name == key || name.startsWith(key + QLatin1Char('_')))
            return c;
    }
    return -1;
}

double number(const ScheduleTableModel& model, int row, int col)
{
    return model.data(model.index(row, col)).toString().toDouble();
}

} // namespace

class TestScheduleTableModel : public QObject {
    Q_OBJECT
private slots:
    void rowsAreTheBurnsAndATotalsRow()
    {
        ScheduleTableModel model;
        QCOMPARE(model.rowCount(), 0);
        model.setSchedule(figure48(), UnitSystem::Thesis);
        QCOMPARE(model.rowCount(), 5 + 1);
        QCOMPARE(model.data(model.index(5, 0)).toString(), QStringLiteral("Total"));
        QVERIFY(model.data(model.index(5, 0), ScheduleTableModel::TotalsRole).toBool());
        QVERIFY(!model.data(model.index(0, 0), ScheduleTableModel::TotalsRole).toBool());
        model.setSchedule(std::nullopt, UnitSystem::Thesis);
        QCOMPARE(model.rowCount(), 0);
    }

    // Figure 4.8, lambda = 0: dV_I1 = 1960 ft/s, coast 1 a = 4831 mi, coast 4 T = 13.64 h; the
    // totals are its heading's dV_I = 10953 ft/s and T_s = 22.98 h (the sum of the coast
    // periods, 3.2-7). Within one unit of the last printed digit (the thesis truncates T_s).
    void thesisUnitsMatchFigure48()
    {
        ScheduleTableModel model;
        model.setSchedule(figure48(), UnitSystem::Thesis);
        const int dv = column(model, QStringLiteral("dv"));
        const int a = column(model, QStringLiteral("coast_sma"));
        const int period = column(model, QStringLiteral("coast_period_h"));
        QVERIFY(dv >= 0 && a >= 0 && period >= 0);
        QVERIFY(model.headerData(dv, Qt::Horizontal).toString().endsWith(QStringLiteral("(ft/s)")));
        QVERIFY(model.headerData(a, Qt::Horizontal).toString().endsWith(QStringLiteral("(mi)")));
        QVERIFY(std::abs(number(model, 0, dv) - 1960.0) <= 1.0);
        QVERIFY(std::abs(number(model, 0, a) - 4831.0) <= 1.0);
        QVERIFY(std::abs(number(model, 3, period) - 13.64) <= 0.01);
        QVERIFY(std::abs(number(model, 5, dv) - 10953.0) <= 1.0);
        QVERIFY(std::abs(number(model, 5, period) - 22.98) <= 0.01);
        // The coast after the last burn does not exist.
        QCOMPARE(model.data(model.index(4, a)).toString(), QStringLiteral("-"));
        QCOMPARE(model.data(model.index(4, a), ScheduleTableModel::ExactRole).toString(), QString());
    }

    // The same schedule in SI: 1960 ft/s = 597.4 m/s, 4831 mi = 7775 km (the foot and the
    // statute mile by definition), each within the figure's last digit.
    void unitsFollowTheSystem()
    {
        ScheduleTableModel model;
        model.setSchedule(figure48(), UnitSystem::SI);
        const int dv = column(model, QStringLiteral("dv"));
        const int a = column(model, QStringLiteral("coast_sma"));
        QVERIFY(model.headerData(dv, Qt::Horizontal).toString().endsWith(QStringLiteral("(m/s)")));
        QVERIFY(model.headerData(a, Qt::Horizontal).toString().endsWith(QStringLiteral("(km)")));
        QVERIFY(std::abs(number(model, 0, dv) - 1960.0 * 0.3048) <= 0.3048);
        QVERIFY(std::abs(number(model, 0, a) - 4831.0 * 1.609344) <= 1.609344);
    }

    // The model's columns are the schedule CSV's header, in its order.
    void headersAreTheScheduleCsvColumns_data()
    {
        QTest::addColumn<UnitSystem>("units");
        QTest::newRow("thesis") << UnitSystem::Thesis;
        QTest::newRow("si") << UnitSystem::SI;
    }
    void headersAreTheScheduleCsvColumns()
    {
        QFETCH(UnitSystem, units);
        ScheduleTableModel model;
        const Schedule s = figure48();
        model.setSchedule(s, units);
        QString header;
        for (const QString& line : QString::fromUtf8(io::scheduleCsvText(appendixBProblem(), s, units)).split(QLatin1Char('\n')))
            if (!line.startsWith(QLatin1Char('#'))) {
                header = line;
                break;
            }
        QStringList keys;
        for (int c = 0; c < model.columnCount(); ++c) {
            keys << model.headerData(c, Qt::Horizontal, ScheduleTableModel::KeyRole).toString();
            QVERIFY2(!model.headerData(c, Qt::Horizontal, Qt::ToolTipRole).toString().isEmpty(), qPrintable(keys.last()));
        }
        QCOMPARE(keys.join(QLatin1Char(',')), header);
    }

    // The clipboard's TSV: the headers, then each burn row's cells at full precision; what is
    // shown is that value to the column's decimals.
    void tsvIsTheModelsCells()
    {
        ScheduleTableModel model;
        const Schedule s = figure48();
        model.setSchedule(s, UnitSystem::Thesis);
        const QStringList lines = QString::fromUtf8(io::scheduleTsvText(appendixBProblem(), s, UnitSystem::Thesis)).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 1 + 5);
        const QStringList header = lines[0].split(QLatin1Char('\t'));
        QCOMPARE(header.size(), model.columnCount());
        for (int c = 0; c < model.columnCount(); ++c)
            QCOMPARE(header[c], model.headerData(c, Qt::Horizontal).toString());
        for (int r = 0; r < 5; ++r) {
            const QStringList cells = lines[r + 1].split(QLatin1Char('\t'));
            QCOMPARE(cells.size(), model.columnCount());
            for (int c = 0; c < model.columnCount(); ++c) {
                QCOMPARE(cells[c], model.data(model.index(r, c), ScheduleTableModel::ExactRole).toString());
                const QString shown = model.data(model.index(r, c)).toString();
                bool numeric = false;
                const double exact = cells[c].toDouble(&numeric);
                if (numeric && shown != QStringLiteral("-")) {
                    const int decimals = shown.contains(QLatin1Char('.')) ? static_cast<int>(shown.size() - shown.indexOf(QLatin1Char('.')) - 1) : 0;
                    QVERIFY(std::abs(shown.toDouble() - exact) <= 0.5 * std::pow(10.0, -decimals) * (1.0 + 1e-9));
                }
            }
        }
    }

    // Burn times over Tb_max (3.1-11) are marked: the 2-burn schedule to the same V_inf has
    // burns longer than the limit, Figure 4.8's five burns none.
    void overLimitMarksTheLongBurns()
    {
        for (int burns : {2, 5}) {
            const Schedule s = truthtest::thesisSchedule(appendixBProblem(), 5000.0 * ft, burns);
            ScheduleTableModel model;
            model.setSchedule(s, UnitSystem::Thesis);
            const int tb = column(model, QStringLiteral("burn_time_s"));
            int marked = 0;
            for (int r = 0; r < burns; ++r) {
                const bool over = s.burns[static_cast<std::size_t>(r)].burnTime > s.maxBurnTime;
                QCOMPARE(model.data(model.index(r, tb), ScheduleTableModel::OverLimitRole).toBool(), over);
                marked += over ? 1 : 0;
            }
            QCOMPARE(marked > 0, burns == 2);
        }
    }
};

QTEST_APPLESS_MAIN(TestScheduleTableModel)
#include "test_schedule_table_model.moc"
