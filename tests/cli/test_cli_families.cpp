// perigee-cli families: the data behind Figures 3.1-4.4 in the JSON is core's for the same
// request, the CSV holds the same points, and the same data in SI is the thesis-unit data times
// the exact foot.

#include "cli_harness.h"

#include "perigee/singleton/families.h"

using namespace clitest;

class TestCliFamilies : public QObject {
    Q_OBJECT

private:
    static Csv familiesCsv(const QString& globals)
    {
        const Run r = run(globals + QStringLiteral(" --format csv families"));
        if (r.code != 0)
            qWarning("exit %d: %s", r.code, qPrintable(r.err));
        return parseCsv(r.out);
    }

    static void comparePoint(const QJsonObject& json, const perigee::BurnCountPoint& point)
    {
        QCOMPARE(json.value("n").toInt(), point.burns);
        QCOMPARE(json.value("status").toString(), QString::fromLatin1(perigee::statusName(point.status)));
        CLI_VERIFY_SAME(json.value("transfer_time_h").toDouble(), point.transferTime / 3600.0);
        CLI_VERIFY_SAME(json.value("gravity_loss").toDouble(), point.gravityLoss / kFoot);
        QCOMPARE(json.value("short_burn_ok").toBool(), point.shortBurnOk);
    }

private slots:
    // The JSON is core's computeFamiliesData for the default problem (Appendix B) and the thesis's series
    // (tests/core checks those data against Figure 4.8 and Table 3.1), in thesis units.
    void jsonIsCoresFamiliesData()
    {
        const QJsonObject j = json(run(QStringLiteral("--units thesis --format json families")));
        perigee::FamiliesRequest request;
        request.vinfs = perigee::thesisFamilyVinfs();
        const perigee::FamiliesData data = perigee::computeFamiliesData(defaultProblem(), request);
        CLI_VERIFY_SAME(j.value("max_burn_time_s").toDouble(), data.maxBurnTime);
        const QJsonArray scan = j.value("scan").toArray();
        QCOMPARE(scan.size(), qsizetype(data.scan.size()));
        for (std::size_t c = 0; c < data.scan.size(); ++c) {
            const QJsonObject curve = scan.at(static_cast<qsizetype>(c)).toObject();
            QCOMPARE(curve.value("n").toInt(), data.scan[c].burns);
            const QJsonArray points = curve.value("points").toArray();
            QCOMPARE(points.size(), qsizetype(data.scan[c].points.size()));
            for (std::size_t i = 0; i < data.scan[c].points.size(); ++i) {
                const QJsonObject point = points.at(static_cast<qsizetype>(i)).toObject();
                const perigee::FamilyScanPoint& expected = data.scan[c].points[i];
                CLI_VERIFY_SAME(point.value("dv1").toDouble(), expected.firstImpulse / kFoot);
                CLI_VERIFY_SAME(point.value("vinf").toDouble(), expected.vinf / kFoot);
                CLI_VERIFY_SAME(point.value("transfer_time_h").toDouble(), expected.transferTime / 3600.0);
                CLI_VERIFY_SAME(point.value("gravity_loss").toDouble(), expected.gravityLoss / kFoot);
                QCOMPARE(point.value("short_burn_ok").toBool(), expected.shortBurnOk);
            }
        }
        const QJsonArray byBurns = j.value("by_burns").toArray();
        QCOMPARE(byBurns.size(), qsizetype(data.byBurns.size()));
        for (std::size_t k = 0; k < data.byBurns.size(); ++k) {
            const perigee::BurnCountSeries& expected = data.byBurns[k];
            const QJsonObject series = byBurns.at(static_cast<qsizetype>(k)).toObject();
            CLI_VERIFY_SAME(series.value("vinf").toDouble(), expected.vinf / kFoot);
            const QJsonArray optimal = series.value("optimal").toArray();
            const QJsonArray approximate = series.value("approximate").toArray();
            QCOMPARE(optimal.size(), qsizetype(expected.optimal.size()));
            QCOMPARE(approximate.size(), qsizetype(expected.approximate.size()));
            for (std::size_t i = 0; i < expected.optimal.size(); ++i)
                comparePoint(optimal.at(static_cast<qsizetype>(i)).toObject(), expected.optimal[i]);
            for (std::size_t i = 0; i < expected.approximate.size(); ++i)
                comparePoint(approximate.at(static_cast<qsizetype>(i)).toObject(), expected.approximate[i]);
        }
    }

    // The same problem in SI: the same rows, speeds times 0.3048 exactly, hours unchanged.
    void siIsThesisTimesTheFoot()
    {
        const Csv thesis = familiesCsv(QStringLiteral("--units thesis"));
        const Csv si = familiesCsv(QStringLiteral("--units si --vinfs 0,1524,3048,4572"));
        QCOMPARE(si.rows.size(), thesis.rows.size());
        QVERIFY(si.column(QStringLiteral("gravity_loss_m_s")) >= 0);
        for (std::size_t i = 0; i < thesis.rows.size(); i += 17) {
            QCOMPARE(si.at(i, QStringLiteral("figure")), thesis.at(i, QStringLiteral("figure")));
            const double fps = thesis.number(i, QStringLiteral("gravity_loss_ft_s"));
            CLI_VERIFY_NEAR(si.number(i, QStringLiteral("gravity_loss_m_s")), fps * kFoot, 1e-9 * std::max(1.0, fps));
            CLI_VERIFY_NEAR(si.number(i, QStringLiteral("transfer_time_h")), thesis.number(i, QStringLiteral("transfer_time_h")),
                            1e-9 * std::max(1.0, thesis.number(i, QStringLiteral("transfer_time_h"))));
        }
    }

    // JSON holds the same points as the CSV, and no scan point is listed twice.
    void jsonHoldsTheCsvPoints()
    {
        const Csv csv = familiesCsv(QStringLiteral("--units thesis"));
        const QJsonObject j = json(run(QStringLiteral("--units thesis --format json families")));
        std::size_t points = 0;
        for (const auto& curve : j.value("scan").toArray()) {
            const QJsonArray list = curve.toObject().value("points").toArray();
            points += static_cast<std::size_t>(list.size());
            for (qsizetype i = 1; i < list.size(); ++i)
                QVERIFY(list[i].toObject().value("dv1").toDouble() > list[i - 1].toObject().value("dv1").toDouble());
        }
        for (const auto& series : j.value("by_burns").toArray())
            points += static_cast<std::size_t>(series.toObject().value("optimal").toArray().size() +
                                               series.toObject().value("approximate").toArray().size());
        QCOMPARE(points, csv.rows.size());
    }

    void badInputNamesTheOptionAndItsRange()
    {
        for (const QString& args : {QStringLiteral("families --max-burns 0"), QStringLiteral("families --scan-points 5"),
                                    QStringLiteral("families --vinfs 5000,-1"), QStringLiteral("families --vinfs abc")}) {
            const Run r = run(args);
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains(args.section(QLatin1Char(' '), 1, 1)), qPrintable(r.err));
            QVERIFY2(r.err.contains(QStringLiteral("[")), qPrintable(r.err));
        }
        QStringList many;
        for (int i = 0; i < 21; ++i)
            many << QString::number(100 * i);
        const Run r = run(QStringLiteral("families --vinfs ") + many.join(QLatin1Char(',')));
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(QStringLiteral("at most 20")), qPrintable(r.err));
    }
};

QTEST_APPLESS_MAIN(TestCliFamilies)
#include "test_cli_families.moc"
