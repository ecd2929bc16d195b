// perigee-cli schedule: the contract's keys in each format, and the numbers of Singleton's
// Figure 4.8 and Table 4.2 (tests/data) through the command line.

#include "cli_harness.h"

#include "perigee/io/report.h"

using namespace clitest;

class TestCliSchedule : public QObject {
    Q_OBJECT

private:
    static QJsonObject thesisSchedule(double lambda)
    {
        const Run r = run(QStringLiteral("--units thesis --format json schedule --vinf 5000 --burns 5 --lambda %1").arg(lambda));
        if (r.code != 0)
            qWarning("exit %d: %s", r.code, qPrintable(r.err));
        return json(r);
    }

private slots:
    void figure48_data()
    {
        QTest::addColumn<double>("lambda");
        QTest::newRow("lambda -5000 ft") << -5000.0;
        QTest::newRow("lambda 0 (time-open)") << 0.0;
        QTest::newRow("lambda 20000 ft") << 20000.0;
    }

    // Figure 4.8: every dV_Ik (fps), Tb_k (s), coast semimajor axis (mi) and period (h), and
    // T_s (h), for V_inf = 5000 fps, N = 5. Tolerance: one unit of the last printed figure (the
    // thesis truncates some values, e.g. 22.987 h printed 22.98, 2360.8 fps printed 2360).
    void figure48()
    {
        QFETCH(double, lambda);
        const QJsonObject s = thesisSchedule(lambda);
        QCOMPARE(s.value("n_burns").toInt(), 5);
        CLI_VERIFY_NEAR(s.value("vinf").toDouble(), 5000.0, 1e-6);
        CLI_VERIFY_NEAR(s.value("lambda").toDouble(), lambda, 1e-6);
        CLI_VERIFY_NEAR(s.value("total_impulse").toDouble(), 10953.0, 1.0);
        const QJsonArray burns = s.value("burns").toArray();
        const QJsonArray coasts = s.value("coasts").toArray();
        QCOMPARE(burns.size(), 5);
        QCOMPARE(coasts.size(), 4);
        CLI_VERIFY_NEAR(s.value("dv1").toDouble(), burns.at(0).toObject().value("dv").toDouble(), 1e-9);

        const Csv figure = readDataCsv(QStringLiteral("figure-4.8.csv"));
        int checked = 0;
        for (std::size_t row = 0; row < figure.rows.size(); ++row) {
            if (figure.number(row, "lambda") != lambda)
                continue;
            const int k = static_cast<int>(figure.number(row, "k"));
            const QJsonObject burn = burns.at(k - 1).toObject();
            const QJsonObject coast = coasts.at(k - 1).toObject();
            QCOMPARE(burn.value("k").toInt(), k);
            QCOMPARE(coast.value("k").toInt(), k);
            CLI_VERIFY_NEAR(burn.value("dv").toDouble(), figure.number(row, "dV_Ik_fps"), 1.0);
            CLI_VERIFY_NEAR(burn.value("burn_time_s").toDouble(), figure.number(row, "Tb_s"), 1.0);
            // Semimajor axes are printed to four or five figures: 20980 is 20983.9 to four.
            const double sma = figure.number(row, "coast_a_mi");
            const double smaStep = sma >= 10000.0 && std::fmod(sma, 10.0) == 0.0 ? 10.0 : 1.0;
            CLI_VERIFY_NEAR(coast.value("sma").toDouble(), sma, smaStep);
            CLI_VERIFY_NEAR(coast.value("period_h").toDouble(), figure.number(row, "coast_T_h"), 0.01);
            CLI_VERIFY_NEAR(s.value("transfer_time_h").toDouble(), figure.number(row, "T_s_h"), 0.01);
            ++checked;
        }
        QCOMPARE(checked, 4);
        // Appendix B: Tb_max = 837.6 s; every burn of Figure 4.8 is shorter (its longest is 610 s).
        CLI_VERIFY_NEAR(s.value("max_burn_time_s").toDouble(), 837.6, 0.05);
        QVERIFY(s.value("short_burn_ok").toBool());
    }

    void table42_data() { figure48_data(); }

    // Table 4.2: burn times (1 s) and correction factors f_k (+-1 in the fifth decimal, plus
    // half a unit of rounding) of all five burns.
    void table42()
    {
        QFETCH(double, lambda);
        const QJsonArray burns = thesisSchedule(lambda).value("burns").toArray();
        QCOMPARE(burns.size(), 5);
        const Csv table = readDataCsv(QStringLiteral("table-4.2.csv"));
        int checked = 0;
        for (std::size_t row = 0; row < table.rows.size(); ++row) {
            if (table.number(row, "lambda") != lambda)
                continue;
            const int k = static_cast<int>(table.number(row, "k"));
            const QJsonObject burn = burns.at(k - 1).toObject();
            CLI_VERIFY_NEAR(burn.value("burn_time_s").toDouble(), table.number(row, "Tb_s"), 1.0);
            CLI_VERIFY_NEAR(burn.value("correction_factor").toDouble(), table.number(row, "f_k"), 1.5e-5);
            ++checked;
        }
        QCOMPARE(checked, 5);
    }

