// Reasons on the CLI come in the chosen unit system only: a core reason quoting a speed or a
// lambda says ft/s and ft with --units thesis, m/s and m with --units si, never both. The
// expected numbers are Singleton's 5000 ft/s target (Table 3.1) converted by the exact foot,
// 5000 ft/s = 1524 m/s, and lambda = -6200 ft = -1889.76 m, where test_solver_properties shows
// the 5-burn family no longer reaches 5000 ft/s.

#include "cli_harness.h"

using namespace clitest;

class TestCliReasons : public QObject {
    Q_OBJECT

private slots:
    // An out-of-range schedule: exit 3, the reason on stderr.
    void scheduleReasonInThesisUnits()
    {
        const Run r = run(QStringLiteral("--units thesis schedule --vinf 5000 --burns 5 --lambda -6200"));
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains(QLatin1String("with lambda = -6200 ft reaches V_inf = 5000.0 ft/s: the 5-burn family reaches V_inf from ")),
                 qPrintable(r.err));
        QVERIFY2(!r.err.contains(QLatin1String("m/s")) && !r.err.contains(QLatin1String(" m ")), qPrintable(r.err));
    }

    void scheduleReasonInSiUnits()
    {
        const Run r = run(QStringLiteral("--units si schedule --vinf %1 --burns 5 --lambda %2").arg(5000.0 * kFoot).arg(-6200.0 * kFoot));
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains(QLatin1String("with lambda = -1889.76 m reaches V_inf = 1524.0 m/s: the 5-burn family reaches V_inf from ")),
                 qPrintable(r.err));
        QVERIFY2(!r.err.contains(QLatin1String("ft")), qPrintable(r.err));
    }

    // JSON reasons too: best's candidates past N = 16 cannot take 22.98 h (test_cli_best derives
    // the bound), and each says which target it missed, in the report's units.
    void jsonReasonsInTheReportUnits()
    {
        for (const bool thesis : {true, false}) {
            const QString vinf = thesis ? QStringLiteral("5000") : QString::number(5000.0 * kFoot);
            const Run r = run(QStringLiteral("--units %1 --format json best --vinf %2 --transfer-time 22.98 --burns 1-17")
                                  .arg(thesis ? QStringLiteral("thesis") : QStringLiteral("si"), vinf));
            QVERIFY2(r.code == 0, qPrintable(r.err));
            QString reason;
            for (const auto& value : json(r).value("candidates").toArray())
                if (value.toObject().value("n").toInt() == 17)
                    reason = value.toObject().value("reason").toString();
            const QString target = thesis ? QStringLiteral("V_inf = 5000.0 ft/s") : QStringLiteral("V_inf = 1524.0 m/s");
            QVERIFY2(reason.startsWith(QLatin1String("no 17-burn schedule to ") + target + QLatin1String(" takes T_s = 22.980 h")),
                     qPrintable(reason));
            QVERIFY2(!r.out.contains(thesis ? QLatin1String("m/s") : QLatin1String("ft/s")), qPrintable(reason));
        }
    }

    // Settings are named by the CLI's options, not core's fields.
    void settingsByTheirOptions()
    {
        const Run r = run(QStringLiteral("--units thesis verify --vinf 5000 --burns 5 --max-evaluations 100"));
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains(QLatin1String("right-hand-side evaluations (--max-evaluations)")), qPrintable(r.err));
        QVERIFY2(!r.err.contains(QLatin1String("maxFunctionEvaluations")), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCliReasons)
#include "test_cli_reasons.moc"
