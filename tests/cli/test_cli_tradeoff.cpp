// perigee-cli tradeoff: the curve-point rows in each format, Figure 4.8's (lambda, T_s) pairs on
// the 5-burn curve, the short-burn flag against Appendix B's Tb_max, and the lower envelope.

#include "cli_harness.h"

#include <algorithm>

using namespace clitest;

namespace {

struct Point {
    int n = 0;
    double lambda = 0;
    double transferTime = 0;
    double loss = 0;
    double longest = 0;
    bool shortBurn = false;
    bool envelope = false;
};

std::vector<Point> points(const QJsonObject& tradeoff)
{
    std::vector<Point> list;
    for (const auto& value : tradeoff.value("points").toArray()) {
        const QJsonObject p = value.toObject();
        list.push_back({p.value("n").toInt(), p.value("lambda").toDouble(), p.value("transfer_time_h").toDouble(),
                        p.value("gravity_loss").toDouble(), p.value("longest_burn_time_s").toDouble(),
                        p.value("short_burn_ok").toBool(), p.value("on_envelope").toBool()});
    }
    return list;
}

} // namespace

class TestCliTradeoff : public QObject {
    Q_OBJECT

private:
    static QJsonObject tradeoff(const QString& options)
    {
        const Run r = run(QStringLiteral("--units thesis --format json tradeoff --vinf 5000 ") + options);
        if (r.code != 0)
            qWarning("exit %d: %s", r.code, qPrintable(r.err));
        return json(r);
    }

private slots:
    // Default burn range: Table 3.1's smallest N at 5000 fps (4) and the six after it.
    void keysAndDefaultRange()
    {
        const QJsonObject t = tradeoff(QStringLiteral("--points 10"));
        const QJsonArray curves = t.value("curves").toArray();
        QCOMPARE(curves.size(), 7);
        for (qsizetype i = 0; i < curves.size(); ++i)
            QCOMPARE(curves.at(i).toObject().value("n").toInt(), 4 + static_cast<int>(i));
        const QJsonArray rows = t.value("points").toArray();
        QVERIFY(!rows.isEmpty());
        for (const auto& value : rows)
            for (const char* key : {"n", "lambda", "dv1", "transfer_time_h", "gravity_loss", "short_burn_ok", "on_envelope"})
                QVERIFY2(value.toObject().contains(QLatin1String(key)), key);
        QCOMPARE(t.value("units").toObject().value("lambda").toString(), QStringLiteral("ft"));
    }

    void pointCount()
    {
        const QJsonObject t = tradeoff(QStringLiteral("--burns 5 --points 3"));
        QCOMPARE(t.value("curves").toArray().size(), 1);
        QCOMPARE(t.value("points").toArray().size(), 3);
    }

    // Points are bounded over all curves (fuzz/regressions/cli/cli-tradeoff-oom-535k-points:
    // 60 curves x 8910 points ran the fuzzer out of its 2 GB): 40 x 1250 = 50 000 is allowed,
    // 41 x 1250 is refused with the option, the count asked for and the bound.
    void totalPointsBounded()
    {
        const Run over = run(QStringLiteral("--format json tradeoff --vinf 381 --burns 1-41 --points 1250"));
        QCOMPARE(over.code, 2);
        for (const char* text : {"--points", "51250", "50000"})
            QVERIFY2(over.err.contains(QLatin1String(text)), qPrintable(over.err));
        const Run fuzzed = run(QStringLiteral("--format json tradeoff --vinf 0381 --burns 1-60 --points 8910"));
        QCOMPARE(fuzzed.code, 2);
        const Run within = run(QStringLiteral("--format csv tradeoff --vinf 1524 --burns 4-5 --points 2"));
        QVERIFY2(within.code == 0, qPrintable(within.err));
    }

