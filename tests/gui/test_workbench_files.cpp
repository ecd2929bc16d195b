// Exports from the workbench: every figure in every format is a valid file, the schedule CSV
// and JSON are byte-identical to what perigee-cli prints for the same inputs, the clipboard
// holds the tab-separated table, and a failed export leaves the old file alone.
#include "gui_harness.h"

#include "cli.h"
#include "perigee/io/report.h"
#include "perigee/singleton/solver.h"
#include "perigee/widgets/application.h"
#include "perigee/widgets/scheduletable.h"

#include <QAbstractItemModel>
#include <QApplication>
#include <QClipboard>
#include <cmath>
#include <functional>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <set>

using namespace perigee;
using namespace perigee::model;
using namespace perigee::widgets;

namespace {
using guitest::readAll;

int distinctColours(const QImage& image)
{
    std::set<QRgb> colours;
    for (int y = 0; y < image.height(); y += 4)
        for (int x = 0; x < image.width(); x += 4)
            colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

// Same lines, same columns, the same text fields and numbers (also the values of "key=value"
// comment fields) equal to 1e-9 relative: the
// session's parking radius is body radius + altitude, which can differ from the CLI's
// Appendix B radius in the last bit, and a root found from there in the 12th digit.
// `equal`, when given, decides a numeric cell by its column's header name instead.
void sameCsv(const QString& actual, const QString& expected,
             const std::function<bool(const QString& column, double a, double e)>& equal = {})
{
    const QStringList a = actual.split(QLatin1Char('\n'));
    const QStringList e = expected.split(QLatin1Char('\n'));
    QCOMPARE(a.size(), e.size());
    QStringList header;
    for (int i = 0; i < a.size(); ++i) {
        const QStringList fa = a[i].split(QLatin1Char(','));
        const QStringList fe = e[i].split(QLatin1Char(','));
        if (header.isEmpty() && !a[i].startsWith(QLatin1Char('#')))
            header = fe;
        QVERIFY2(fa.size() == fe.size(), qPrintable(a[i] + QStringLiteral(" | ") + e[i]));
        for (int k = 0; k < fa.size(); ++k) {
            // A "# key=value" comment field compares its key as text and its value as a number.
            const qsizetype eqa = fa[k].indexOf(QLatin1Char('=')), eqe = fe[k].indexOf(QLatin1Char('='));
            if (eqa >= 0 && eqe >= 0)
                QVERIFY2(fa[k].left(eqa) == fe[k].left(eqe), qPrintable(a[i] + QStringLiteral(" | ") + e[i]));
            const QString textA = eqa >= 0 ? fa[k].mid(eqa + 1) : fa[k];
            const QString textE = eqe >= 0 ? fe[k].mid(eqe + 1) : fe[k];
            bool oka = false, oke = false;
            const double va = textA.toDouble(&oka), ve = textE.toDouble(&oke);
            if (oka && oke && equal && !a[i].startsWith(QLatin1Char('#')) && k < header.size())
                QVERIFY2(equal(header[k], va, ve), qPrintable(a[i] + QStringLiteral(" | ") + e[i]));
            else if (oka && oke)
                QVERIFY2(std::fabs(va - ve) <= 1e-9 * std::max(1.0, std::fabs(ve)), qPrintable(a[i] + QStringLiteral(" | ") + e[i]));
            else
                QVERIFY2(textA == textE, qPrintable(a[i] + QStringLiteral(" | ") + e[i]));
        }
    }
}

QString runCliText(const QStringList& args)
{
    QString out, err;
    QTextStream o(&out), e(&err);
    const int code = perigee::cli::runCli(args, o, e);
    o.flush();
    if (code != 0)
        qWarning("perigee-cli failed (%d): %s", code, qPrintable(err));
    return out;
}
} // namespace

class TestWorkbenchFiles : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void everyFigureInEveryFormat()
    {
        auto w = guitest::makeWindow(true);
        QVERIFY(w->model()->waitForBackground(120000));
        QTemporaryDir dir;
        const auto figures = w->figures();
        QVERIFY(figures.size() >= 6);
        for (const auto& [name, plot] : figures) {
            Q_UNUSED(plot);
            FigureExportOptions options;
            options.width = 800;
            options.height = 500;
            options.resolution = 150.0;
            const QString png = dir.filePath(name + QStringLiteral(".png"));
            QVERIFY2(w->exportFigureTo(name, png, FigureFormat::Png, options).isEmpty(), qPrintable(name));
            QImage image;
            QVERIFY2(image.load(png), qPrintable(png));
            QCOMPARE(image.size(), QSize(800, 500)); // PNG: the pixel size asked for, at any dpi
            QVERIFY2(distinctColours(image) > 3, qPrintable(name + QStringLiteral(" is blank")));

            const QString pdf = dir.filePath(name + QStringLiteral(".pdf"));
            QVERIFY2(w->exportFigureTo(name, pdf, FigureFormat::Pdf, options).isEmpty(), qPrintable(name));
            QVERIFY(readAll(pdf).startsWith("%PDF"));

            const QString svg = dir.filePath(name + QStringLiteral(".svg"));
            QVERIFY2(w->exportFigureTo(name, svg, FigureFormat::Svg, options).isEmpty(), qPrintable(name));
            QXmlStreamReader xml(readAll(svg));
            bool sawSvg = false;
            while (!xml.atEnd())
                if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("svg"))
                    sawSvg = true;
            QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
            QVERIFY(sawSvg);
        }
        QVERIFY(!w->exportFigureTo(QStringLiteral("no-such-figure"), dir.filePath(QStringLiteral("x.png")), FigureFormat::Png).isEmpty());
    }

    void scheduleExportsEqualTheCli_data()
    {
        QTest::addColumn<QString>("units");
        QTest::addColumn<int>("burns");
        QTest::newRow("thesis N=5") << QStringLiteral("thesis") << 5;
        QTest::newRow("si N=7") << QStringLiteral("si") << 7;
    }
    void scheduleExportsEqualTheCli()
    {
        QFETCH(QString, units);
        QFETCH(int, burns);
        auto w = guitest::makeWindow();
        WorkbenchSettings s = w->model()->settings();
        s.units = units == QLatin1String("si") ? UnitSystem::SI : UnitSystem::Thesis;
        s.burns = burns;
        w->applySettings(s, -1, QStringLiteral("test"));
        const QString vinf = units == QLatin1String("si") ? QStringLiteral("1524") : QStringLiteral("5000");
        QTemporaryDir dir;
        for (const auto& [format, name] : {std::pair{io::ReportFormat::Csv, "csv"}, std::pair{io::ReportFormat::Json, "json"}}) {
            const QString path = dir.filePath(QStringLiteral("schedule.") + QLatin1String(name));
            QVERIFY(w->exportSchedule(path, format).isEmpty());
            const QString expected = runCliText({QStringLiteral("--units"), units, QStringLiteral("--format"), QLatin1String(name),
                                          QStringLiteral("schedule"), QStringLiteral("--vinf"), vinf, QStringLiteral("--burns"),
                                          QString::number(burns)});
            QVERIFY(!expected.isEmpty());
            QCOMPARE(QString::fromUtf8(readAll(path)), expected);
        }
    }

    // In Required-T_s mode the schedule's JSON names the N the workbench recommends, the one
    // perigee-cli best gives, and the Which N table's CSV gains its loss at T_s and best columns.
    void scheduleJsonCarriesTheBestNForARequiredTime()
    {
        auto w = guitest::makeWindow();
        WorkbenchSettings s = w->model()->settings();
        s.mode = io::ScheduleMode::FixedTransferTime;
        s.transferTime = 20.0 * 3600.0;
        w->applySettings(s, -1, QStringLiteral("test"));
        QVERIFY(w->model()->results().scheduleOk);
        const QJsonObject cli = QJsonDocument::fromJson(runCliText({QStringLiteral("--units"), QStringLiteral("thesis"), QStringLiteral("--format"),
                                                                    QStringLiteral("json"), QStringLiteral("best"), QStringLiteral("--vinf"),
                                                                    QStringLiteral("5000"), QStringLiteral("--transfer-time"), QStringLiteral("20")})
                                                             .toUtf8())
                                    .object();
        QTemporaryDir dir;
        QVERIFY(w->exportSchedule(dir.filePath(QStringLiteral("schedule.json")), io::ReportFormat::Json).isEmpty());
        const QJsonObject best = QJsonDocument::fromJson(readAll(dir.filePath(QStringLiteral("schedule.json")))).object()[QStringLiteral("best")].toObject();
        QCOMPARE(best[QStringLiteral("n")].toInt(), cli[QStringLiteral("n_burns")].toInt());
        QVERIFY(std::fabs(best[QStringLiteral("gravity_loss")].toDouble() - cli[QStringLiteral("gravity_loss")].toDouble()) <= 1e-9 * cli[QStringLiteral("gravity_loss")].toDouble());
        QVERIFY(w->exportWhichN(dir.filePath(QStringLiteral("which-n.csv"))).isEmpty());
        const QStringList lines = QString::fromUtf8(readAll(dir.filePath(QStringLiteral("which-n.csv")))).trimmed().split(QLatin1Char('\n'));
        QVERIFY(lines.value(0).startsWith(QStringLiteral("# required_transfer_time_h=20,best_n=%1,").arg(cli[QStringLiteral("n_burns")].toInt())));
        QVERIFY(lines.value(1).contains(QStringLiteral(",timed_loss_ft_s,best,")));
        QCOMPARE(lines.size(), 2 + 10);
    }

    void figureDataCsvsMatchTheCli()
    {
        auto w = guitest::makeWindow(true);
        QVERIFY(w->model()->waitForBackground(120000));
        const WorkbenchResults& r = w->model()->results();
        QVERIFY(r.tradeoffFine);
        QTemporaryDir dir;
        QVERIFY(w->exportAll(dir.path()).isEmpty());
        // Every figure with data has its CSV beside its PNG, named like it.
        for (const char* name : {"schedule", "orbit", "tradeoff", "verification", "copps-meter"}) {
            QVERIFY2(QFile::exists(dir.filePath(QLatin1String(name) + QStringLiteral(".png"))), name);
            QVERIFY2(!readAll(dir.filePath(QLatin1String(name) + QStringLiteral(".csv"))).isEmpty(), name);
        }
        // The tradeoff data is what `perigee-cli tradeoff` prints for the same request: the N
        // drawn, the fine family's points per curve.
        const QString tradeoff = runCliText({QStringLiteral("--units"), QStringLiteral("thesis"), QStringLiteral("--format"),
                                             QStringLiteral("csv"), QStringLiteral("tradeoff"), QStringLiteral("--vinf"),
                                             QStringLiteral("5000"), QStringLiteral("--burns"),
                                             QStringLiteral("%1-%2").arg(r.tradeoffMinBurns).arg(r.tradeoffMaxBurns),
                                             QStringLiteral("--points"), QString::number(r.settings.tradeoffPoints)});
        QVERIFY(!tradeoff.isEmpty());
        sameCsv(QString::fromUtf8(readAll(dir.filePath(QStringLiteral("tradeoff.csv")))), tradeoff);
        // The verification data is `perigee-cli verify`'s for the same schedule.
        const QString verify = runCliText({QStringLiteral("--units"), QStringLiteral("thesis"), QStringLiteral("--format"),
                                           QStringLiteral("csv"), QStringLiteral("verify"), QStringLiteral("--vinf"),
                                           QStringLiteral("5000"), QStringLiteral("--burns"), QStringLiteral("5"),
                                           QStringLiteral("--steering"), QStringLiteral("all")});
        QVERIFY(!verify.isEmpty());
        sameCsv(QString::fromUtf8(readAll(dir.filePath(QStringLiteral("verification.csv")))), verify);
        // The families figures' data beside their PNGs: the CLI's `families` CSV (the workbench
        // asks for the CLI's defaults: N up to 10, Table 3.1's V_inf), its scan rows beside the
        // two scan figures and its series rows beside the two N figures.
        QVERIFY(r.families);
        const QString families = runCliText({QStringLiteral("--units"), QStringLiteral("thesis"), QStringLiteral("--format"),
                                             QStringLiteral("csv"), QStringLiteral("families")});
        QVERIFY(!families.isEmpty());
        auto rowsOf = [&families](bool scan) {
            QStringList kept;
            for (const QString& line : families.split(QLatin1Char('\n'))) {
                const bool data = !line.startsWith(QLatin1Char('#')) && !line.startsWith(QStringLiteral("figure,")) && !line.isEmpty();
                if (!data || line.startsWith(QStringLiteral("scan,")) == scan)
                    kept << line;
            }
            return kept.join(QLatin1Char('\n'));
        };
        // The session's radius differs from the CLI's Appendix B radius in the last bit. Each
        // family's first sample sits at its edge, found by bisection to 1e-10 of dV1, where V_inf
        // grows like the square root of the distance (Fig. 4.1's vertical tangents): V_inf there is
        // ill-conditioned, V_inf^2 is not, so V_inf is compared by its square, to 1e-9 of VE^2.
        const double escapeSpeed = r.problem.escapeSpeed() / 0.3048;
        auto familiesEqual = [escapeSpeed](const QString& column, double a, double e) {
            if (column == QLatin1String("vinf_ft_s"))
                return std::fabs(a * a - e * e) <= 1e-9 * escapeSpeed * escapeSpeed;
            return std::fabs(a - e) <= 1e-9 * std::max(1.0, std::fabs(e));
        };
        for (const char* name : {"families-vinf-vs-dv1", "families-ts-vs-dv1"})
            sameCsv(QString::fromUtf8(readAll(dir.filePath(QLatin1String(name) + QStringLiteral(".csv")))), rowsOf(true), familiesEqual);
        for (const char* name : {"families-loss-vs-n", "families-ts-vs-n"})
            sameCsv(QString::fromUtf8(readAll(dir.filePath(QLatin1String(name) + QStringLiteral(".csv")))), rowsOf(false), familiesEqual);
        // And the N = 5 optimal row at 5000 ft/s is core's time-open schedule.
        const ScheduleResult core = solveForTarget(r.problem, Target::fromVinf(5000.0 * 0.3048), 5);
        QVERIFY(core.ok());
        bool found = false;
        for (const QString& line : families.split(QLatin1Char('\n'))) {
            const QStringList f = line.split(QLatin1Char(','));
            if (f.size() == 8 && f[0] == QLatin1String("optimal") && f[1] == QLatin1String("5") && f[2] == QLatin1String("5000")) {
                QVERIFY(std::abs(f[5].toDouble() - core.schedule->gravityLoss / 0.3048) < 1e-6);
                QVERIFY(std::abs(f[4].toDouble() - core.schedule->transferTime / 3600.0) < 1e-6);
                found = true;
            }
        }
        QVERIFY(found);
    }

    void clipboardHoldsTheTabSeparatedTable()
    {
        auto w = guitest::makeWindow();
        w->copySchedule();
        const QString text = QApplication::clipboard()->text();
        const ScheduleResult core = solveForTarget(w->model()->settings().problem(), Target::fromVinf(w->model()->settings().vinf), 5);
        QCOMPARE(text, QString::fromUtf8(io::scheduleTsvText(w->model()->settings().problem(), *core.schedule, UnitSystem::Thesis)));
        const QStringList lines = text.trimmed().split(QLatin1Char('\n'));
        QCOMPARE(lines.size(), 1 + 5); // header and one row per burn
        QVERIFY(lines.first().contains(QLatin1Char('\t')));
        auto* tabs = w->findChild<QTabWidget*>(QStringLiteral("plotTabs"));
        QVERIFY(tabs);
        tabs->setCurrentWidget(w->scheduleTable()); // the table fills when shown
        const QAbstractItemModel* table = w->scheduleTable()->model();
        auto cell = [table](int row, int column) { return table->data(table->index(row, column)).toString(); };
        QCOMPARE(table->rowCount(), 5 + 1); // the burns and a totals row
        QCOMPARE(cell(0, 1), QString::number(core.schedule->burns[0].impulse / 0.3048, 'f', 1));
        // Totals: Delta-V_I = 10953 ft/s (Figure 4.8's heading), the sum of the burn times.
        QCOMPARE(cell(5, 0), QStringLiteral("Total"));
        QVERIFY(cell(5, 1).startsWith(QStringLiteral("1095")));
        double burnTime = 0.0;
        for (int k = 0; k < 5; ++k)
            burnTime += cell(k, 2).toDouble();
        QVERIFY(std::fabs(cell(5, 2).toDouble() - burnTime) <= 0.3); // rounding of five cells
    }

    void failedExportKeepsTheOldFile()
    {
        auto w = guitest::makeWindow();
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("old.csv"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("precious\n");
        }
        QVERIFY(!w->exportSchedule(dir.path(), io::ReportFormat::Csv).isEmpty());                       // a directory
        QVERIFY(!w->exportSchedule(dir.filePath(QStringLiteral("no/dir/x.csv")), io::ReportFormat::Csv).isEmpty());
        QVERIFY(!w->exportFigureTo(QStringLiteral("schedule"), dir.path(), FigureFormat::Png).isEmpty());
        QCOMPARE(readAll(path), QByteArray("precious\n"));
        // Infeasible inputs: nothing to export, and the file is untouched.
        WorkbenchSettings s = w->model()->settings();
        s.burns = 2;
        w->applySettings(s, -1, QStringLiteral("test"));
        QVERIFY(!w->exportSchedule(path, io::ReportFormat::Csv).isEmpty());
        QCOMPARE(readAll(path), QByteArray("precious\n"));
    }

    void exportAllWritesEveryFigureAndTheSchedule()
    {
        auto w = guitest::makeWindow(true);
        QTemporaryDir dir;
        QVERIFY(w->exportAll(dir.path()).isEmpty());
        for (const auto& fig : w->figures()) {
            QImage image;
            QVERIFY2(image.load(dir.filePath(fig.first + QStringLiteral(".png"))), qPrintable(fig.first));
            QVERIFY(readAll(dir.filePath(fig.first + QStringLiteral(".pdf"))).startsWith("%PDF"));
        }
        QVERIFY(!readAll(dir.filePath(QStringLiteral("schedule.csv"))).isEmpty());
        QVERIFY(readAll(dir.filePath(QStringLiteral("schedule.json"))).startsWith("{"));
        // The Which N table: a row per N of the Loss against N range, 1 to 10 by default, in
        // the columns docs/workbench.md lists (thesis units, time-open: no T_s columns).
        const QStringList lines = QString::fromUtf8(readAll(dir.filePath(QStringLiteral("which-n.csv")))).trimmed().split(QLatin1Char('\n'));
        QCOMPARE(lines.value(0), QStringLiteral("n,singleton_loss_ft_s,singleton_transfer_time_h,singleton_apogee_altitude_mi,short_burn_ok,"
                                                "design_loss_ft_s,design_total_time_h,longest_burn_s,design_apogee_altitude_mi,status,binding,note"));
        QCOMPARE(lines.size(), 1 + 10);
        QVERIFY(lines.value(5).startsWith(QStringLiteral("5,")));
        QVERIFY(readAll(dir.filePath(QStringLiteral("which-n.json"))).contains("\"rows\""));
    }

    void screenshotRendersTheWindow()
    {
        auto w = guitest::makeWindow(true);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("shot.png"));
        QVERIFY(renderScreenshot(*w, path, QSize(1280, 800)).isEmpty());
        QImage image;
        QVERIFY(image.load(path));
        QCOMPARE(image.size(), QSize(1280, 800));
        QVERIFY(distinctColours(image) > 20);
    }

    void sizeOption()
    {
        QCOMPARE(parseSize(QStringLiteral("1600x1000")), QSize(1600, 1000));
        QCOMPARE(parseSize(QStringLiteral("800X600")), QSize(800, 600));
        QVERIFY(!parseSize(QStringLiteral("10x10")).isValid());
        QVERIFY(!parseSize(QStringLiteral("99999x100")).isValid());
        QVERIFY(!parseSize(QStringLiteral("wide")).isValid());
        QVERIFY(!parseSize(QString()).isValid());
    }
};

QTEST_MAIN(TestWorkbenchFiles)
#include "test_workbench_files.moc"
