// perigee-cli bad input: zero, negative, NaN, infinite and huge values of every option exit 2
// with a message naming the option and its valid range, and print nothing on stdout.

#include "cli_harness.h"

using namespace clitest;

class TestCliBadInput : public QObject {
    Q_OBJECT

private:
    struct OptionCase {
        const char* option;   // without the dashes
        const char* command;  // a command line that is valid without the option
        QStringList values;   // the bad values
    };

    static const std::vector<OptionCase>& cases()
    {
        const QStringList numbers{"0", "-1", "nan", "NaN", "inf", "-inf", "1e300", "abc", ""};
        const QStringList signedNumbers{"nan", "inf", "-inf", "1e300", "-1e300", "abc", ""};
        static const std::vector<OptionCase> list = {
            {"mu", "limits --vinf 1000", numbers},
            {"altitude", "limits --vinf 1000", numbers},
            {"radius", "limits --vinf 1000", numbers},
            {"fw", "limits --vinf 1000", numbers},
            {"isp", "limits --vinf 1000", numbers},
            // V_inf = 0 is parabolic escape, valid (Table 3.1's first row); lambda = 0 is
            // time-open and lambda < 0 the thesis's own -5000 ft case: both valid.
            {"vinf", "schedule --burns 5", {"-1", "nan", "inf", "-inf", "1e300", "abc", ""}},
            {"burns", "schedule --vinf 1000", {"0", "-1", "nan", "inf", "1e300", "2.5", "1000", ""}},
            {"lambda", "schedule --vinf 1000 --burns 5", signedNumbers},
            {"transfer-time", "schedule --vinf 1000 --burns 5", numbers},
            {"transfer-time", "best --vinf 1000", numbers},
            {"burns", "tradeoff --vinf 1000", {"0", "-1", "nan", "inf", "9-4", "1-1000", "a-b", ""}},
            {"burns", "best --vinf 1000 --transfer-time 20", {"0", "-1", "nan", "5-2", ""}},
            {"points", "tradeoff --vinf 1000 --burns 5", {"0", "1", "-1", "nan", "inf", "1e300", "1000000", ""}},
            {"burns", "optimum --vinf 1000", {"0", "-1", "nan", "inf", "1e300", ""}},
            {"transfer-time", "optimum --vinf 1000 --burns 5", numbers},
            {"tolerance", "verify --vinf 1000 --burns 5", numbers},
            {"steering", "verify --vinf 1000 --burns 5", {"sideways", "", "nan"}},
            {"max-evaluations", "verify --vinf 1000 --burns 5", {"0", "99", "-1", "nan", "inf", "1e11", "abc", ""}},
            {"tau", "tgo --vg 100,0,0 --b 0,0,0 --at 1", numbers + QStringList{"1e-300"}},
            {"at", "tgo --vg 100,0,0 --b 0,0,0 --tau 100", numbers + QStringList{"1e-300"}},
            {"vg", "tgo --b 0,0,0 --tau 100 --at 1", {"0,0,0", "1e-300,0,0", "nan,0,0", "inf,0,0", "1e300,0,0", "1,2", "1,2,3,4", "abc", ""}},
            {"b", "tgo --vg 100,0,0 --tau 100 --at 1", {"nan,0,0", "0,inf,0", "1e300,0,0", "1,2", ""}},
            {"units", "limits --vinf 1000", {"imperial", "", "nan"}},
            {"format", "limits --vinf 1000", {"xml", "", "inf"}},
            {"body", "limits --vinf 1000", {"pluto", "", "nan"}},
        };
        return list;
    }

private slots:
    void badValue_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("option");
        for (const auto& c : cases())
            for (const auto& value : c.values) {
                QStringList arguments = QString::fromLatin1(c.command).split(QLatin1Char(' '));
                // Global options go before the command, as in the README; command options after.
                const bool global = QStringList({"mu", "altitude", "radius", "fw", "isp", "units", "format", "body"})
                                        .contains(QLatin1String(c.option));
                const QStringList pair{QStringLiteral("--") + QLatin1String(c.option), value};
                arguments = global ? pair + arguments : arguments + pair;
                QTest::newRow(qPrintable(QStringLiteral("%1 --%2 '%3'").arg(QString::fromLatin1(c.command).section(QLatin1Char(' '), 0, 0),
                                                                          QLatin1String(c.option), value)))
                    << arguments << QString::fromLatin1(c.option);
            }
    }

    void badValue()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, option);
        const Run r = run(arguments);
        QVERIFY2(r.code == 2, qPrintable(QStringLiteral("exit %1: %2%3").arg(r.code).arg(r.err, r.out.left(200))));
        QVERIFY(r.out.isEmpty());
        QVERIFY2(r.err.contains(QStringLiteral("--") + option), qPrintable(r.err));
        // The valid range or the valid choices.
        QVERIFY2(r.err.contains(QLatin1String("must be")) || r.err.contains(QLatin1String("use ")), qPrintable(r.err));
        QVERIFY2(!r.err.contains(QLatin1String("internal error")), qPrintable(r.err));
    }

    // Values at the edge of validity are accepted: V_inf = 0 (parabolic escape), lambda = 0 and
    // negative lambda, b = 0 (no gravity term).
    void validEdges()
    {
        QCOMPARE(run(QStringLiteral("limits --vinf 0")).code, 0);
        QCOMPARE(run(QStringLiteral("--units thesis schedule --vinf 5000 --burns 5 --lambda 0")).code, 0);
        QCOMPARE(run(QStringLiteral("--units thesis schedule --vinf 5000 --burns 5 --lambda -5000")).code, 0);
        QCOMPARE(run(QStringLiteral("tgo --vg 100,0,0 --b 0,0,0 --tau 1000 --at 1")).code, 0);
    }

    // A radius inside the body is out of range, quoting the body's radius (WGS-84 6378.137 km).
    void radiusInsideBody()
    {
        const Run r = run(QStringLiteral("--body earth --radius 6000 limits --vinf 1000"));
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(QLatin1String("--radius")) && r.err.contains(QLatin1String("6378.14")), qPrintable(r.err));
    }

    // Where a limit is unbounded the output says so without an infinity: F Tb_max >= m0 c makes
    // (3.1-24)'s dV_Imax and V_inf,max unbounded (F/W = 10: 10 x 837.6 s > Isp = 800 s).
    void unboundedIsNull()
    {
        const Run j = run(QStringLiteral("--fw 10 --format json limits --vinf 1000"));
        QCOMPARE(j.code, 0);
        const QJsonObject l = json(j);
        QVERIFY(l.value("dv_imax").isNull());
        QVERIFY(l.value("vinf_max_approx").isNull());
        const Run t = run(QStringLiteral("--fw 10 limits --vinf 1000"));
        QVERIFY(t.out.contains(QLatin1String("unbounded")));
        const Run c = run(QStringLiteral("--fw 10 --format csv limits --vinf 1000"));
        QCOMPARE(parseCsv(c.out).values().at("dv_imax"), QString());
        for (const Run* r : {&j, &t, &c})
            QVERIFY2(!hasNonFinite(r->out), qPrintable(r->out));
    }

    // No output of any successful command, in any format, spells NaN or infinity.
    void noNonFiniteOutput_data()
    {
        QTest::addColumn<QString>("commandLine");
        const QStringList commands{
            QStringLiteral("schedule --vinf 5000 --burns 5 --lambda -5000"),
            QStringLiteral("schedule --vinf 0 --burns 5"),
            QStringLiteral("schedule --vinf 5000 --burns 5 --transfer-time 27.02"),
            QStringLiteral("limits --vinf 0"),
            QStringLiteral("limits --vinf 15000"),
            QStringLiteral("tradeoff --vinf 5000 --burns 4-6 --points 20"),
            QStringLiteral("best --vinf 5000 --transfer-time 22.98"),
            QStringLiteral("optimum --vinf 5000 --burns 5"),
            QStringLiteral("verify --vinf 5000 --burns 5"),
            QStringLiteral("tgo --vg 1000,200,0 --b -1,-3,0 --tau 600 --at 3"),
            QStringLiteral("tgo --vg 1000,0,0 --b 0,10,0 --tau 600 --at 1"),
        };
        for (const auto& command : commands)
            for (const char* format : {"table", "json", "csv"})
                QTest::newRow(qPrintable(command + QStringLiteral(" / ") + QLatin1String(format)))
                    << QStringLiteral("--units thesis --format %1 %2").arg(QLatin1String(format), command);
    }

    void noNonFiniteOutput()
    {
        QFETCH(QString, commandLine);
        const Run r = run(commandLine);
        QVERIFY2(r.code == 0 || r.code == 3, qPrintable(r.err));
        QVERIFY2(!hasNonFinite(r.out), qPrintable(r.out.left(2000)));
        QVERIFY2(!hasNonFinite(r.err), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCliBadInput)
#include "test_cli_bad_input.moc"
