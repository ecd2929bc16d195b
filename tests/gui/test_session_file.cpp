// Session files (.perigee): round trip, and every way a file can be missing, truncated,
// hostile or from a newer version. A failed load must say why and return no settings.
#include "perigee/base/constants.h"
#include "perigee/io/session.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using perigee::io::WorkbenchSettings;

class TestSessionFile : public QObject {
    Q_OBJECT

    static WorkbenchSettings unusual()
    {
        WorkbenchSettings s = perigee::io::appendixBSettings();
        s.bodyKey = "mars";
        s.gravitationalParameter = 4.2828375816e13;
        s.bodyRadius = 3396.19e3;
        s.parkingAltitude = 412.5e3;
        s.parkingApogeeAltitude = 12345.6e3; // an ellipse, well inside Mars's 577 000 km sphere
        s.thrustToWeight = 0.037;
        s.specificImpulse = 3120.0;
        s.vinf = 2345.6;
        s.burns = 9;
        s.mode = perigee::io::ScheduleMode::FixedTransferTime;
        s.lambda = -1234.5;
        s.transferTime = 123456.0;
        s.units = perigee::UnitSystem::SI;
        s.steering = perigee::SteeringLaw::Inertial;
        s.tradeoffMinBurns = 3;
        s.tradeoffMaxBurns = 12;
        s.tradeoffPoints = 55;
        s.coppsBurn = 4;
        // Every departure field off its default.
        s.departure.inclination = 0.9;
        s.departure.rightAscension = 5.5;
        s.departure.declination = -0.7;
        s.departure.j2 = false;
        s.departure.schedule = perigee::DepartureSchedule::Design;
        return s;
    }

    static QJsonObject validObject()
    {
        return QJsonDocument::fromJson(perigee::io::sessionToJson(unusual())).object();
    }

    static QByteArray bytes(const QJsonObject& o) { return QJsonDocument(o).toJson(); }

private slots:
    void appendixBDefaultsAreTheThesisCase()
    {
        // Singleton Appendix B: mu = 1.4076e16 ft^3/s^2, R = 4063.2 mi, F/W = 0.1, Isp = 800 s;
        // Figure 4.8: V_inf = 5000 ft/s, N = 5.
        const WorkbenchSettings s = perigee::io::appendixBSettings();
        QCOMPARE(s.gravitationalParameter, 1.4076e16 * 0.3048 * 0.3048 * 0.3048);
        QVERIFY(qAbs(s.parkingRadius() - 4063.2 * 1609.344) < 1e-6);
        QCOMPARE(s.thrustToWeight, 0.1);
        QCOMPARE(s.specificImpulse, 800.0);
        QCOMPARE(s.vinf, 5000.0 * 0.3048);
        QCOMPARE(s.burns, 5);
    }

