// The flown trajectory as a CCSDS OEM: the File menu's action, its state, the file dialog.
#include "perigee/widgets/mainwindow.h"

#include "perigee/base/error.h"
#include "perigee/model/reasontext.h"
#include "perigee/model/trajectoryexport.h"
#include "perigee/widgets/departurepanel.h"
#include "perigee/widgets/designchart.h"

#include <QAction>
#include <QFileDialog>
#include <QGuiApplication>
#include <QInputDialog>
#include <QMenu>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolButton>

namespace perigee::widgets {

MainWindow::Trajectory MainWindow::trajectoryShown() const
{
    return m_tabs->currentWidget() == m_departurePanel ? Trajectory::Departure : Trajectory::Design;
}

QString MainWindow::trajectoryExportProblem(Trajectory which) const
{
    if (which == Trajectory::Departure)
        return model::departureOemProblem(m_departurePanel->answer());
    const model::DesignSweepPoint* point = m_designChart->currentPoint(m_designChart->selectedBurns());
    return model::designOemProblem(m_model->settings().bodyKey, point && point->error.empty() ? &point->design : nullptr);
}

QString MainWindow::exportTrajectory(const QString& path, Trajectory which, const QDateTime& epoch) const
{
    if (const QString why = trajectoryExportProblem(which); !why.isEmpty())
        return why;
    io::OemMessage message;
    try {
        if (which == Trajectory::Departure) {
            message = model::departureOem(*m_departurePanel->answer(), epoch);
        } else {
            const model::DesignSweepPoint& point = *m_designChart->currentPoint(m_designChart->selectedBurns());
            message = model::designOem(m_designChart->sweep()->request().problem, m_model->settings().bodyKey, point.design,
                                       m_designChart->sweep()->request().options, epoch);
        }
    } catch (const Error& e) {
        return tr("Cannot export the trajectory to %1: %2").arg(path, model::reasonText(e.message(), m_model->settings().units));
    }
    QString error;
    return io::writeOem(path, message, &error) ? QString() : error;
}

void MainWindow::addTrajectoryAction(QMenu* file)
{
    m_trajectoryAction = file->addAction(tr("Export &trajectory (CCSDS OEM)\u2026"), this, &MainWindow::exportTrajectoryDialog);
    file->setToolTipsVisible(true);
    // Each shown only on its tab, where the action writes that tab's flight.
    m_departurePanel->exportTrajectoryButton()->setDefaultAction(m_trajectoryAction);
    m_designChart->exportTrajectoryButton()->setDefaultAction(m_trajectoryAction);
    connect(m_tabs, &QTabWidget::currentChanged, this, &MainWindow::updateTrajectoryAction);
    connect(m_departurePanel, &DeparturePanel::resultsChanged, this, &MainWindow::updateTrajectoryAction);
    connect(m_designChart, &DesignChart::designsChanged, this, &MainWindow::updateTrajectoryAction);
    connect(m_designChart, &DesignChart::burnsSelected, this, &MainWindow::updateTrajectoryAction);
    connect(m_model, &model::WorkbenchModel::resultsChanged, this, &MainWindow::updateTrajectoryAction);
    updateTrajectoryAction();
}

void MainWindow::updateTrajectoryAction()
{
    if (!m_trajectoryAction)
        return;
    const Trajectory which = trajectoryShown();
    const QString why = trajectoryExportProblem(which);
    m_trajectoryAction->setEnabled(why.isEmpty());
    m_trajectoryAction->setToolTip(!why.isEmpty()                    ? why
                                   : which == Trajectory::Departure ? tr("The departure's solution with the least loss, as a CCSDS OEM")
                                                                    : tr("The design of the selected N, as a CCSDS OEM"));
}

void MainWindow::exportTrajectoryDialog()
{
    const Trajectory which = trajectoryShown();
    if (const QString why = trajectoryExportProblem(which); !why.isEmpty()) {
        showMessage(why, true);
        return;
    }
    const QString path = QFileDialog::getSaveFileName(this, tr("Export trajectory"),
                                                      which == Trajectory::Departure ? QStringLiteral("departure.oem") : QStringLiteral("design.oem"),
                                                      tr("CCSDS OEM (*.oem);;All files (*)"));
    if (path.isEmpty())
        return;
    bool ok = false;
    const QString epochText =
        QInputDialog::getText(this, tr("Export trajectory"), tr("UTC of burn 1's ignition (ISO 8601, YYYY-MM-DDThh:mm:ss[.fff][Z]):"),
                              QLineEdit::Normal, model::defaultOemEpoch().toString(Qt::ISODate), &ok);
    if (!ok)
        return;
    const std::optional<QDateTime> epoch = io::parseUtcEpoch(epochText);
    if (!epoch) {
        showMessage(tr("The epoch '%1' is not a UTC epoch: use ISO 8601, YYYY-MM-DDThh:mm:ss[.fff][Z], years %2 to %3")
                        .arg(epochText)
                        .arg(io::oemFirstYear)
                        .arg(io::oemLastYear),
                    true);
        return;
    }
    QGuiApplication::setOverrideCursor(Qt::WaitCursor);
    const QString error = exportTrajectory(path, which, *epoch);
    QGuiApplication::restoreOverrideCursor();
    if (!error.isEmpty())
        showMessage(error, true);
    else
        statusBar()->showMessage(tr("Exported the trajectory to %1").arg(path), 4000);
}

} // namespace perigee::widgets
