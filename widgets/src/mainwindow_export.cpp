// Exports: the figures, the data each plots, the schedule; the clipboard copy.
#include "perigee/widgets/mainwindow.h"

#include "perigee/io/design_report.h"
#include "perigee/io/families_report.h"
#include "perigee/io/report.h"
#include "perigee/widgets/coppspanel.h"
#include "perigee/widgets/departurepanel.h"
#include "perigee/widgets/designchart.h"
#include "perigee/widgets/figureexportdialog.h"
#include "perigee/widgets/plotbase.h"

#include <QApplication>
#include <QClipboard>
#include <QDir>
#include <QFileDialog>
#include <QMimeData>
#include <QSaveFile>
#include <QStatusBar>
#include <QTabWidget>

namespace perigee::widgets {

namespace {
QString writeBytes(const QString& path, const QByteArray& bytes)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return QObject::tr("Cannot write %1: %2").arg(path, file.errorString());
    if (file.write(bytes) != bytes.size() || !file.commit())
        return QObject::tr("Cannot write %1: %2").arg(path, file.errorString());
    return {};
}
} // namespace

QByteArray MainWindow::scheduleTsv() const
{
    const auto& last = m_model->lastValid();
    if (!m_model->results().scheduleOk || !last)
        return {};
    return io::scheduleTsvText(last->problem, *last->schedule.schedule, m_model->settings().units);
}

void MainWindow::copySchedule()
{
    const QByteArray tsv = scheduleTsv();
    if (tsv.isEmpty()) {
        showMessage(tr("Nothing to copy: there is no valid schedule for the current inputs."), true);
        return;
    }
    auto* mime = new QMimeData;
    mime->setText(QString::fromUtf8(tsv));
    mime->setData(QStringLiteral("text/tab-separated-values"), tsv);
    QApplication::clipboard()->setMimeData(mime);
    statusBar()->showMessage(tr("Copied the schedule table (tab-separated) to the clipboard"), 4000);
}

QString MainWindow::exportSchedule(const QString& path, io::ReportFormat format) const
{
    const model::WorkbenchResults& r = m_model->results();
    if (!r.scheduleOk)
        return tr("There is no valid schedule to export: %1").arg(m_model->problemText());
    const Schedule& s = *r.schedule.schedule;
    if (format != io::ReportFormat::Json)
        return writeBytes(path, io::scheduleCsvText(r.problem, s, r.settings.units));
    // perigee-cli schedule's JSON; in Required-T_s mode with the N the workbench recommends.
    QJsonObject json = io::scheduleJson(r.problem, s, r.settings.units);
    if (r.settings.mode == io::ScheduleMode::FixedTransferTime)
        json[QStringLiteral("best")] = io::whichNBestJson(whichNTable(), r.settings.units);
    return writeBytes(path, io::jsonText(json));
}

QByteArray MainWindow::figureData(const QString& stem) const
{
    const model::WorkbenchResults& r = m_model->results();
    const UnitSystem u = r.settings.units;
    if (!r.inputsValid)
        return {};
    if (stem == QLatin1String("schedule") || stem == QLatin1String("orbit")) {
        if (!r.scheduleOk)
            return {};
        if (stem == QLatin1String("schedule"))
            return io::scheduleCsvText(r.problem, *r.schedule.schedule, u);
        if (r.trajectory.empty())
            return {};
        QByteArray out = io::trajectoryCsvHeader(u);
        for (const TrajectorySample& sample : r.trajectory)
            out += io::trajectoryCsvRow(r.settings.steering, sample, u);
        return out;
    }
    if (stem == QLatin1String("tradeoff"))
        return r.tradeoff.curves.empty() ? QByteArray() : io::tradeoffCsvText(r.problem, r.tradeoff, u);
    if (stem == QLatin1String("verification"))
        return r.scheduleOk && !r.verification.empty() ? io::verifyCsvText(r.problem, *r.schedule.schedule, r.verification, u)
                                                       : QByteArray();
    if (stem == QLatin1String("design-loss")) {
        // The designs plotted, as perigee-cli design --format csv writes them.
        if (!m_designChart->isCurrent() || m_designChart->sweep()->points().empty())
            return {};
        io::DesignReport report;
        report.c3 = m_designChart->sweep()->request().target.c3();
        for (const auto& [n, point] : m_designChart->sweep()->points())
            if (point.error.empty())
                report.designs.push_back(point.design);
        return io::designCsvText(m_designChart->sweep()->request().problem, report, u);
    }
    if (stem == QLatin1String("copps-meter"))
        return m_coppsPanel->meter().empty() ? QByteArray() : io::meterCsvText(m_coppsPanel->meter(), u);
    if (stem.startsWith(QLatin1String("families-")))
        return r.families ? io::familiesCsvText(r.problem, *r.families, u,
                                                stem.endsWith(QLatin1String("-vs-dv1")) ? io::FamiliesFigures::Scan
                                                                                       : io::FamiliesFigures::ByBurns)
                          : QByteArray();
    return {};
}

