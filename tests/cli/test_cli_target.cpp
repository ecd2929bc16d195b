// perigee-cli target options: exactly one of --vinf, --c3, --apogee-altitude on every
// command that takes a target; C3 in km^2/s^2 (si) or ft^2/s^2 (thesis); bound targets carry
// their final ellipse. Expected numbers from vis-viva and Kepler's third law, derived here.

#include "cli_harness.h"

#include <cmath>

using namespace clitest;

namespace {
constexpr double kEarthMu = 3.986004418e14; // m^3/s^2, the earth preset (IERS 2010)
constexpr double kEarthRadius = 6378.137e3; // m, the earth preset's radius (WGS 84)
constexpr double kPi = 3.14159265358979323846;
const QString kLunar = QStringLiteral("--body earth --altitude 407 --fw 0.11 --isp 900");
} // namespace

class TestCliTarget : public QObject {
    Q_OBJECT

private slots:
    // N = 1, C3 = -1.671 km^2/s^2 from 407 km: Delta-V_I = sqrt(2 mu/R + C3) - sqrt(mu/R) = 3097.43 m/s;
    // a = -mu/C3, apogee 2a - R, period 2 pi sqrt(a^3/mu).
    void boundScheduleCarriesItsFinalOrbit()
    {
        // One burn of 3097 m/s is short only for a strong engine: F/W 10 (the numbers below do not depend on it).
        const Run r = run(QStringLiteral("--body earth --altitude 407 --fw 10 --isp 900 --format json schedule --c3 -1.671 --burns 1"));
        QCOMPARE(r.code, 0);
        const QJsonObject o = json(r);
        QVERIFY(o.value("vinf").isNull());
        CLI_VERIFY_NEAR(o.value("c3").toDouble(), -1.671, 1e-12);
        CLI_VERIFY_NEAR(o.value("total_impulse").toDouble(), 3097.43, 0.005);
        QCOMPARE(o.value("units").toObject().value("c3").toString(), QStringLiteral("km^2/s^2"));
        const QJsonObject orbit = o.value("final_orbit").toObject();
        const double a = kEarthMu / 1.671e6;
        CLI_VERIFY_NEAR(orbit.value("sma").toDouble(), a / 1e3, 1e-6 * a / 1e3);
        CLI_VERIFY_NEAR(orbit.value("apogee_radius").toDouble(), (2.0 * a - kEarthRadius - 407e3) / 1e3, 1e-3);
        CLI_VERIFY_NEAR(orbit.value("apogee_altitude").toDouble(), (2.0 * a - 2.0 * kEarthRadius - 407e3) / 1e3, 1e-3);
        CLI_VERIFY_NEAR(orbit.value("period_h").toDouble(), 2.0 * kPi * std::sqrt(a * a * a / kEarthMu) / 3600.0, 1e-6);
    }

    // --apogee-altitude h: C3 = -2 mu / (R + R_body + h) by vis-viva with perigee R.
    void apogeeAltitudeIsABoundC3()
    {
        const Run r = run(QStringLiteral("%1 --format json schedule --apogee-altitude 400000 --burns 4").arg(kLunar));
        QCOMPARE(r.code, 0);
        const QJsonObject o = json(r);
        const double rp = kEarthRadius + 407e3, ra = kEarthRadius + 400000e3;
        CLI_VERIFY_NEAR(o.value("c3").toDouble(), -2.0 * kEarthMu / (rp + ra) / 1e6, 1e-9);
        CLI_VERIFY_NEAR(o.value("final_orbit").toObject().value("apogee_altitude").toDouble(), 400000.0, 1e-3);
        QCOMPARE(o.value("burns").toArray().size(), 4);
        QVERIFY(o.value("escape_constraint_ok").toBool());
    }

    // Thesis units: C3 in ft^2/s^2. C3 = V_inf^2 gives the V_inf schedule's numbers exactly.
    void c3EqualsVinfSquaredInBothUnitSystems()
    {
        const Run a = run(QStringLiteral("--units thesis --format json schedule --vinf 5000 --burns 5 --lambda -5000"));
        const Run b = run(QStringLiteral("--units thesis --format json schedule --c3 25000000 --burns 5 --lambda -5000"));
        QCOMPARE(a.code, 0);
        QCOMPARE(b.code, 0);
        QJsonObject ja = json(a), jb = json(b);
        QCOMPARE(ja.value("units").toObject().value("c3").toString(), QStringLiteral("ft^2/s^2"));
        CLI_VERIFY_NEAR(jb.value("c3").toDouble(), 25.0e6, 1e-3);
        QCOMPARE(jb.value("gravity_loss").toDouble(), ja.value("gravity_loss").toDouble());
        QCOMPARE(jb.value("burns"), ja.value("burns"));
        QCOMPARE(jb.value("vinf").toDouble(), 5000.0);
        QVERIFY(!jb.contains("final_orbit"));
        // SI: C3 = 1.524^2 km^2/s^2 for 1524 m/s.
        const Run si = run(QStringLiteral("--format json schedule --vinf 1524 --burns 5"));
        CLI_VERIFY_NEAR(json(si).value("c3").toDouble(), 1.524 * 1.524, 1e-12);
    }