    // The known inconsistency (tests/data/README.md): the CLI reports (2.1-4) as written,
    // 8.91 mi for burn 1 of the time-open schedule, not Table 4.2's 9.38 mi (about 5 % more).
    void radialDisplacementFollowsEquation()
    {
        const QJsonArray burns = thesisSchedule(0.0).value("burns").toArray();
        const double d1 = burns.at(0).toObject().value("radial_displacement").toDouble();
        CLI_VERIFY_NEAR(d1, 8.91, 0.01);
        QVERIFY(std::abs(d1 - 9.38) > 0.4);
    }

    void jsonKeys()
    {
        const QJsonObject s = thesisSchedule(0.0);
        for (const char* key : {"units", "vinf", "n_burns", "lambda", "dv1", "total_impulse", "gravity_loss", "transfer_time_h",
                                "short_burn_ok", "max_burn_time_s", "burns", "coasts"})
            QVERIFY2(s.contains(QLatin1String(key)), key);
        for (const auto& value : s.value("burns").toArray())
            for (const char* key : {"k", "dv", "burn_time_s", "start_mass_fraction", "correction_factor", "radial_displacement"})
                QVERIFY2(value.toObject().contains(QLatin1String(key)), key);
        for (const auto& value : s.value("coasts").toArray())
            for (const char* key : {"k", "sma", "period_h"})
                QVERIFY2(value.toObject().contains(QLatin1String(key)), key);
        const QJsonObject units = s.value("units").toObject();
        QCOMPARE(units.value("speed").toString(), QStringLiteral("ft/s"));
        QCOMPARE(units.value("distance").toString(), QStringLiteral("mi"));
        QCOMPARE(units.value("lambda").toString(), QStringLiteral("ft"));
        // Burn 1 starts from the full mass m0.
        QCOMPARE(s.value("burns").toArray().at(0).toObject().value("start_mass_fraction").toDouble(), 1.0);
    }

    // The CSV carries the same numbers as the JSON: one row per burn with the coast after it.
    void csvMatchesJson()
    {
        const QJsonObject s = thesisSchedule(-5000.0);
        const Run r = run(QStringLiteral("--units thesis --format csv schedule --vinf 5000 --burns 5 --lambda -5000"));
        QCOMPARE(r.code, 0);
        const Csv csv = parseCsv(r.out);
        QCOMPARE(csv.header,
                 QStringList({"k", "dv_ft_s", "burn_time_s", "start_mass_fraction", "correction_factor", "radial_displacement_mi",
                              "gravity_loss_ft_s", "short_burn_ok", "coast_sma_mi", "coast_period_h"}));
        QCOMPARE(csv.rows.size(), std::size_t(5));
        const QJsonArray burns = s.value("burns").toArray();
        const QJsonArray coasts = s.value("coasts").toArray();
        for (std::size_t i = 0; i < 5; ++i) {
            const QJsonObject burn = burns.at(static_cast<qsizetype>(i)).toObject();
            CLI_VERIFY_NEAR(csv.number(i, "dv_ft_s"), burn.value("dv").toDouble(), 1e-9);
            CLI_VERIFY_NEAR(csv.number(i, "burn_time_s"), burn.value("burn_time_s").toDouble(), 1e-9);
            CLI_VERIFY_NEAR(csv.number(i, "correction_factor"), burn.value("correction_factor").toDouble(), 1e-12);
            CLI_VERIFY_NEAR(csv.number(i, "radial_displacement_mi"), burn.value("radial_displacement").toDouble(), 1e-9);
            if (i < 4) {
                CLI_VERIFY_NEAR(csv.number(i, "coast_sma_mi"), coasts.at(static_cast<qsizetype>(i)).toObject().value("sma").toDouble(), 1e-9);
                CLI_VERIFY_NEAR(csv.number(i, "coast_period_h"), coasts.at(static_cast<qsizetype>(i)).toObject().value("period_h").toDouble(), 1e-12);
            } else {
                QVERIFY(csv.at(i, "coast_sma_mi").isEmpty());
            }
        }
        const auto values = csv.values();
        QCOMPARE(values.at("n_burns"), QStringLiteral("5"));
        CLI_VERIFY_NEAR(values.at("transfer_time_h").toDouble(), 27.02, 0.01);
        CLI_VERIFY_NEAR(values.at("gravity_loss").toDouble(), s.value("gravity_loss").toDouble(), 1e-9);
    }

