// perigee-cli units: the same case asked in SI and in thesis units gives the same answers
// after conversion with the exact factors 1 ft = 0.3048 m and 1 mi = 1609.344 m; inputs in
// either system describe the same problem.

#include "cli_harness.h"

using namespace clitest;

class TestCliUnits : public QObject {
    Q_OBJECT

private:
    static QJsonObject jsonOf(const QString& commandLine)
    {
        const Run r = run(commandLine);
        if (r.code != 0)
            qWarning("exit %d: %s", r.code, qPrintable(r.err));
        return json(r);
    }

    static void compare(double si, double thesis, double factor, const char* what)
    {
        const double expected = thesis * factor;
        if (!(std::abs(si - expected) <= 1e-9 * std::max(1.0, std::abs(expected))))
            QFAIL(qPrintable(QStringLiteral("%1: si %2, thesis %3 x %4 = %5").arg(QLatin1String(what)).arg(si, 0, 'g', 15)
                                 .arg(thesis, 0, 'g', 15).arg(factor).arg(expected, 0, 'g', 15)));
    }

private slots:
    void unitNames()
    {
        const QJsonObject si = jsonOf(QStringLiteral("--format json limits --vinf 0")).value("units").toObject();
        QCOMPARE(si.value("speed").toString(), QStringLiteral("m/s"));
        QCOMPARE(si.value("distance").toString(), QStringLiteral("km"));
        QCOMPARE(si.value("lambda").toString(), QStringLiteral("m"));
        QCOMPARE(si.value("time").toString(), QStringLiteral("s"));
        QCOMPARE(si.value("period").toString(), QStringLiteral("h"));
        const QJsonObject thesis = jsonOf(QStringLiteral("--units thesis --format json limits --vinf 0")).value("units").toObject();
        QCOMPARE(thesis.value("speed").toString(), QStringLiteral("ft/s"));
        QCOMPARE(thesis.value("distance").toString(), QStringLiteral("mi"));
        QCOMPARE(thesis.value("lambda").toString(), QStringLiteral("ft"));
    }

    // 5000 ft/s = 1524 m/s and -5000 ft = -1524 m exactly.
    void scheduleSiMatchesThesis()
    {
        const QJsonObject t = jsonOf(QStringLiteral("--units thesis --format json schedule --vinf 5000 --burns 5 --lambda -5000"));
        const QJsonObject s = jsonOf(QStringLiteral("--units si --format json schedule --vinf 1524 --burns 5 --lambda -1524"));
        QCOMPARE(s.value("n_burns").toInt(), t.value("n_burns").toInt());
        for (const char* key : {"vinf", "dv1", "total_impulse", "gravity_loss"})
            compare(s.value(key).toDouble(), t.value(key).toDouble(), kFoot, key);
        compare(s.value("lambda").toDouble(), t.value("lambda").toDouble(), kFoot, "lambda");
        for (const char* key : {"transfer_time_h", "max_burn_time_s"})
            compare(s.value(key).toDouble(), t.value(key).toDouble(), 1.0, key);
        compare(s.value("problem").toObject().value("parking_radius").toDouble(),
                t.value("problem").toObject().value("parking_radius").toDouble(), kMile / 1000.0, "parking_radius");
        compare(s.value("problem").toObject().value("mu").toDouble(), t.value("problem").toObject().value("mu").toDouble(),
                kFoot * kFoot * kFoot, "mu");
        const QJsonArray sb = s.value("burns").toArray();
        const QJsonArray tb = t.value("burns").toArray();
        QCOMPARE(sb.size(), tb.size());
        for (qsizetype i = 0; i < sb.size(); ++i) {
            const QJsonObject a = sb.at(i).toObject();
            const QJsonObject b = tb.at(i).toObject();
            compare(a.value("dv").toDouble(), b.value("dv").toDouble(), kFoot, "dv");
            compare(a.value("radial_displacement").toDouble(), b.value("radial_displacement").toDouble(), kMile / 1000.0,
                    "radial_displacement");
            for (const char* key : {"burn_time_s", "start_mass_fraction", "correction_factor"})
                compare(a.value(key).toDouble(), b.value(key).toDouble(), 1.0, key);
        }
        const QJsonArray sc = s.value("coasts").toArray();
        const QJsonArray tc = t.value("coasts").toArray();
        QCOMPARE(sc.size(), tc.size());
        for (qsizetype i = 0; i < sc.size(); ++i) {
            compare(sc.at(i).toObject().value("sma").toDouble(), tc.at(i).toObject().value("sma").toDouble(), kMile / 1000.0, "sma");
            compare(sc.at(i).toObject().value("period_h").toDouble(), tc.at(i).toObject().value("period_h").toDouble(), 1.0,
                    "period_h");
        }
    }

