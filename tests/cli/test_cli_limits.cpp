// perigee-cli limits: Appendix B and section 3.1 constants, Table 3.1, Table 4.1's families,
// and the family ranges' own structure, in each format.

#include "cli_harness.h"

using namespace clitest;

class TestCliLimits : public QObject {
    Q_OBJECT

private:
    static QJsonObject limits(double vinf)
    {
        const Run r = run(QStringLiteral("--units thesis --format json limits --vinf %1").arg(vinf));
        if (r.code != 0)
            qWarning("exit %d: %s", r.code, qPrintable(r.err));
        return json(r);
    }

    static QJsonObject family(const QJsonObject& limits, int n)
    {
        for (const auto& value : limits.value("families").toArray())
            if (value.toObject().value("n").toInt() == n)
                return value.toObject();
        return {};
    }

private slots:
    // Appendix B / section 3.1 as printed (tests/data/appendix-b.csv); the tolerance is one
    // unit of each printed last digit (2.561e4 is printed to 10 fps, 2.57e4 to 100 fps).
    void constants()
    {
        const QJsonObject l = limits(5000);
        CLI_VERIFY_NEAR(l.value("circular_speed").toDouble(), 25610.0, 10.0);
        CLI_VERIFY_NEAR(l.value("escape_speed").toDouble(), 36220.0, 10.0);
        CLI_VERIFY_NEAR(l.value("exhaust_velocity").toDouble(), 25700.0, 100.0);
        CLI_VERIFY_NEAR(l.value("circular_period_s").toDouble(), 5262.0, 1.0);
        CLI_VERIFY_NEAR(l.value("tb_max_s").toDouble(), 837.6, 0.1);
        CLI_VERIFY_NEAR(l.value("dv_imax").toDouble(), 2846.0, 1.0);
        CLI_VERIFY_NEAR(l.value("vinf_max_approx").toDouble(), 14640.0, 10.0);
        CLI_VERIFY_NEAR(l.value("total_impulse").toDouble(), 10953.0, 1.0);
        const QJsonObject problem = l.value("problem").toObject();
        CLI_VERIFY_NEAR(problem.value("mu").toDouble(), 1.4076e16, 1e5);
        CLI_VERIFY_NEAR(problem.value("parking_radius").toDouble(), 4063.2, 1e-6);
    }

    void table31_data()
    {
        QTest::addColumn<double>("vinf");
        QTest::addColumn<QString>("lower");
        QTest::addColumn<QString>("upper");
        const Csv table = readDataCsv(QStringLiteral("table-3.1.csv"));
        QVERIFY(table.rows.size() >= 4);
        for (std::size_t row = 0; row < table.rows.size(); ++row)
            QTest::newRow(qPrintable(table.at(row, "v_inf_fps") + QStringLiteral(" fps")))
                << table.number(row, "v_inf_fps") << table.at(row, "lower_N") << table.at(row, "upper_N");
    }

    // Table 3.1: the approximate solution's N limits; "inf" is null, "-" is no feasible N.
    void table31()
    {
        QFETCH(double, vinf);
        QFETCH(QString, lower);
        QFETCH(QString, upper);
        const QJsonObject l = limits(vinf);
        QVERIFY(l.contains("approx_min_burns"));
        QVERIFY(l.contains("approx_max_burns"));
        if (lower.isEmpty() && upper.isEmpty()) {
            QVERIFY(!l.value("approx_feasible").toBool());
            return;
        }
        QVERIFY(l.value("approx_feasible").toBool());
        QCOMPARE(l.value("approx_min_burns").toInt(), lower.toInt());
        if (upper == QLatin1String("inf"))
            QVERIFY(l.value("approx_max_burns").isNull());
        else
            QCOMPARE(l.value("approx_max_burns").toInt(), upper.toInt());
    }