    // The GUI's schedule export calls perigee::io::scheduleJsonText / scheduleCsvText: the same
    // bytes as the CLI prints for the same problem.
    void exportIdentity()
    {
        const perigee::CentralBody* body = perigee::findBody("thesis-earth");
        QVERIFY(body);
        const perigee::EscapeProblem problem{body->gravitationalParameter, body->radius + body->defaultAltitude, 0.1, 800.0};
        const auto result = perigee::solveForVinf(problem, 5000 * kFoot, 5, -5000 * kFoot);
        QVERIFY(result.ok() && result.schedule);
        const Run j = run(QStringLiteral("--units thesis --format json schedule --vinf 5000 --burns 5 --lambda -5000"));
        QCOMPARE(j.out.toUtf8(), perigee::io::scheduleJsonText(problem, *result.schedule, perigee::UnitSystem::Thesis));
        const Run c = run(QStringLiteral("--units thesis --format csv schedule --vinf 5000 --burns 5 --lambda -5000"));
        QCOMPARE(c.out.toUtf8(), perigee::io::scheduleCsvText(problem, *result.schedule, perigee::UnitSystem::Thesis));
    }

    void table()
    {
        const Run r = run(QStringLiteral("--units thesis schedule --vinf 5000 --burns 5 --lambda -5000"));
        QCOMPARE(r.code, 0);
        for (const char* header : {"dV (ft/s)", "Tb (s)", "d (mi)", "coast a (mi)", "coast T (h)", "transfer time 27.02"})
            QVERIFY2(r.out.contains(QLatin1String(header)), header);
        // Figure 4.8's first burn, 2042 fps and 610 s, to the table's one decimal.
        QVERIFY(r.out.contains(QLatin1String("2041.6")) || r.out.contains(QLatin1String("2042.")));
        const Run si = run(QStringLiteral("schedule --vinf 1524 --burns 5"));
        QCOMPARE(si.code, 0);
        for (const char* header : {"dV (m/s)", "d (km)", "coast a (km)"})
            QVERIFY2(si.out.contains(QLatin1String(header)), header);
    }

    // A required transfer time solves lambda: Figure 4.8 gives T_s = 27.02 h at lambda = -5000 ft
    // and 18.79 h at 20000 ft. dT_s/dlambda there is about -8e-4 and -2e-4 h/ft (the figure's
    // own three cases), so the printed T_s's 0.01 h pins lambda to tens of feet.
    void transferTime_data()
    {
        QTest::addColumn<double>("hours");
        QTest::addColumn<double>("lambda");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("27.02 h") << 27.02 << -5000.0 << 50.0;
        QTest::newRow("18.79 h") << 18.79 << 20000.0 << 100.0;
    }

    void transferTime()
    {
        QFETCH(double, hours);
        QFETCH(double, lambda);
        QFETCH(double, tolerance);
        const Run r = run(QStringLiteral("--units thesis --format json schedule --vinf 5000 --burns 5 --transfer-time %1").arg(hours));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject s = json(r);
        CLI_VERIFY_NEAR(s.value("transfer_time_h").toDouble(), hours, 1e-6);
        CLI_VERIFY_NEAR(s.value("lambda").toDouble(), lambda, tolerance);
    }

    // Table 3.1: at V_inf = 5000 fps no fewer than 4 burns meet the short-burn limit, so three
    // cannot: exit 3 with the reason, quoting Tb_max = 837.6 s (Appendix B).
    void shortBurnExits3()
    {
        const Run r = run(QStringLiteral("--units thesis schedule --vinf 5000 --burns 3"));
        QCOMPARE(r.code, 3);
        QVERIFY(r.out.isEmpty());
        QVERIFY2(r.err.contains(QLatin1String("837.6")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QLatin1String("burn 1")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QLatin1String("Tb_max")), qPrintable(r.err));
    }

    // V_inf out of the 5-burn family's range. Each step of (3.2-19) at lambda = 0 multiplies the
    // impulse by sqrt((r^2 + 2r)/3), r = exp(d/c) < exp((VE - V0)/c) = 1.51 while the orbit is
    // bound, i.e. by at most 1.33; so burn 5 adds at most 1.33 (VE - V0) = 14100 fps to a
    // perigee speed below VE = 36220 fps, and V_inf <= sqrt(50330^2 - 36220^2) < 35000 fps.
    void vinfOutOfFamilyExits3()
    {
        const Run r = run(QStringLiteral("--units thesis schedule --vinf 100000 --burns 5"));
        QCOMPARE(r.code, 3);
        QVERIFY(r.out.isEmpty());
        QVERIFY(!r.err.isEmpty());
        QVERIFY2(r.err.contains(QLatin1String("5-burn")), qPrintable(r.err));
        QVERIFY(!hasNonFinite(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCliSchedule)
#include "test_cli_schedule.moc"
