// perigee-cli depart: the aimed departure's keys in each format, the round trip of the
// printed answer (achieved = target), the units of --c3 / --vinf, J2 on/off/VALUE, and the
// exits 2 (bad input, with the range) and 3 (a DLA no plane of the inclination reaches).

#include "cli_harness.h"

#include "perigee/io/departure_report.h"
#include "perigee/io/report.h"

#include <set>

using namespace clitest;

namespace {

const QString kCase = QStringLiteral("--body earth --altitude 407 --fw 0.2 --isp 450 --format json depart --rla 40 --dla 20 "
                                     "--inclination 28.5 --burns 3 ");

double wrap180(double deg) { return std::remainder(deg, 360.0); }

} // namespace

class TestCliDepart : public QObject {
    Q_OBJECT

private slots:
    void jsonKeysAndRoundTrip()
    {
        const Run r = run(kCase + QStringLiteral("--c3 14.0625"));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(!hasNonFinite(r.out));
        const QJsonObject o = json(r);
        for (const char* key : {"units", "target", "status", "least_inclination_deg", "solutions", "j2", "inclination_deg"})
            QVERIFY2(o.contains(QLatin1String(key)), key);
        QCOMPARE(o.value("status").toString(), QStringLiteral("ok"));
        QCOMPARE(o.value("units").toObject().value("c3").toString(), QStringLiteral("km^2/s^2"));
        // The earth preset's J2 is JGM-3's 1.08262668e-3 at 6378.137 km.
        CLI_VERIFY_NEAR(o.value("j2").toObject().value("value").toDouble(), 1.08262668e-3, 1e-15);
        CLI_VERIFY_NEAR(o.value("j2").toObject().value("reference_radius").toDouble(), 6378.137, 1e-9);
        const QJsonArray solutions = o.value("solutions").toArray();
        QCOMPARE(solutions.size(), 2);
        QCOMPARE(solutions.at(0).toObject().value("branch").toString(), QStringLiteral("ascending"));
        QCOMPARE(solutions.at(1).toObject().value("branch").toString(), QStringLiteral("descending"));
        for (const auto& value : solutions) {
            const QJsonObject s = value.toObject();
            for (const char* key : {"branch", "status", "reason", "raan_deg", "ignition_arg_latitude_deg", "no_j2",
                                    "miss_if_j2_ignored_deg", "achieved", "total_time_h", "burns"})
                QVERIFY2(s.contains(QLatin1String(key)), key);
            const QJsonObject achieved = s.value("achieved").toObject();
            CLI_VERIFY_NEAR(wrap180(achieved.value("rla_deg").toDouble() - 40.0), 0.0, 1e-6);
            CLI_VERIFY_NEAR(achieved.value("dla_deg").toDouble(), 20.0, 1e-6);
            CLI_VERIFY_NEAR(achieved.value("c3").toDouble(), 14.0625, 1e-8);
            // The J2 bias is the difference of the two answers.
            const QJsonObject noJ2 = s.value("no_j2").toObject();
            CLI_VERIFY_NEAR(wrap180(s.value("raan_deg").toDouble() - noJ2.value("raan_deg").toDouble()),
                            s.value("j2_bias").toObject().value("raan_deg").toDouble(), 1e-8);
            QVERIFY(s.value("miss_if_j2_ignored_deg").toDouble() > 0.0);
            const QJsonArray burns = s.value("burns").toArray();
            QCOMPARE(burns.size(), 3);
            for (const char* key : {"k", "apse_ra_deg", "apse_dec_deg", "raan_deg"})
                QVERIFY2(burns.at(0).toObject().contains(QLatin1String(key)), key);
        }
    }

    // --schedule design: the design engine's burns flown and aimed; the JSON says so, and the
    // printed answer hits the target as the singleton one does (to 1e-6 deg).
    void designSchedule()
    {
        const Run r = run(kCase + QStringLiteral("--c3 14.0625 --schedule design"));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = json(r);
        QCOMPARE(o.value("schedule").toString(), QStringLiteral("design"));
        QCOMPARE(o.value("schedule_status").toString(), QStringLiteral("ok"));
        const QJsonArray solutions = o.value("solutions").toArray();
        QCOMPARE(solutions.size(), 2);
        for (const auto& value : solutions) {
            const QJsonObject s = value.toObject();
            QCOMPARE(s.value("status").toString(), QStringLiteral("ok"));
            const QJsonObject achieved = s.value("achieved").toObject();
            CLI_VERIFY_NEAR(wrap180(achieved.value("rla_deg").toDouble() - 40.0), 0.0, 1e-6);
            CLI_VERIFY_NEAR(achieved.value("dla_deg").toDouble(), 20.0, 1e-6);
            CLI_VERIFY_NEAR(achieved.value("c3").toDouble(), 14.0625, 1e-6);
            QCOMPARE(s.value("burns").toArray().size(), 3);
        }
        const Run singleton = run(kCase + QStringLiteral("--c3 14.0625"));
        QCOMPARE(json(singleton).value("schedule").toString(), QStringLiteral("singleton"));
        const Run table = run(QString(kCase).replace(QStringLiteral("--format json"), QStringLiteral("--format table")) +
                              QStringLiteral("--c3 14.0625 --schedule design"));
        QVERIFY2(table.code == 0, qPrintable(table.err));
        QVERIFY2(table.out.contains(QStringLiteral("design engine")), qPrintable(table.out));
        const Run csv = run(QString(kCase).replace(QStringLiteral("--format json"), QStringLiteral("--format csv")) +
                            QStringLiteral("--c3 14.0625 --schedule design"));
        QVERIFY2(csv.out.contains(QStringLiteral("schedule=design")), qPrintable(csv.out));
    }