    void limitsSiMatchesThesis()
    {
        const QJsonObject t = jsonOf(QStringLiteral("--units thesis --format json limits --vinf 5000"));
        const QJsonObject s = jsonOf(QStringLiteral("--format json limits --vinf 1524"));
        for (const char* key : {"vinf", "total_impulse", "circular_speed", "escape_speed", "exhaust_velocity", "dv_imax",
                                "vinf_max_approx"})
            compare(s.value(key).toDouble(), t.value(key).toDouble(), kFoot, key);
        for (const char* key : {"tb_max_s", "circular_period_s"})
            compare(s.value(key).toDouble(), t.value(key).toDouble(), 1.0, key);
        QCOMPARE(s.value("approx_min_burns").toInt(), t.value("approx_min_burns").toInt());
        QCOMPARE(s.value("approx_max_burns").toInt(), t.value("approx_max_burns").toInt());
        const QJsonArray sf = s.value("families").toArray();
        const QJsonArray tf = t.value("families").toArray();
        QCOMPARE(sf.size(), tf.size());
        for (qsizetype i = 0; i < sf.size(); ++i)
            for (const char* key : {"dv1_min", "dv1_max", "vinf_max"})
                compare(sf.at(i).toObject().value(key).toDouble(), tf.at(i).toObject().value(key).toDouble(), kFoot, key);
    }

    // Appendix B given explicitly, in either system, is the default case.
    void explicitInputs_data()
    {
        QTest::addColumn<QString>("options");
        QTest::addColumn<double>("speedFactor"); // m/s per speed unit of `options`
        QTest::newRow("thesis mu, radius") << QStringLiteral("--units thesis --mu 1.4076e16 --radius 4063.2 --fw 0.1 --isp 800 "
                                                             "--format json schedule --vinf 5000 --burns 5")
                                           << kFoot;
        QTest::newRow("thesis altitude") << QStringLiteral("--units thesis --body thesis-earth --altitude 100 "
                                                           "--format json schedule --vinf 5000 --burns 5")
                                         << kFoot;
        // 1.4076e16 ft^3/s^2 x 0.3048^3 and 4063.2 mi x 1.609344 km/mi; 5000 ft/s = 1524 m/s
        QTest::newRow("si mu, radius") << QStringLiteral("--mu 398587932628992.06 --radius 6539.0865408 "
                                                         "--format json schedule --vinf 1524 --burns 5")
                                       << 1.0;
        QTest::newRow("si altitude") << QStringLiteral("--altitude 160.9344 --format json schedule --vinf 1524 --burns 5") << 1.0;
    }

    void explicitInputs()
    {
        QFETCH(QString, options);
        QFETCH(double, speedFactor);
        const QJsonObject reference = jsonOf(QStringLiteral("--units thesis --format json schedule --vinf 5000 --burns 5"));
        const QJsonObject given = jsonOf(options);
        for (const char* key : {"gravity_loss", "dv1"})
            CLI_VERIFY_NEAR(given.value(key).toDouble() * speedFactor, reference.value(key).toDouble() * kFoot,
                            1e-8 * std::abs(reference.value(key).toDouble()));
        for (const char* key : {"transfer_time_h", "max_burn_time_s"})
            CLI_VERIFY_NEAR(given.value(key).toDouble(), reference.value(key).toDouble(),
                            1e-8 * std::abs(reference.value(key).toDouble()));
    }

    // Presets: --body earth uses the IERS (2010) GM 3.986004418e14 m^3/s^2 and a 300 km orbit
    // on the WGS-84 radius 6378.137 km.
    void bodyPreset()
    {
        const QJsonObject l = jsonOf(QStringLiteral("--body earth --format json limits --vinf 1000"));
        const QJsonObject problem = l.value("problem").toObject();
        CLI_VERIFY_NEAR(problem.value("mu").toDouble(), 3.986004418e14, 1.0);
        CLI_VERIFY_NEAR(problem.value("parking_radius").toDouble(), 6678.137, 1e-6);
        // Tb_max = sqrt(R^3/mu) (3.1-11)
        CLI_VERIFY_NEAR(l.value("tb_max_s").toDouble(), std::sqrt(std::pow(6678.137e3, 3) / 3.986004418e14), 1e-6);
    }
};

QTEST_GUILESS_MAIN(TestCliUnits)
#include "test_cli_units.moc"
