// The Which N tab: the comparison of every N of the Loss against N range, its CSV export, and
// a row's click making that N the workbench's.
#include "perigee/widgets/mainwindow.h"

#include "perigee/model/whichn.h"
#include "perigee/widgets/designchart.h"
#include "perigee/widgets/plotstyle.h"
#include "perigee/widgets/whichnpanel.h"

#include <QFileDialog>
#include <QSaveFile>
#include <QStatusBar>
#include <QTabWidget>

namespace perigee::widgets {

namespace {

QString whichNCaption(const io::WhichNTable& table, int lo, int hi, bool designing, UnitSystem u)
{
    QString text = QObject::tr("N = %1 to %2, the Loss against N range. <b>Singleton</b>: his time-open schedule (\u03BB = 0), "
                               "Robbins' loss. <b>Designed</b>: the finite-burn optimum of the integrated trajectory, time-open. "
                               "Click a row to use its N, a header to sort.")
                       .arg(lo)
                       .arg(hi);
    if (table.requiredTransferTime) {
        const QString hours = plotstyle::number(*table.requiredTransferTime / 3600.0, 2);
        if (table.bestBurns) {
            text += QObject::tr("<br><b>Required T_s = %1 h: the best N is %2</b> (Singleton's loss %3 with every burn short, as "
                                "perigee-cli best answers)")
                        .arg(hours)
                        .arg(*table.bestBurns)
                        .arg(plotstyle::quantity(table.bestLoss, u, Quantity::Speed, 2));
            if (*table.bestBurns < lo || *table.bestBurns > hi)
                text += QObject::tr("; it lies outside the rows: widen the range on Loss against N to see its design");
            text += QLatin1Char('.');
        } else {
            text += QObject::tr("<br><b>Required T_s = %1 h: no N meets it with every burn short.</b>").arg(hours);
        }
    }
    if (designing)
        text += QObject::tr("<br>Designing\u2026 rows fill in as each N is designed.");
    return text;
}

} // namespace

void MainWindow::buildWhichNTab()
{
    m_whichN = new WhichNPanel;
    m_tabs->addTab(m_whichN, tr("&Which N"));
    connect(m_whichN, &WhichNPanel::burnsChosen, this, [this](int burns) {
        io::WorkbenchSettings next = m_model->settings();
        next.burns = burns;
        applySettings(next, -1, tr("Select N in Which N"));
        m_designChart->selectBurns(burns);
    });
    connect(m_whichN, &WhichNPanel::exportRequested, this, &MainWindow::exportWhichNDialog);
    connect(m_designChart, &DesignChart::designsChanged, this, &MainWindow::updateWhichN);
    connect(m_tabs, &QTabWidget::currentChanged, this, [this] {
        if (m_whichNDirty && m_tabs->currentWidget() == m_whichN)
            updateWhichN();
    });
}

io::WhichNTable MainWindow::whichNTable() const
{
    static const std::map<int, model::DesignSweepPoint> none;
    const model::WorkbenchResults& r = m_model->results();
    if (!r.inputsValid)
        return {};
    const auto& points = m_designChart->isCurrent() ? m_designChart->sweep()->points() : none;
    return model::whichNTable(r, points, m_designChart->sweptMinBurns(), m_designChart->sweptMaxBurns());
}

void MainWindow::updateWhichN()
{
    // Filled when shown: a dragged slider does not rebuild a hidden table every step.
    m_whichNDirty = m_tabs->currentWidget() != m_whichN;
    if (m_whichNDirty)
        return;
    const model::WorkbenchResults& r = m_model->results();
    const io::WhichNTable table = whichNTable();
    const QString caption = r.inputsValid ? whichNCaption(table, m_designChart->sweptMinBurns(), m_designChart->sweptMaxBurns(),
                                                          !m_designChart->isCurrent() || m_designChart->sweep()->isRunning(),
                                                          r.settings.units)
                                          : tr("No table: %1").arg(m_model->problemText());
    m_whichN->setTable(table, r.settings.units, r.settings.burns, caption);
}

QString MainWindow::exportWhichN(const QString& path) const
{
    const io::WhichNTable table = whichNTable();
    if (table.rows.empty())
        return tr("There is no Which N table to export: %1").arg(m_model->problemText());
    QSaveFile file(path);
    const QByteArray bytes = io::whichNCsvText(table, m_model->settings().units);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
        return tr("Cannot write %1: %2").arg(path, file.errorString());
    return {};
}

void MainWindow::exportWhichNDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the Which N table"), QStringLiteral("which-n.csv"), tr("CSV (*.csv)"));
    if (path.isEmpty())
        return;
    if (const QString error = exportWhichN(path); !error.isEmpty())
        showMessage(error, true);
    else
        statusBar()->showMessage(tr("Exported %1").arg(path), 4000);
}

} // namespace perigee::widgets
