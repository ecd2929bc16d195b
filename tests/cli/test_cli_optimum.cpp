// perigee-cli optimum: the exact solutions next to the recursion's schedule, and what must
// hold between them whatever the solver does: the true optimum meets the recursion's
// constraints and so costs no more than it.

#include "cli_harness.h"

#include <algorithm>

using namespace clitest;

class TestCliOptimum : public QObject {
    Q_OBJECT

private:
    static QJsonObject optimum(const QString& extra = {})
    {
        const Run r = run(QStringLiteral("--units thesis --format json optimum --vinf 5000 --burns 5 ") + extra);
        if (r.code != 0)
            qWarning("exit %d: %s", r.code, qPrintable(r.err));
        return json(r);
    }

private slots:
    void timeOpen()
    {
        const QJsonObject o = optimum();
        for (const char* key : {"units", "vinf", "n_burns", "required_transfer_time_h", "recursion", "first_order", "true_optimum"})
            QVERIFY2(o.contains(QLatin1String(key)), key);
        QVERIFY(o.value("required_transfer_time_h").isNull());
        QCOMPARE(o.value("n_burns").toInt(), 5);

        // The recursion's schedule is Figure 4.8's time-open case (1 fps, as printed).
        const QJsonObject recursion = o.value("recursion").toObject();
        const QJsonArray burns = recursion.value("burns").toArray();
        QCOMPARE(burns.size(), 5);
        const double figure[] = {1960, 2063, 2177, 2305};
        for (int k = 0; k < 4; ++k)
            CLI_VERIFY_NEAR(burns.at(k).toObject().value("dv").toDouble(), figure[k], 1.0);

        for (const char* name : {"first_order", "true_optimum"}) {
            const QJsonObject s = o.value(QLatin1String(name)).toObject();
            for (const char* key : {"status", "reason", "residual", "iterations", "impulses", "gravity_loss", "total_impulse",
                                    "transfer_time_h", "max_impulse_difference", "gravity_loss_difference"})
                QVERIFY2(s.contains(QLatin1String(key)), key);
            const QJsonArray impulses = s.value("impulses").toArray();
            QCOMPARE(impulses.size(), 5);
            // max_k |dV_k - dV_k(recursion)|, recomputed from the two lists printed.
            double difference = 0.0;
            for (int k = 0; k < 5; ++k)
                difference = std::max(difference, std::abs(impulses.at(k).toDouble() - burns.at(k).toObject().value("dv").toDouble()));
            CLI_VERIFY_NEAR(s.value("max_impulse_difference").toDouble(), difference, 1e-6);
            CLI_VERIFY_NEAR(s.value("gravity_loss_difference").toDouble(),
                            s.value("gravity_loss").toDouble() - recursion.value("gravity_loss").toDouble(), 1e-6);
            QVERIFY(s.value("residual").toDouble() >= 0.0);
        }

        // The true optimum minimises the exact loss with sum dV = Delta-V_I: the recursion's
        // schedule is one such impulse set, so the optimum is no worse, and keeps the total.
        const QJsonObject best = o.value("true_optimum").toObject();
        QCOMPARE(best.value("status").toString(), QStringLiteral("ok"));
        QVERIFY(best.value("gravity_loss").toDouble() <= recursion.value("gravity_loss").toDouble() + 1e-6);
        double total = 0.0;
        for (const auto& value : best.value("impulses").toArray())
            total += value.toDouble();
        CLI_VERIFY_NEAR(total, recursion.value("total_impulse").toDouble(), 1e-6);
    }

    // With T_s = 27.02 h (Figure 4.8, lambda = -5000 ft) the true optimum also meets T_s.
    void transferTime()
    {
        const QJsonObject o = optimum(QStringLiteral("--transfer-time 27.02"));
        CLI_VERIFY_NEAR(o.value("required_transfer_time_h").toDouble(), 27.02, 1e-12);
        const QJsonObject recursion = o.value("recursion").toObject();
        CLI_VERIFY_NEAR(recursion.value("transfer_time_h").toDouble(), 27.02, 1e-6);
        CLI_VERIFY_NEAR(recursion.value("lambda").toDouble(), -5000.0, 50.0);
        const QJsonObject best = o.value("true_optimum").toObject();
        QCOMPARE(best.value("status").toString(), QStringLiteral("ok"));
        CLI_VERIFY_NEAR(best.value("transfer_time_h").toDouble(), 27.02, 1e-6);
        QVERIFY(best.value("gravity_loss").toDouble() <= recursion.value("gravity_loss").toDouble() + 1e-6);
    }

    void csvAndTable()
    {
        const QJsonObject o = optimum();
        const Run c = run(QStringLiteral("--units thesis --format csv optimum --vinf 5000 --burns 5"));
        QCOMPARE(c.code, 0);
        const Csv csv = parseCsv(c.out);
        QCOMPARE(csv.header, QStringList({"k", "recursion_dv_ft_s", "first_order_dv_ft_s", "true_optimum_dv_ft_s"}));
        QCOMPARE(csv.rows.size(), std::size_t(5));
        const QJsonArray truth = o.value("true_optimum").toObject().value("impulses").toArray();
        for (std::size_t i = 0; i < 5; ++i)
            CLI_VERIFY_NEAR(csv.number(i, "true_optimum_dv_ft_s"), truth.at(static_cast<qsizetype>(i)).toDouble(), 1e-6);
        const Run t = run(QStringLiteral("--units thesis optimum --vinf 5000 --burns 5"));
        QCOMPARE(t.code, 0);
        for (const char* text : {"recursion (3.2-19)", "first-order (3.2-13)", "true optimum", "loss (ft/s)", "residual"})
            QVERIFY2(t.out.contains(QLatin1String(text)), text);
    }

    // No schedule for the request: exit 3 (Table 3.1: fewer than 4 burns break the short-burn
    // limit at 5000 fps).
    void noScheduleExits3()
    {
        const Run r = run(QStringLiteral("--units thesis optimum --vinf 5000 --burns 3"));
        QCOMPARE(r.code, 3);
        QVERIFY(r.err.contains(QLatin1String("Tb_max")));
    }
};

QTEST_GUILESS_MAIN(TestCliOptimum)
#include "test_cli_optimum.moc"
