// perigee-cli usage: --help for every command, --version, and the usage errors that are about
// the command line's shape (unknown option or command, missing value or option, options that
// exclude each other): exit 2 with a message naming the option.

#include "cli_harness.h"

using namespace clitest;

class TestCliUsage : public QObject {
    Q_OBJECT

private slots:
    void commandHelp_data()
    {
        QTest::addColumn<QString>("command");
        QTest::addColumn<QStringList>("options");
        QTest::newRow("schedule") << "schedule" << QStringList{"--vinf", "--burns", "--lambda", "--transfer-time"};
        QTest::newRow("limits") << "limits" << QStringList{"--vinf"};
        QTest::newRow("tradeoff") << "tradeoff" << QStringList{"--vinf", "--burns", "--points"};
        QTest::newRow("best") << "best" << QStringList{"--vinf", "--transfer-time", "--burns"};
        QTest::newRow("optimum") << "optimum" << QStringList{"--vinf", "--burns", "--transfer-time"};
        QTest::newRow("verify") << "verify"
                                << QStringList{"--vinf", "--burns", "--lambda", "--transfer-time", "--steering", "--tolerance",
                                               "--trajectory"};
        QTest::newRow("tgo") << "tgo" << QStringList{"--vg", "-b", "--tau", "--at", "--meter"};
    }

    void commandHelp()
    {
        QFETCH(QString, command);
        QFETCH(QStringList, options);
        for (const QString& help : {QStringLiteral("--help"), QStringLiteral("-h")}) {
            const Run r = run(QStringList{command, help});
            QCOMPARE(r.code, 0);
            QVERIFY(r.err.isEmpty());
            QVERIFY2(r.out.startsWith(QStringLiteral("Usage: perigee-cli [global options] %1").arg(command)), qPrintable(r.out.left(200)));
            for (const auto& option : options + QStringList{"--units", "--format", "--body", "--mu", "--altitude", "--radius", "--fw", "--isp"})
                QVERIFY2(r.out.contains(option + QLatin1Char(' ')), qPrintable(option));
            QVERIFY(r.out.contains(QLatin1String("Exit codes")));
        }
        // --help wins over missing required options.
        QCOMPARE(run(QStringList{"--units", "thesis", command, "--help"}).code, 0);
    }

    void topHelp()
    {
        const Run r = run(QStringList{"--help"});
        QCOMPARE(r.code, 0);
        for (const char* command : {"schedule", "limits", "tradeoff", "best", "optimum", "verify", "tgo"})
            QVERIFY2(r.out.contains(QStringLiteral("  %1 ").arg(QLatin1String(command))), command);
        QVERIFY(r.out.contains(QLatin1String("--units")));
    }

    void version()
    {
        const Run r = run(QStringList{"--version"});
        QCOMPARE(r.code, 0);
        static const QRegularExpression pattern(QStringLiteral("^perigee-cli \\d+\\.\\d+\\.\\d+\\n$"));
        QVERIFY2(pattern.match(r.out).hasMatch(), qPrintable(r.out));
    }

    void usageErrors_data()
    {
        QTest::addColumn<QString>("commandLine");
        QTest::addColumn<QString>("named");
        QTest::newRow("no command") << "" << "command";
        QTest::newRow("unknown command") << "frobnicate --vinf 1" << "frobnicate";
        QTest::newRow("unknown global option") << "--colour red limits --vinf 1" << "colour";
        QTest::newRow("option of another command") << "limits --vinf 1 --points 5" << "points";
        QTest::newRow("missing value") << "limits --vinf" << "--vinf";
        QTest::newRow("missing --vinf") << "schedule --burns 5" << "--vinf";
        QTest::newRow("missing --burns") << "schedule --vinf 1000" << "--burns";
        QTest::newRow("best missing --transfer-time") << "best --vinf 1000" << "--transfer-time";
        QTest::newRow("optimum missing --burns") << "optimum --vinf 1000" << "--burns";
        QTest::newRow("verify missing --vinf") << "verify --burns 5" << "--vinf";
        QTest::newRow("tgo missing --tau") << "tgo --vg 1,0,0 --b 0,0,0 --at 1" << "--tau";
        QTest::newRow("lambda with transfer time") << "schedule --vinf 1000 --burns 5 --lambda 1 --transfer-time 20" << "--lambda";
        QTest::newRow("altitude with radius") << "--altitude 300 --radius 7000 limits --vinf 1" << "--altitude";
        QTest::newRow("extra argument") << "limits extra --vinf 1" << "extra";
        QTest::newRow("empty trajectory file") << "verify --vinf 1000 --burns 5 --trajectory" << "--trajectory";
    }

    void usageErrors()
    {
        QFETCH(QString, commandLine);
        QFETCH(QString, named);
        const Run r = run(commandLine);
        QCOMPARE(r.code, 2);
        QVERIFY(r.out.isEmpty());
        QVERIFY2(r.err.startsWith(QLatin1String("perigee-cli: ")), qPrintable(r.err));
        QVERIFY2(r.err.contains(named), qPrintable(r.err));
    }

    // An output file that cannot be written exits 1, naming it; nothing half-written is left.
    void unwritableFile()
    {
        const QString path = QStringLiteral("/nonexistent-directory/meter.csv");
        const Run r = run(QStringList{"tgo", "--vg", "100,0,0", "--b", "0,0,0", "--tau", "1000", "--at", "1", "--meter", path});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(path), qPrintable(r.err));
        QVERIFY(!QFile::exists(path));
    }
};

QTEST_GUILESS_MAIN(TestCliUsage)
#include "test_cli_usage.moc"