    // Table 4.1 lists time-open schedules of N = 4..9 burns at 5000 fps and 4..8 at 10000 fps
    // whose first (longest) burn is shorter than Tb_max: those families reach V_inf and meet the
    // short-burn limit there.
    void table41Families()
    {
        const Csv table = readDataCsv(QStringLiteral("table-4.1.csv"));
        QVERIFY(table.rows.size() >= 10);
        for (std::size_t row = 0; row < table.rows.size(); ++row) {
            const double vinf = table.number(row, "v_inf_fps");
            const int n = static_cast<int>(table.number(row, "N"));
            QVERIFY(table.number(row, "Tb1_s") < 837.6);
            const QJsonObject f = family(limits(vinf), n);
            QVERIFY2(f.value("exists").toBool(), qPrintable(QStringLiteral("N = %1").arg(n)));
            QVERIFY2(f.value("reaches_vinf").toBool(), qPrintable(QStringLiteral("N = %1 at %2").arg(n).arg(vinf)));
            QVERIFY2(f.value("short_burn_ok").toBool(), qPrintable(QStringLiteral("N = %1 at %2").arg(n).arg(vinf)));
            QVERIFY(f.value("vinf_min").toDouble() <= vinf && vinf <= f.value("vinf_max").toDouble());
        }
    }

    // Structure that owes nothing to the code: one burn escapes iff dV1 >= VE - V0; a larger
    // first impulse makes every later one larger (3.2-19 at lambda = 0 is increasing in d_k
    // and x_k), so the families tile the dV1 axis: dV1_max(N + 1) = dV1_min(N). At the low end
    // of each family burn N ends exactly at escape speed: V_inf,min = 0.
    void familiesTile()
    {
        const QJsonObject l = limits(5000);
        const QJsonArray families = l.value("families").toArray();
        QVERIFY(families.size() >= 32); // N = 1 up to one past Table 3.1's upper limit, 31
        const double ve = l.value("escape_speed").toDouble();
        const double v0 = l.value("circular_speed").toDouble();
        CLI_VERIFY_NEAR(family(l, 1).value("dv1_min").toDouble(), ve - v0, 1e-6 * ve);
        for (int n = 1; n < families.size(); ++n) {
            const QJsonObject f = family(l, n);
            const QJsonObject next = family(l, n + 1);
            QCOMPARE(f.value("n").toInt(), n);
            QVERIFY(f.value("exists").toBool());
            CLI_VERIFY_NEAR(next.value("dv1_max").toDouble(), f.value("dv1_min").toDouble(), 1e-6 * ve);
            CLI_VERIFY_NEAR(f.value("vinf_min").toDouble(), 0.0, 1e-3);
        }
    }

    void csvAndTable()
    {
        const QJsonObject l = limits(5000);
        const Run r = run(QStringLiteral("--units thesis --format csv limits --vinf 5000"));
        QCOMPARE(r.code, 0);
        const Csv csv = parseCsv(r.out);
        QCOMPARE(qsizetype(csv.rows.size()), l.value("families").toArray().size());
        for (const char* column : {"n", "exists", "vinf_min_ft_s", "vinf_max_ft_s", "short_burn_vinf_min_ft_s", "short_burn_ok"})
            QVERIFY2(csv.column(QLatin1String(column)) >= 0, column);
        const auto values = csv.values();
        CLI_VERIFY_NEAR(values.at("tb_max_s").toDouble(), l.value("tb_max_s").toDouble(), 1e-9);
        QCOMPARE(values.at("approx_min_burns"), QStringLiteral("4"));
        QCOMPARE(values.at("approx_max_burns"), QStringLiteral("31"));
        for (std::size_t i = 0; i < csv.rows.size(); ++i) {
            const QJsonObject f = l.value("families").toArray().at(static_cast<qsizetype>(i)).toObject();
            CLI_VERIFY_NEAR(csv.number(i, "vinf_max_ft_s"), f.value("vinf_max").toDouble(), 1e-9 * 1e5);
        }
        // Unbounded upper limit (V_inf = 0, Table 3.1 "inf"): an empty field, never "inf".
        const Run zero = run(QStringLiteral("--units thesis --format csv limits --vinf 0"));
        QCOMPARE(zero.code, 0);
        QCOMPARE(parseCsv(zero.out).values().at("approx_max_burns"), QString());
        QVERIFY(!hasNonFinite(zero.out));

        const Run table = run(QStringLiteral("--units thesis limits --vinf 5000"));
        QCOMPARE(table.code, 0);
        for (const char* text : {"Tb_max = 837.6 s", "N from 4 to 31", "V_inf max (ft/s)", "dV1 min (ft/s)"})
            QVERIFY2(table.out.contains(QLatin1String(text)), text);
        const Run unbounded = run(QStringLiteral("--units thesis limits --vinf 0"));
        QVERIFY(unbounded.out.contains(QLatin1String("N from 4 to unbounded")));
    }
};

QTEST_GUILESS_MAIN(TestCliLimits)
#include "test_cli_limits.moc"