    // Every target command takes exactly one target; none or two exit 2 with the three options named.
    void exactlyOneTarget_data()
    {
        QTest::addColumn<QString>("command");
        for (const char* c : {"schedule --burns 3", "limits", "tradeoff --burns 4-5", "best --transfer-time 30",
                              "optimum --burns 3", "verify --burns 3"})
            QTest::newRow(c) << QString::fromLatin1(c);
    }
    void exactlyOneTarget()
    {
        QFETCH(QString, command);
        const Run none = run(command);
        QCOMPARE(none.code, 2);
        QVERIFY2(none.err.contains("--vinf") && none.err.contains("--c3") && none.err.contains("--apogee-altitude"), qPrintable(none.err));
        const Run two = run(command + QStringLiteral(" --vinf 1000 --c3 -2"));
        QCOMPARE(two.code, 2);
        QVERIFY2(two.err.contains("exactly one target"), qPrintable(two.err));
    }

    // Bad targets: exit 2, naming the option and its range in the user's units.
    void badTargetsNameTheirRange_data()
    {
        QTest::addColumn<QString>("args");
        QTest::addColumn<QString>("expected");
        // -mu/R at 407 km: 3.986004418e14 / 6785137 m = 58.74612 km^2/s^2.
        QTest::newRow("at the circle") << QStringLiteral("%1 schedule --burns 2 --c3 -58.746116").arg(kLunar) << QStringLiteral("--c3");
        QTest::newRow("below the circle") << QStringLiteral("%1 schedule --burns 2 --c3 -70").arg(kLunar) << QStringLiteral("(-58.746");
        QTest::newRow("nan") << QStringLiteral("%1 schedule --burns 2 --c3 nan").arg(kLunar) << QStringLiteral("not a finite number");
        QTest::newRow("above the limit") << QStringLiteral("%1 schedule --burns 2 --c3 1e6").arg(kLunar) << QStringLiteral("--c3");
        QTest::newRow("apogee below parking") << QStringLiteral("%1 schedule --burns 2 --apogee-altitude 300").arg(kLunar)
                                              << QStringLiteral("--apogee-altitude");
        QTest::newRow("apogee, custom mu") << QStringLiteral("--mu 3.986e14 --radius 7000 schedule --burns 2 --apogee-altitude 9000")
                                           << QStringLiteral("--body");
        QTest::newRow("thesis unit") << QStringLiteral("--units thesis schedule --burns 2 --c3 -1e12") << QStringLiteral("ft^2/s^2");
    }
    void badTargetsNameTheirRange()
    {
        QFETCH(QString, args);
        QFETCH(QString, expected);
        const Run r = run(args);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(expected), qPrintable(r.err));
    }

    // limits reports each family's C3 reach; time-open every family reaches a bound target
    // (x_{N-1} < x_N holds for any first impulse), down to just above -mu/R.
    void limitsReportsTheC3Reach()
    {
        const Run r = run(QStringLiteral("%1 --format json limits --c3 -1.671").arg(kLunar));
        QCOMPARE(r.code, 0);
        const QJsonObject o = json(r);
        const double circle = kEarthMu / (kEarthRadius + 407e3) / 1e6;
        for (const auto& v : o.value("families").toArray()) {
            const QJsonObject f = v.toObject();
            QVERIFY(f.value("reaches_target").toBool());
            QCOMPARE(f.value("reaches_vinf"), f.value("reaches_target")); // deprecated twin
            QVERIFY(f.value("c3_min").toDouble() > -circle && f.value("c3_min").toDouble() < -0.999 * circle);
            QVERIFY(f.value("c3_max").toDouble() >= 0.0);
        }
        QVERIFY(o.contains("c3_max_approx"));
        const Run csv = run(QStringLiteral("%1 --format csv limits --c3 -1.671").arg(kLunar));
        QVERIFY(csv.out.contains("c3_min_km2_s2"));
        const Run thesis = run(QStringLiteral("--units thesis --format csv limits --vinf 5000"));
        QVERIFY(thesis.out.contains("c3_max_ft2_s2"));
    }

    // verify ends on the bound target's energy: final_c3 = C3, final_vinf null.
    void verifyEndsOnTheBoundTarget()
    {
        const Run r = run(QStringLiteral("%1 --format json verify --c3 -1.671 --burns 4").arg(kLunar));
        QCOMPARE(r.code, 0);
        const QJsonObject law = json(r).value("steering").toObject().value("primer").toObject();
        QCOMPARE(law.value("status").toString(), QStringLiteral("ok"));
        QVERIFY(law.value("final_vinf").isNull());
        CLI_VERIFY_NEAR(law.value("final_c3").toDouble(), -1.671, 1e-5);
    }

    // The other commands accept a bound target too.
    void everyCommandTakesABoundTarget_data()
    {
        QTest::addColumn<QString>("command");
        QTest::newRow("tradeoff") << QStringLiteral("tradeoff --c3 -1.671 --burns 3-5 --points 20");
        QTest::newRow("best") << QStringLiteral("best --c3 -1.671 --transfer-time 40");
        QTest::newRow("optimum") << QStringLiteral("optimum --c3 -1.671 --burns 4");
        QTest::newRow("time-fixed") << QStringLiteral("schedule --c3 -1.671 --burns 4 --transfer-time 40");
    }
    void everyCommandTakesABoundTarget()
    {
        QFETCH(QString, command);
        for (const char* format : {"json", "csv", "table"}) {
            const Run r = run(QStringLiteral("%1 --format %2 %3").arg(kLunar, QString::fromLatin1(format), command));
            QVERIFY2(r.code == 0, qPrintable(r.err));
            QVERIFY(!hasNonFinite(r.out));
        }
        const Run table = run(QStringLiteral("%1 %2").arg(kLunar, command));
        QVERIFY2(table.out.contains(QStringLiteral("C3 = -1.671 km^2/s^2")), qPrintable(table.out.left(300)));
    }
};

QTEST_APPLESS_MAIN(TestCliTarget)
#include "test_cli_target.moc"