    void roundTripThroughAFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("case.perigee"));
        QString error;
        QVERIFY2(perigee::io::saveSession(path, unusual(), &error), qPrintable(error));
        const auto load = perigee::io::loadSession(path);
        QVERIFY2(load.ok, qPrintable(load.error));
        QVERIFY(load.warnings.isEmpty());
        QCOMPARE(load.version, perigee::io::sessionFormatVersion);
        QVERIFY(load.settings == unusual());
    }

    void versionOneFileUpgradesToAVinfTarget()
    {
        // A version 1 file (resources/presets/appendix-b.perigee as shipped before the target
        // kind): no "target", no C3. It reads as a V_inf target with C3 = V_inf^2 = 1524^2.
        const QByteArray v1 = R"({"format": "perigee-session", "version": 1, "body": "thesis-earth",
            "gravitationalParameter_m3_per_s2": 398587932628992.06, "bodyRadius_m": 6378152.1408,
            "parkingAltitude_m": 160934.39999999944, "thrustToWeight": 0.1, "specificImpulse_s": 800.0,
            "vinf_m_per_s": 1524.0, "burns": 5, "mode": "time-open", "lambda_m": -1524.0,
            "transferTime_s": 72000.0, "units": "thesis", "steering": "primer", "tradeoffMinBurns": 4,
            "tradeoffMaxBurns": 10, "tradeoffPoints": 80, "coppsBurn": 1})";
        const perigee::io::SessionLoad load = perigee::io::sessionFromJson(v1);
        QVERIFY2(load.ok, qPrintable(load.error));
        QCOMPARE(load.version, 1);
        QVERIFY(load.warnings.isEmpty());
        QCOMPARE(load.settings.targetKind, perigee::io::TargetKind::Vinf);
        QCOMPARE(load.settings.vinf, 1524.0);
        QCOMPARE(load.settings.c3, 1524.0 * 1524.0);
        QCOMPARE(load.settings.target().c3(), 1524.0 * 1524.0);
        // Written again, it is the current version with the kind spelled out.
        const QJsonObject o = QJsonDocument::fromJson(perigee::io::sessionToJson(load.settings)).object();
        QCOMPARE(o.value(QStringLiteral("version")).toInt(), perigee::io::sessionFormatVersion);
        QCOMPARE(o.value(QStringLiteral("target")).toString(), QStringLiteral("vinf"));
    }

    void theParkingOrbitIsCircularUnlessAnApogeeIsGiven()
    {
        // Saved and loaded, the ellipse is the problem's: its apogee radius is the body's
        // radius plus the apogee altitude (as --parking-apogee gives it).
        const auto elliptic = perigee::io::sessionFromJson(bytes(validObject()));
        QVERIFY2(elliptic.ok, qPrintable(elliptic.error));
        QCOMPARE(elliptic.settings.parkingApogeeAltitude, 12345.6e3);
        QCOMPARE(elliptic.settings.problem().parkingApogeeRadius, 3396.19e3 + 12345.6e3);
        // A session without the field (every version 2 file) is the circle.
        QJsonObject o = validObject();
        o.remove(QStringLiteral("parkingApogeeAltitude_m"));
        o[QStringLiteral("version")] = 2;
        const auto circular = perigee::io::sessionFromJson(bytes(o));
        QVERIFY2(circular.ok, qPrintable(circular.error));
        QVERIFY(circular.warnings.isEmpty());
        QCOMPARE(circular.settings.parkingApogeeAltitude, 0.0);
        QCOMPARE(circular.settings.problem().parkingApogeeRadius, 0.0);
        // An apogee at the perigee altitude is the circle too.
        o[QStringLiteral("parkingApogeeAltitude_m")] = 412.5e3;
        const auto equal = perigee::io::sessionFromJson(bytes(o));
        QVERIFY2(equal.ok, qPrintable(equal.error));
        QVERIFY(!equal.settings.problem().ellipticParking());
    }

    void aSessionWithoutTheDepartureHasItsDefaults()
    {
        // Version 3 files (every preset before the departure was saved) have no departure fields.
        QJsonObject o = validObject();
        for (const char* key : {"departureInclination_rad", "departureRightAscension_rad", "departureDeclination_rad", "departureJ2",
                                "departureSchedule"})
        {
            QVERIFY2(o.contains(QLatin1String(key)), key);
            o.remove(QLatin1String(key));
        }
        o[QStringLiteral("version")] = 3;
        const auto load = perigee::io::sessionFromJson(bytes(o));
        QVERIFY2(load.ok, qPrintable(load.error));
        QVERIFY(load.warnings.isEmpty());
        QVERIFY(load.settings.departure == perigee::io::DepartureSettings{});
        WorkbenchSettings expected = unusual();
        expected.departure = {};
        QVERIFY(load.settings == expected);
    }

    void boundAndC3TargetsRoundTrip_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<double>("c3");
        // The presets: a lunar transfer ellipse (C3 = -1.671 km^2/s^2) and a Mars departure (14.06).
        QTest::newRow("apogee") << int(perigee::io::TargetKind::Apogee) << -1.671e6;
        QTest::newRow("c3 bound") << int(perigee::io::TargetKind::C3) << -1.671e6;
        QTest::newRow("c3 escape") << int(perigee::io::TargetKind::C3) << 14.06e6;
    }
    void boundAndC3TargetsRoundTrip()
    {
        QFETCH(int, kind);
        QFETCH(double, c3);
        WorkbenchSettings s = perigee::io::appendixBSettings();
        s.targetKind = static_cast<perigee::io::TargetKind>(kind);
        s.c3 = c3;
        s.vinf = 0.0;
        const perigee::io::SessionLoad load = perigee::io::sessionFromJson(perigee::io::sessionToJson(s));
        QVERIFY2(load.ok, qPrintable(load.error));
        QVERIFY(load.settings == s);
        QCOMPARE(load.settings.target().c3(), c3);
        QCOMPARE(load.settings.target().isBound(), c3 < 0.0);
    }

    void apogeeTargetMustBeBound()
    {
        QJsonObject o = validObject();
        o[QStringLiteral("target")] = QStringLiteral("apogee");
        o[QStringLiteral("c3_m2_per_s2")] = 1.0e6;
        const perigee::io::SessionLoad load = perigee::io::sessionFromJson(bytes(o));
        QVERIFY(!load.ok);
        QVERIFY2(load.error.contains(QStringLiteral("apogee")), qPrintable(load.error));
        o[QStringLiteral("target")] = QStringLiteral("orbit");
        QVERIFY(perigee::io::sessionFromJson(bytes(o)).error.contains(QStringLiteral("target")));
    }

    void missingFile()
    {
        const auto load = perigee::io::loadSession(QStringLiteral("/nonexistent/dir/none.perigee"));
        QVERIFY(!load.ok);
        QVERIFY2(load.error.contains(QStringLiteral("does not exist")), qPrintable(load.error));
    }

    void truncatedFile_data()
    {
        QTest::addColumn<int>("keep");
        const QByteArray full = bytes(validObject());
        for (int keep : {0, 1, 10, static_cast<int>(full.size() / 2), static_cast<int>(full.size() - 3)})
            QTest::addRow("keep %d bytes", keep) << keep;
    }
    void truncatedFile()
    {
        QFETCH(int, keep);
        const auto load = perigee::io::sessionFromJson(bytes(validObject()).left(keep));
        QVERIFY(!load.ok);
        QVERIFY2(load.error.contains(QStringLiteral("not valid JSON")), qPrintable(load.error));
        QVERIFY(load.settings == WorkbenchSettings{});
    }

    void hostileFile_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("mentions");
        auto with = [](const char* key, const QJsonValue& value) {
            QJsonObject o = validObject();
            o[QLatin1String(key)] = value;
            return bytes(o);
        };
        auto without = [](const char* key) {
            QJsonObject o = validObject();
            o.remove(QLatin1String(key));
            return bytes(o);
        };
        QTest::newRow("array root") << QByteArray("[1, 2, 3]") << QStringLiteral("not an object");
        QTest::newRow("not a session") << with("format", QStringLiteral("spreadsheet")) << QStringLiteral("format");
        QTest::newRow("no version") << without("version") << QStringLiteral("version");
        QTest::newRow("version zero") << with("version", 0) << QStringLiteral("version");
        QTest::newRow("burns as text") << with("burns", QStringLiteral("five")) << QStringLiteral("burns");
        QTest::newRow("burns fractional") << with("burns", 5.5) << QStringLiteral("burns");
        QTest::newRow("burns too many") << with("burns", 100000) << QStringLiteral("N (burns)");
        QTest::newRow("vinf negative") << with("vinf_m_per_s", -1.0) << QStringLiteral("V_inf");
        QTest::newRow("vinf huge") << with("vinf_m_per_s", 1e300) << QStringLiteral("V_inf");
        QTest::newRow("F/W zero") << with("thrustToWeight", 0.0) << QStringLiteral("thrust-to-weight");
        QTest::newRow("Isp null") << with("specificImpulse_s", QJsonValue()) << QStringLiteral("specificImpulse_s");
        QTest::newRow("mu object") << with("gravitationalParameter_m3_per_s2", QJsonObject{}) << QStringLiteral("gravitationalParameter");
        QTest::newRow("apogee under the perigee") << with("parkingApogeeAltitude_m", 400.0e3) << QStringLiteral("parking apogee altitude");
        QTest::newRow("apogee negative") << with("parkingApogeeAltitude_m", -1.0) << QStringLiteral("parking apogee altitude");
        QTest::newRow("apogee past the sphere") << with("parkingApogeeAltitude_m", 1.0e9) << QStringLiteral("parking apogee altitude");
        QTest::newRow("apogee as text") << with("parkingApogeeAltitude_m", QStringLiteral("high")) << QStringLiteral("parkingApogeeAltitude_m");
        QTest::newRow("departure inclination past 180 deg") << with("departureInclination_rad", 3.2) << QStringLiteral("departure inclination i");
        QTest::newRow("departure DLA past the pole") << with("departureDeclination_rad", -1.6) << QStringLiteral("departure DLA");
        QTest::newRow("departure RLA negative") << with("departureRightAscension_rad", -0.1) << QStringLiteral("departure RLA");
        QTest::newRow("departure J2 as a number") << with("departureJ2", 1) << QStringLiteral("departureJ2");
        QTest::newRow("departure schedule unknown") << with("departureSchedule", QStringLiteral("fast")) << QStringLiteral("departureSchedule");
        QTest::newRow("unknown body") << with("body", QStringLiteral("krypton")) << QStringLiteral("body");
        QTest::newRow("long text") << with("mode", QString(100000, QLatin1Char('x'))) << QStringLiteral("mode");
        QTest::newRow("unknown mode") << with("mode", QStringLiteral("warp")) << QStringLiteral("mode");
        QTest::newRow("unknown units") << with("units", QStringLiteral("cubits")) << QStringLiteral("units");
        QTest::newRow("missing vinf") << without("vinf_m_per_s") << QStringLiteral("vinf_m_per_s");
        QTest::newRow("deep nesting") << QByteArray(100000, '[') << QStringLiteral("JSON");
        QTest::newRow("binary") << QByteArray("\x89PNG\r\n\x1a\n\0\0\0", 11) << QStringLiteral("JSON");
        QTest::newRow("oversized") << QByteArray(perigee::io::maxSessionFileBytes + 10, ' ') << QStringLiteral("larger");
    }
    void hostileFile()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, mentions);
        const auto load = perigee::io::sessionFromJson(json);
        QVERIFY(!load.ok);
        QVERIFY2(load.error.contains(mentions, Qt::CaseInsensitive), qPrintable(load.error));
        QVERIFY(load.settings == WorkbenchSettings{});
    }

    void newerVersionOpensWhatItUnderstands()
    {
        QJsonObject o = validObject();
        o[QStringLiteral("version")] = perigee::io::sessionFormatVersion + 1;
        o[QStringLiteral("aerobraking")] = true;
        const auto load = perigee::io::sessionFromJson(bytes(o));
        QVERIFY2(load.ok, qPrintable(load.error));
        QVERIFY(load.settings == unusual());
        const QString warnings = load.warnings.join(QLatin1Char('\n'));
        QVERIFY2(warnings.contains(QStringLiteral("newer")), qPrintable(warnings));
        QVERIFY2(warnings.contains(QStringLiteral("aerobraking")), qPrintable(warnings));
    }

    void failedSaveKeepsTheOldFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("keep.perigee"));
        QString error;
        QVERIFY(perigee::io::saveSession(path, unusual(), &error));
        // A directory is not a file: the save fails with a message.
        QVERIFY(!perigee::io::saveSession(dir.path(), perigee::io::appendixBSettings(), &error));
        QVERIFY(error.contains(dir.path()));
        QVERIFY(!perigee::io::saveSession(dir.filePath(QStringLiteral("no/such/dir/x.perigee")), unusual(), &error));
        QVERIFY(!error.isEmpty());
        const auto load = perigee::io::loadSession(path);
        QVERIFY(load.ok);
        QVERIFY(load.settings == unusual());
    }
};

QTEST_GUILESS_MAIN(TestSessionFile)
#include "test_session_file.moc"