    // Figure 4.8: the 5-burn curve passes through (lambda, T_s) = (-5000 ft, 27.02 h),
    // (0, 22.98 h) and (20000 ft, 18.79 h). Lambda folds near -6000 ft (docs/solvers.md), so -5000 ft
    // is met twice; the figure's schedule is the one of least loss. Tolerance: the printed
    // 0.01 h plus the 0.007 h the thesis truncates 22.987 h by.
    void figure48OnCurve()
    {
        const std::vector<Point> curve = points(tradeoff(QStringLiteral("--burns 5 --points 400")));
        QVERIFY(curve.size() >= 300);
        for (auto [lambda, hours] : {std::pair{-5000.0, 27.02}, std::pair{0.0, 22.98}, std::pair{20000.0, 18.79}}) {
            double bestLoss = 1e300;
            double bestTime = 0;
            for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
                const Point& a = curve[i];
                const Point& b = curve[i + 1];
                if ((a.lambda - lambda) * (b.lambda - lambda) > 0 || a.lambda == b.lambda)
                    continue;
                const double u = (lambda - a.lambda) / (b.lambda - a.lambda);
                const double loss = a.loss + u * (b.loss - a.loss);
                if (loss < bestLoss) {
                    bestLoss = loss;
                    bestTime = a.transferTime + u * (b.transferTime - a.transferTime);
                }
            }
            QVERIFY2(bestLoss < 1e300, qPrintable(QStringLiteral("lambda %1 not on the curve").arg(lambda)));
            CLI_VERIFY_NEAR(bestTime, hours, 0.02);
        }
    }

    // (3.1-11): a point meets the short-burn limit iff its longest burn is under Tb_max = 837.6 s.
    // Points are ordered by transfer time along each curve.
    void shortBurnFlag()
    {
        const std::vector<Point> all = points(tradeoff(QStringLiteral("--burns 4-6 --points 60")));
        QVERIFY(!all.empty());
        for (std::size_t i = 0; i < all.size(); ++i) {
            const Point& p = all[i];
            if (std::abs(p.longest - 837.6) > 0.1)
                QCOMPARE(p.shortBurn, p.longest < 837.6);
            if (i > 0 && all[i - 1].n == p.n)
                QVERIFY(all[i - 1].transferTime <= p.transferTime);
        }
    }

    // The lower envelope, by its definition: an envelope point meets the short-burn limit, and
    // no other curve's short-burn segment is below it at the same T_s. Chords of the other
    // curves are compared (0.05 ft/s allows for their curvature between 200 points).
    void envelope()
    {
        const std::vector<Point> all = points(tradeoff(QStringLiteral("--burns 4-8 --points 200")));
        int onEnvelope = 0;
        for (const Point& p : all) {
            if (!p.envelope)
                continue;
            ++onEnvelope;
            QVERIFY(p.shortBurn);
            for (std::size_t i = 0; i + 1 < all.size(); ++i) {
                const Point& a = all[i];
                const Point& b = all[i + 1];
                if (a.n != b.n || a.n == p.n || !a.shortBurn || !b.shortBurn)
                    continue;
                if (p.transferTime < a.transferTime || p.transferTime > b.transferTime || a.transferTime == b.transferTime)
                    continue;
                const double u = (p.transferTime - a.transferTime) / (b.transferTime - a.transferTime);
                const double loss = a.loss + u * (b.loss - a.loss);
                QVERIFY2(loss >= p.loss - 0.05, qPrintable(QStringLiteral("N = %1 at %2 h: %3 ft/s below envelope N = %4 (%5 ft/s)")
                                                               .arg(a.n).arg(p.transferTime).arg(loss).arg(p.n).arg(p.loss)));
            }
        }
        QVERIFY(onEnvelope > 0);
    }

    void csvMatchesJson()
    {
        const QJsonObject t = tradeoff(QStringLiteral("--burns 5-6 --points 25"));
        const Run r = run(QStringLiteral("--units thesis --format csv tradeoff --vinf 5000 --burns 5-6 --points 25"));
        QCOMPARE(r.code, 0);
        const Csv csv = parseCsv(r.out);
        QCOMPARE(csv.header, QStringList({"n", "lambda_ft", "dv1_ft_s", "transfer_time_h", "gravity_loss_ft_s",
                                          "longest_burn_time_s", "short_burn_ok", "on_envelope"}));
        const QJsonArray rows = t.value("points").toArray();
        QCOMPARE(qsizetype(csv.rows.size()), rows.size());
        for (std::size_t i = 0; i < csv.rows.size(); ++i) {
            const QJsonObject p = rows.at(static_cast<qsizetype>(i)).toObject();
            QCOMPARE(csv.at(i, "n").toInt(), p.value("n").toInt());
            CLI_VERIFY_NEAR(csv.number(i, "lambda_ft"), p.value("lambda").toDouble(), 1e-6);
            CLI_VERIFY_NEAR(csv.number(i, "transfer_time_h"), p.value("transfer_time_h").toDouble(), 1e-9);
            CLI_VERIFY_NEAR(csv.number(i, "gravity_loss_ft_s"), p.value("gravity_loss").toDouble(), 1e-9);
            QCOMPARE(csv.at(i, "on_envelope") == QLatin1String("true"), p.value("on_envelope").toBool());
        }
        const Run table = run(QStringLiteral("--units thesis tradeoff --vinf 5000 --burns 5-6 --points 25"));
        QCOMPARE(table.code, 0);
        for (const char* text : {"N = 5", "N = 6", "T_s (h)", "loss (ft/s)", "lambda (ft)"})
            QVERIFY2(table.out.contains(QLatin1String(text)), text);
    }
};

QTEST_GUILESS_MAIN(TestCliTradeoff)
#include "test_cli_tradeoff.moc"
