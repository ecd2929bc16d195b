#pragma once

#include "perigee/base/problem.h"
#include "perigee/departure/departure.h"
#include "perigee/io/session.h"
#include "perigee/model/backgroundjob.h"
#include "perigee/model/departurejob.h"
#include "perigee/widgets/plotbase.h"

#include <string>

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QToolButton;

namespace perigee::widgets {

// What the panel's controls edit: the model's departure request.
using model::DepartureSettings;

// Aims the departure at an asymptote (RLA, DLA) of the workbench's own target (its C3) on the
// workbench's N burns, from its vehicle and parking orbit; a bound target (C3 <= 0) is refused
// with the reason and nothing is aimed. J2 on or off, flying Singleton's schedule or the design engine's burns (a selector). A
// sky map (RA against Dec) shows the parking plane's great circle for each branch, the target
// asymptote, the achieved ones, where the no-J2 plan goes when flown with J2, and the apse line
// after each burn; the status line gives RAAN and ignition point. aimDeparture runs on a
// BackgroundJob (model::aimForSettings); edits arriving while it runs are coalesced into one
// more run.
class DeparturePanel : public PlotBase {
    Q_OBJECT
public:
    // SettingsCommand ids of its edits (apart from ParameterPanel's): a dragged slider is one step.
    enum Field { InclinationField = 101, RightAscensionField, DeclinationField, J2Field, ScheduleField };

    explicit DeparturePanel(QWidget* parent = nullptr);
    ~DeparturePanel() override;

    // The workbench's problem (mu, R, F/W, Isp) and its settings: the body (for J2), the
    // target, Burns N, the units and the departure's own settings (workbench.departure).
    void setWorkbench(const EscapeProblem& problem, const io::WorkbenchSettings& workbench);
    // Without a workbench (tests): the departure settings alone, aimed at once.
    void setSettings(const DepartureSettings& settings);
    const DepartureSettings& settings() const { return m_settings; }

    bool hasResult() const { return m_hasResult; }
    // The workbench's target is bound: no asymptote to aim (the status says why).
    bool refusesBoundTarget() const { return m_hasVehicle && !(m_workbench.target().c3() > 0.0); }
    const DepartureAim& aim() const { return m_aim; }
    // The aim shown and what it was aimed for (none before the first).
    const model::DepartureAnswer* answer() const { return m_hasResult ? &m_answer : nullptr; }
    bool isBusy() const;
    // Runs the event loop until the aim in progress has arrived (headless use, exports, tests).
    bool waitForResults(int timeoutMs = 30000) { return m_job.waitForFinished(timeoutMs); }
    QString statusText() const;
    // Per flown branch: its gravity loss, Δv and burn table (ignition, duration, RAAN and
    // inclination after each burn), then which branch costs less; rich text, core's numbers.
    QString branchesText() const;

    // Under the form; the window gives it File > Export trajectory.
    QToolButton* exportTrajectoryButton() const { return m_exportTrajectory; }
    QCustomPlot* plot() const { return m_plot; }
    // Around the target: the achieved asymptotes and the no-J2 plan's miss at a readable scale.
    QCustomPlot* zoomPlot() const { return m_zoom; }
    QList<QCustomPlot*> plots() const override { return {m_plot, m_zoom}; }
    QStringList plotNames() const override { return {QStringLiteral("departure-sky"), QStringLiteral("departure-target")}; }

signals:
    // A control changed the departure settings: the window makes it one undo step.
    void settingsEdited(const perigee::io::DepartureSettings& settings, int field);
    void resultsChanged();   // a new aim is shown

protected:
    void rebuild() override;

private:
    QWidget* buildControls();   // the asymptote and parking-plane form
    void buildPlots();          // the sky map and the zoom on the target
    void connectControls();
    void readControls();
    void writeControls();
    void launch();
    QString targetText() const;
    void onAnswer(const model::DepartureAnswer& answer);

    DepartureSettings m_settings;
    EscapeProblem m_problem;
    io::WorkbenchSettings m_workbench;
    bool m_hasVehicle = false;
    bool m_updating = false;
    bool m_hasResult = false;
    DepartureAim m_aim;
    model::DepartureAnswer m_answer;
    QString m_error;
    QString m_j2Text;

    QSlider* m_inclinationSlider = nullptr;
    QDoubleSpinBox* m_inclination = nullptr;
    QDoubleSpinBox* m_rla = nullptr;
    QDoubleSpinBox* m_dla = nullptr;
    QLabel* m_target = nullptr;
    QCheckBox* m_j2 = nullptr;
    QComboBox* m_schedule = nullptr;
    QToolButton* m_exportTrajectory = nullptr;
    QLabel* m_status = nullptr;
    QLabel* m_branches = nullptr;
    QCustomPlot* m_plot = nullptr;
    QCustomPlot* m_zoom = nullptr;
    model::BackgroundJob<model::DepartureAnswer> m_job{this};
};

} // namespace perigee::widgets