    // The keys written (over a plain run, an out-of-range one and one with windows) are the
    // listed io::departureJsonKeys() plus io::commonJsonKeys(), and --help prints the list.
    void writtenKeysAreTheListedKeys()
    {
        std::set<QString> written;
        QString far = kCase;
        far.replace(QStringLiteral("--dla 20"), QStringLiteral("--dla 60"));
        for (const QString& line : {kCase + QStringLiteral("--c3 14.0625"), far + QStringLiteral("--c3 14.0625"),
                                    kCase + QStringLiteral("--c3 14.0625 --raan-at-epoch 1.5 --arg-latitude-at-epoch 10 --window-h 720")}) {
            const Run r = run(line);
            QVERIFY2(r.code == 0 || r.code == 3, qPrintable(r.err));
            flatten(json(r), QString(), written);
        }
        std::set<QString> listed = specPaths(perigee::io::departureJsonKeys());
        for (const QString& common : specPaths(perigee::io::commonJsonKeys()))
            listed.insert(common);
        QStringList extra, missing;
        for (const QString& k : written)
            if (!listed.count(k))
                extra << k;
        for (const QString& k : listed)
            if (!written.count(k))
                missing << k;
        QVERIFY2(extra.isEmpty(), qPrintable(QStringLiteral("written but not listed: ") + extra.join(QStringLiteral(", "))));
        QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("listed but never written: ") + missing.join(QStringLiteral(", "))));
        QVERIFY(run(QStringLiteral("depart --help")).out.contains(perigee::io::departureJsonKeys()));
    }

    // --vinf V is --c3 V^2; thesis units take C3 in ft^2/s^2 (exact foot, 1959).
    void targetUnits()
    {
        const QJsonObject c3 = json(run(kCase + QStringLiteral("--c3 14.0625")));
        const QJsonObject vinf = json(run(kCase + QStringLiteral("--vinf 3750")));
        const double ftPerKm = 1000.0 / kFoot;
        const QString thesisCase = QStringLiteral("--units thesis --body earth --altitude %1 --fw 0.2 --isp 450 --format json depart "
                                                  "--rla 40 --dla 20 --inclination 28.5 --burns 3 --c3 %2")
                                       .arg(407.0e3 / kMile, 0, 'g', 17)
                                       .arg(14.0625 * ftPerKm * ftPerKm, 0, 'g', 17);
        const Run thesis = run(thesisCase);
        QVERIFY2(thesis.code == 0, qPrintable(thesis.err));
        const QJsonObject t = json(thesis);
        QCOMPARE(t.value("units").toObject().value("c3").toString(), QStringLiteral("ft^2/s^2"));
        for (int i = 0; i < 2; ++i) {
            const double raan = c3.value("solutions").toArray().at(i).toObject().value("raan_deg").toDouble();
            CLI_VERIFY_NEAR(vinf.value("solutions").toArray().at(i).toObject().value("raan_deg").toDouble(), raan, 1e-9);
            CLI_VERIFY_NEAR(t.value("solutions").toArray().at(i).toObject().value("raan_deg").toDouble(), raan, 1e-7);
        }
    }

    void j2OffAndCustom()
    {
        const QJsonObject off = json(run(kCase + QStringLiteral("--c3 14.0625 --j2 off")));
        QCOMPARE(off.value("status").toString(), QStringLiteral("ok"));
        for (const auto& value : off.value("solutions").toArray()) {
            const QJsonObject s = value.toObject();
            QCOMPARE(s.value("raan_deg").toDouble(), s.value("no_j2").toObject().value("raan_deg").toDouble());
            QCOMPARE(s.value("miss_if_j2_ignored_deg").toDouble(), 0.0);
        }
        // A custom --mu has no J2 unless --j2 VALUE --j2-radius X gives one.
        const QString custom = QStringLiteral("--mu 3.986004418e14 --radius 6785.137 --fw 0.2 --isp 450 --format json depart --rla 40 "
                                              "--dla 20 --inclination 28.5 --burns 3 --c3 14.0625");
        const QJsonObject none = json(run(custom));
        QCOMPARE(none.value("j2").toObject().value("value").toDouble(), 0.0);
        const Run given = run(custom + QStringLiteral(" --j2 1.08262668e-3 --j2-radius 6378.137"));
        QVERIFY2(given.code == 0, qPrintable(given.err));
        const QJsonObject g = json(given);
        const QJsonObject preset = json(run(kCase + QStringLiteral("--c3 14.0625")));
        // The same field as the earth preset, so the same answer.
        CLI_VERIFY_NEAR(g.value("solutions").toArray().at(0).toObject().value("raan_deg").toDouble(),
                        preset.value("solutions").toArray().at(0).toObject().value("raan_deg").toDouble(), 1e-9);
    }

    void csvAndTable()
    {
        QString csvCase = kCase;
        csvCase.replace(QStringLiteral("--format json"), QStringLiteral("--format csv"));
        const Run r = run(csvCase + QStringLiteral("--c3 14.0625"));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(!hasNonFinite(r.out));
        const Csv csv = parseCsv(r.out);
        QCOMPARE(csv.header, (QStringList{"branch", "k", "start_time_s", "burn_time_s", "apse_ra_deg", "apse_dec_deg", "raan_deg",
                                          "inclination_deg"}));
        QCOMPARE(static_cast<int>(csv.rows.size()), 6);
        QVERIFY(r.out.contains(QStringLiteral("achieved_c3_km2_s2=14.0625")));
        QString tableCase = kCase;
        tableCase.replace(QStringLiteral("--format json"), QString());
        const Run t = run(tableCase + QStringLiteral("--c3 14.0625"));
        QVERIFY2(t.code == 0, qPrintable(t.err));
        QVERIFY(t.out.contains(QStringLiteral("ascending")) && t.out.contains(QStringLiteral("descending")));
        QVERIFY(t.out.contains(QStringLiteral("C3 (km^2/s^2)")));
        QVERIFY(!hasNonFinite(t.out));
    }

    // Windows: the node 3 deg ahead of the ascending answer regresses onto it in
    // 3 deg / (7.0 deg/day) ~ 10 h (the secular rate on the 407 km, 28.5 deg circle).
    void windows()
    {
        const QJsonObject plain = json(run(kCase + QStringLiteral("--c3 14.0625")));
        const double raan = plain.value("solutions").toArray().at(0).toObject().value("raan_deg").toDouble();
        const Run r = run(kCase + QStringLiteral("--c3 14.0625 --raan-at-epoch %1 --arg-latitude-at-epoch 10 --window-h 24")
                                      .arg(std::remainder(raan + 3.0, 360.0), 0, 'g', 12));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonArray solutions = json(r).value("solutions").toArray();
        const QJsonArray asc = solutions.at(0).toObject().value("windows").toArray();
        QCOMPARE(asc.size(), 1);
        const QJsonObject w = asc.at(0).toObject();
        for (const char* key : {"branch", "start_h", "loiter_revolutions", "raan_deg", "raan_error_deg"})
            QVERIFY2(w.contains(QLatin1String(key)), key);
        const double rate = 1.5 * std::sqrt(3.986004418e14 / std::pow(6785.137e3, 3)) * 1.08262668e-3 *
                            std::pow(6378.137 / 6785.137, 2) * std::cos(28.5 * M_PI / 180.0) * 180.0 / M_PI * 3600.0; // deg/h
        CLI_VERIFY_NEAR(w.value("start_h").toDouble(), 3.0 / rate, 0.05 * 3.0 / rate + 1.6); // + half a 1.55 h period
        QVERIFY(solutions.at(1).toObject().value("windows").toArray().isEmpty());
        QCOMPARE(run(kCase + QStringLiteral("--c3 14.0625 --window-h 24")).code, 2);
    }

    // |DLA| > min(i, 180 - i): exit 3 with the reason and least_inclination_deg = |DLA|.
    void unreachableDeclinationExits3()
    {
        QString c = kCase;
        c.replace(QStringLiteral("--dla 20"), QStringLiteral("--dla -35"));
        const Run r = run(c + QStringLiteral("--c3 14.0625"));
        QCOMPARE(r.code, 3);
        QVERIFY(r.err.contains(QStringLiteral("DLA")));
        const QJsonObject o = json(r);
        QCOMPARE(o.value("status").toString(), QStringLiteral("out_of_range"));
        QCOMPARE(o.value("least_inclination_deg").toDouble(), 35.0);
        QVERIFY(o.value("solutions").toArray().isEmpty());
    }

    // 100 right-hand-side evaluations (the least budget) are about 16 Dormand-Prince steps, too
    // few for even the first of three burns of several minutes at the 1e-10 tolerance: the flight
    // stops as not converged, and its reason names the option that raises the budget.
    void tinyBudgetNamesItsOption()
    {
        const Run r = run(kCase + QStringLiteral("--c3 14.0625 --max-evaluations 100"));
        QCOMPARE(r.code, 3);
        const QJsonObject o = json(r);
        QCOMPARE(o.value("status").toString(), QStringLiteral("not_converged"));
        QVERIFY2(o.value("reason").toString().contains(QStringLiteral("(--max-evaluations)")), qPrintable(o.value("reason").toString()));
        QVERIFY(!o.value("reason").toString().contains(QStringLiteral("maxFunctionEvaluations")));
    }

    void badInputExits2_data()
    {
        QTest::addColumn<QString>("arguments");
        QTest::addColumn<QString>("named");
        const QString base = QStringLiteral("--body earth depart --burns 3 ");
        QTest::newRow("dla over 90") << base + "--c3 10 --rla 0 --dla 95 --inclination 28.5" << "--dla";
        QTest::newRow("dla under -90") << base + "--c3 10 --rla 0 --dla -90.5 --inclination 28.5" << "--dla";
        QTest::newRow("inclination over 180") << base + "--c3 10 --rla 0 --dla 0 --inclination 181" << "--inclination";
        QTest::newRow("inclination negative") << base + "--c3 10 --rla 0 --dla 0 --inclination -1" << "--inclination";
        QTest::newRow("c3 zero") << base + "--c3 0 --rla 0 --dla 0 --inclination 28.5" << "--c3";
        QTest::newRow("c3 negative") << base + "--c3 -4 --rla 0 --dla 0 --inclination 28.5" << "--c3";
        QTest::newRow("vinf zero") << base + "--vinf 0 --rla 0 --dla 0 --inclination 28.5" << "--vinf";
        QTest::newRow("c3 and vinf") << base + "--c3 10 --vinf 3000 --rla 0 --dla 0 --inclination 28.5" << "--c3";
        QTest::newRow("no target") << base + "--rla 0 --dla 0 --inclination 28.5" << "--c3";
        QTest::newRow("no dla") << base + "--c3 10 --rla 0 --inclination 28.5" << "--dla";
        QTest::newRow("bound apogee target") << base + "--apogee-altitude 30000 --rla 0 --dla 0 --inclination 28.5" << "C3 > 0";
        QTest::newRow("c3 nan") << base + "--c3 nan --rla 0 --dla 0 --inclination 28.5" << "--c3";
        QTest::newRow("j2 on without a model")
            << "--mu 3.986e14 --radius 7000 depart --burns 3 --c3 10 --rla 0 --dla 0 --inclination 28.5 --j2 on" << "--j2";
        QTest::newRow("j2 value without radius")
            << "--mu 3.986e14 --radius 7000 depart --burns 3 --c3 10 --rla 0 --dla 0 --inclination 28.5 --j2 1e-3" << "--j2-radius";
        QTest::newRow("j2 huge") << base + "--c3 10 --rla 0 --dla 0 --inclination 28.5 --j2 0.5" << "--j2";
        QTest::newRow("j2 word") << base + "--c3 10 --rla 0 --dla 0 --inclination 28.5 --j2 maybe" << "--j2";
        QTest::newRow("schedule word") << base + "--c3 10 --rla 0 --dla 0 --inclination 28.5 --schedule best" << "--schedule";
        QTest::newRow("design with steering")
            << base + "--c3 10 --rla 0 --dla 0 --inclination 28.5 --schedule design --steering tangent" << "--steering";
        QTest::newRow("steering all") << base + "--c3 10 --rla 0 --dla 0 --inclination 28.5 --steering all" << "--steering";
        QTest::newRow("budget under 100") << base + "--c3 10 --rla 0 --dla 0 --inclination 28.5 --max-evaluations 99"
                                          << "--max-evaluations";
    }
    void badInputExits2()
    {
        QFETCH(QString, arguments);
        QFETCH(QString, named);
        const Run r = run(arguments);
        QVERIFY2(r.code == 2, qPrintable(QStringLiteral("exit %1: %2").arg(r.code).arg(r.err)));
        QVERIFY2(r.err.contains(named), qPrintable(r.err));
        QVERIFY(!hasNonFinite(QString(r.err).remove(QStringLiteral("'nan'"))));
    }
};

QTEST_GUILESS_MAIN(TestCliDepart)
#include "test_cli_depart.moc"
