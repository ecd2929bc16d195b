#pragma once

#include "perigee/io/report.h"
#include "perigee/io/which_n_report.h"
#include "perigee/model/workbenchmodel.h"
#include "perigee/widgets/figureexport.h"
#include "perigee/widgets/resultspresenter.h"

#include <QMainWindow>

class QAction;
class QDateTime;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QSplitter;
class QTabWidget;
class QToolButton;
class QUndoStack;
class QCustomPlot;

class QKeyEvent;

namespace perigee::model {
class DesignWithin;
}

namespace perigee::widgets {

class ParameterPanel;
class PlotBase;
class ScheduleChart;
class OrbitView;
class TradeoffChart;
class FamiliesChart;
class VerificationChart;
class CoppsPanel;
class DesignChart;
class DeparturePanel;
class ScheduleTable;
class WhichNPanel;

// The workbench: parameter dock, the plots, the schedule table, the status line, files,
// sessions and undo. Every edit goes through the undo stack into the model; the model's one
// change signal drives one redraw of every view.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    struct Options {
        bool useSettings = true;      // restore/store layout, last session, recent files (QSettings)
        bool confirmDiscard = true;   // ask before discarding unsaved changes
        // Errors and notes in a message box; off: in the status bar and the log only, so that
        // nothing waits for a click (the headless commands, tests).
        bool messageBoxes = true;
    };

    explicit MainWindow(QWidget* parent = nullptr);
    MainWindow(const Options& options, QWidget* parent = nullptr);
    ~MainWindow() override;

    model::WorkbenchModel* model() const { return m_model; }
    ParameterPanel* parameterPanel() const { return m_panel; }
    QUndoStack* undoStack() const { return m_undo; }
    QLabel* headlineLabel() const { return m_headline; }
    QLabel* problemLabel() const { return m_problem; }
    ScheduleTable* scheduleTable() const { return m_table; }
    // Required-T_s mode: switches N to the least-loss N that meets T_s (hidden otherwise).
    QToolButton* bestBurnsButton() const { return m_bestButton; }
    // The action behind it; false when there is no better N to switch to.
    bool switchToBestBurns();

    ScheduleChart* scheduleChart() const { return m_scheduleChart; }
    OrbitView* orbitView() const { return m_orbitView; }
    TradeoffChart* tradeoffChart() const { return m_tradeoffChart; }
    FamiliesChart* familiesChart() const { return m_familiesChart; }
    VerificationChart* verificationChart() const { return m_verificationChart; }
    CoppsPanel* coppsPanel() const { return m_coppsPanel; }
    DesignChart* designChart() const { return m_designChart; }
    DeparturePanel* departurePanel() const { return m_departurePanel; }
    // The Which N tab: one row per N of the Loss against N range (mainwindow_whichn.cpp).
    WhichNPanel* whichNPanel() const { return m_whichN; }
    // Its table for the current case: the sweep's points once they belong to it.
    io::WhichNTable whichNTable() const;
    // The table as CSV (which-n.csv); empty on success, else the message shown.
    QString exportWhichN(const QString& path) const;
    // In the banner of a schedule that breaks the short-burn limit: opens the finite-burn
    // design of that N (hidden otherwise).
    QPushButton* designOfferButton() const { return m_designOffer; }
    // The design the offer names in required-T_s mode.
    model::DesignWithin* designWithin() const { return m_designWithin; }
    // Shows the loss-against-N tab with N selected.
    void openDesign(int burns);
    QList<PlotBase*> plotWidgets() const;
    // Every exportable figure with its file-name stem (every plot of every tab and view).
    QList<QPair<QString, QCustomPlot*>> figures() const;

    // Applies settings as one undoable step.
    void applySettings(const io::WorkbenchSettings& settings, int field, const QString& text);

    // Files. Each returns an empty string on success, otherwise the message shown to the user.
    QString openSession(const QString& path);
    // A preset session (e.g. :/perigee/presets/lunar-transfer.perigee): opened like a session
    // but untitled, so that Save asks for a file; the title names the preset.
    QString openPreset(const QString& path, const QString& name);
    QString saveSession(const QString& path);
    QString exportSchedule(const QString& path, io::ReportFormat format) const;
    QString exportFigureTo(const QString& stem, const QString& path, FigureFormat format,
                           const FigureExportOptions& options = {}) const;
    // Every figure as PNG and PDF (figureSize px; PDF in points), the schedule as CSV and
    // JSON, into dir.
    QString exportAll(const QString& dir, const QSize& figureSize = QSize(1200, 800));
    // The flown trajectory as a CCSDS OEM, as perigee-cli design --oem / depart --oem write it:
    // the Departure tab's cheapest solution while that tab is shown, else the design of the N
    // selected in Loss against N.
    enum class Trajectory { Design, Departure };
    Trajectory trajectoryShown() const;
    QString trajectoryExportProblem(Trajectory which) const;   // empty when it can be exported
    QString exportTrajectory(const QString& path, Trajectory which, const QDateTime& epoch) const;
    // File > Export trajectory (CCSDS OEM): disabled, its tool tip saying why, with nothing to export.
    QAction* exportTrajectoryAction() const { return m_trajectoryAction; }
    QByteArray scheduleTsv() const;
    // The data a figure plots, as the CLI's CSV for the same data (schedule, tradeoff, verify,
    // trajectory, Copps meter); empty when the figure has no data now or no CSV form.
    QByteArray figureData(const QString& stem) const;
    void copySchedule();

    QString currentFile() const { return m_currentFile; }
    QStringList recentFiles() const { return m_recent; }
    bool isModified() const;
    // Asks (when confirmDiscard) whether unsaved changes may go; true when they may.
    bool maybeDiscard();