QString MainWindow::exportFigureTo(const QString& stem, const QString& path, FigureFormat format,
                                   const FigureExportOptions& options) const
{
    for (const auto& [name, plot] : figures())
        if (name == stem)
            return exportFigure(plot, path, format, options);
    return tr("There is no figure called '%1'").arg(stem);
}

QString MainWindow::exportAll(const QString& dirPath, const QSize& figureSize)
{
    QDir dir(dirPath);
    if (!dir.exists() && !QDir().mkpath(dirPath))
        return tr("Cannot create the folder %1").arg(dirPath);
    m_model->waitForBackground();
    m_designChart->waitForSweep();
    m_coppsPanel->waitForResults();
    m_departurePanel->waitForResults();
    QApplication::processEvents();
    QStringList errors;
    for (const auto& [name, plot] : figures()) {
        for (FigureFormat format : {FigureFormat::Png, FigureFormat::Pdf}) {
            FigureExportOptions options;
            options.width = figureSize.width();
            options.height = figureSize.height();
            options.resolution = 96.0;
            const QString error = exportFigure(plot, dir.filePath(name + QLatin1Char('.') + toString(format)), format, options);
            if (!error.isEmpty())
                errors << error;
        }
    }
    for (auto [format, suffix] : {std::pair{io::ReportFormat::Csv, "csv"}, std::pair{io::ReportFormat::Json, "json"}}) {
        const QString error = exportSchedule(dir.filePath(QStringLiteral("schedule.") + QLatin1String(suffix)), format);
        if (!error.isEmpty())
            errors << error;
    }
    // The Which N table, as its tab's Export CSV writes it, and as JSON.
    if (const QString error = exportWhichN(dir.filePath(QStringLiteral("which-n.csv"))); !error.isEmpty())
        errors << error;
    else if (const QString jsonError = writeBytes(dir.filePath(QStringLiteral("which-n.json")),
                                                  io::jsonText(io::whichNJson(whichNTable(), m_model->settings().units)));
             !jsonError.isEmpty())
        errors << jsonError;
    // Beside each figure, the data it plots (schedule.csv is the schedule's, written above).
    for (const auto& [name, plot] : figures()) {
        Q_UNUSED(plot);
        if (name == QLatin1String("schedule"))
            continue;
        const QByteArray plotted = figureData(name);
        if (!plotted.isEmpty())
            if (const QString error = writeBytes(dir.filePath(name + QStringLiteral(".csv")), plotted); !error.isEmpty())
                errors << error;
    }
    return errors.join(QLatin1Char('\n'));
}

void MainWindow::exportFigureDialog()
{
    const auto figs = figures();
    QStringList stems;
    int viewed = -1;
    // The figure being viewed: the current tab's first plot.
    const auto* tab = qobject_cast<PlotBase*>(m_tabs->currentWidget());
    for (const auto& [stem, plot] : figs) {
        if (tab && !tab->plots().isEmpty() && plot == tab->plots().constFirst())
            viewed = static_cast<int>(stems.size());
        stems << stem;
    }
    FigureExportDialog dialog(stems, viewed, this);
    if (dialog.exec() != QDialog::Accepted || dialog.figure().isEmpty())
        return;
    QString path = QFileDialog::getSaveFileName(this, tr("Export figure"), dialog.suggestedFileName(), dialog.fileFilter());
    if (path.isEmpty())
        return;
    path = withFigureSuffix(path, dialog.format());
    QString error = exportFigureTo(dialog.figure(), path, dialog.format(), dialog.options());
    // Beside it, the data it plots: tradeoff.png -> tradeoff.csv.
    const QByteArray plotted = figureData(dialog.figure());
    const QString dataPath = figureDataPath(path);
    if (error.isEmpty() && !plotted.isEmpty())
        error = writeBytes(dataPath, plotted);
    if (!error.isEmpty())
        showMessage(error, true);
    else
        statusBar()->showMessage(plotted.isEmpty() ? tr("Exported %1").arg(path) : tr("Exported %1 and its data, %2").arg(path, dataPath), 4000);
}

void MainWindow::exportScheduleDialog(io::ReportFormat format)
{
    const bool json = format == io::ReportFormat::Json;
    QString path = QFileDialog::getSaveFileName(this, tr("Export schedule"), json ? QStringLiteral("schedule.json") : QStringLiteral("schedule.csv"),
                                                json ? tr("JSON (*.json)") : tr("CSV (*.csv)"));
    if (path.isEmpty())
        return;
    const QString error = exportSchedule(path, format);
    if (!error.isEmpty())
        showMessage(error, true);
    else
        statusBar()->showMessage(tr("Exported %1").arg(path), 4000);
}

} // namespace perigee::widgets