protected:
    void closeEvent(QCloseEvent* event) override;
    // The window's shortcuts (undo, units, export, tabs ...) work with a text field focused:
    // Ctrl+Z in a parameter's field undoes the workbench, Ctrl+U switches units, not the
    // field's own editing. Copy, cut, paste and select-all stay the field's.
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    bool isWindowShortcut(const QKeyEvent& key) const;
    // mainwindow.cpp: the dock, the views, the banner and the status bar.
    void buildUi();
    void buildParameterDock();
    void buildTabs();
    void buildBanner(QWidget* views);
    void buildStatusBar();
    // mainwindow_menus.cpp: menus, actions, tool bar.
    void buildActions();
    void addPresetsMenu(QMenu* file);
    QAction* addExportActions(QMenu* file);   // returns the "Export figure" action
    void buildViewMenu();
    void buildHelpMenu();
    void onSettingsChanged();
    void onResultsChanged();
    void onBackgroundResults();
    void showPlan(const ViewPlan& plan);   // every plot as the presenter decided
    void onBusy(bool busy);
    void updateDesignOffer();
    QString designWithinOffer(const model::WorkbenchResults& r);
    void updateTable();
    void updateTitle();
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    void restoreFromSettings();
    // Stores the window layout and, as the session to restore, the last saved (or opened)
    // state when the user discarded changes, else the current one.
    void storeToSettings() const;
    void setCleanState();     // the current settings and file are what "not modified" means
    void newSession();
    void openDialog();
    bool saveDialog(bool saveAs);
    void exportFigureDialog();
    void exportScheduleDialog(io::ReportFormat format);
    // mainwindow_trajectory.cpp
    void addTrajectoryAction(QMenu* file);
    void exportTrajectoryDialog();
    void updateTrajectoryAction();
    void showMessage(const QString& text, bool error);
    // mainwindow_whichn.cpp
    void buildWhichNTab();
    void updateWhichN();
    void exportWhichNDialog();

    Options m_options;
    model::WorkbenchModel* m_model;
    QUndoStack* m_undo;
    ParameterPanel* m_panel = nullptr;
    ScheduleChart* m_scheduleChart = nullptr;
    OrbitView* m_orbitView = nullptr;
    TradeoffChart* m_tradeoffChart = nullptr;
    FamiliesChart* m_familiesChart = nullptr;
    VerificationChart* m_verificationChart = nullptr;
    CoppsPanel* m_coppsPanel = nullptr;
    DesignChart* m_designChart = nullptr;
    DeparturePanel* m_departurePanel = nullptr;
    WhichNPanel* m_whichN = nullptr;
    bool m_whichNDirty = false;   // the case changed while the Which N tab was hidden
    QPushButton* m_designOffer = nullptr;
    model::DesignWithin* m_designWithin = nullptr;
    QTabWidget* m_tabs = nullptr;
    ScheduleTable* m_table = nullptr;
    QLabel* m_headline = nullptr;
    QLabel* m_problem = nullptr;
    QProgressBar* m_progress = nullptr;
    QToolButton* m_bestButton = nullptr;
    QMenu* m_recentMenu = nullptr;
    QAction* m_trajectoryAction = nullptr;
    QString m_currentFile;
    QString m_presetName;   // the preset the untitled session started from, if any
    QStringList m_recent;
    io::WorkbenchSettings m_cleanSettings;   // the settings when the undo stack was last clean
    bool m_discarded = false;            // the user chose Discard on the way out
    UnitSystem m_shownUnits = UnitSystem::Thesis;
    ResultsPresenter m_presenter;
    bool m_tableDirty = false;
    bool m_forceTable = false;
};

} // namespace perigee::widgets
