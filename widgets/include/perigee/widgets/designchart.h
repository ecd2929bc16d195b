#pragma once

#include "perigee/base/problem.h"
#include "perigee/model/designsweep.h"
#include "perigee/widgets/plotbase.h"

#include <QTimer>

#include <optional>

class QCPGraph;
class QCustomPlot;
class QLabel;
class QLayout;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTabWidget;
class QTableWidget;
class QToolButton;

namespace perigee::widgets {

class DesignTimeChart;
class OrbitView;

// Loss against N: the finite-burn optimum on the integrated trajectory
// (designDeparture) for every N of a range, from one long burn up, beside Singleton/Robbins'
// loss and the primer-law integration of his schedule (where every burn is short) and the
// tangent baseline; the N whose Singleton schedule has a burn over Tb_max are shaded. The
// selected N's flight is drawn in an orbit view, its steering (pitch against time, per burn) in
// a small plot and its burns in a table. The sweep runs on a worker thread (DesignSweep): a
// change of case cancels it at once and restarts it after a short pause, and the plots show
// only points of the current case (dimmed until the first of them arrives).
class DesignChart : public PlotBase {
    Q_OBJECT
public:
    static constexpr int defaultMinBurns = 1;
    static constexpr int defaultMaxBurns = 10;

    explicit DesignChart(QWidget* parent = nullptr);
    ~DesignChart() override;

    // The workbench's problem and target energy [m^2/s^2]; caseBurns is the settings' N: the
    // range widens to hold it (up to limits::maxDesignBurns) and it is selected unless the user
    // picked another N.
    void setCase(const EscapeProblem& problem, const Target& target, int caseBurns);
    // No valid problem: nothing designed, `why` shown.
    void clearCase(const QString& why);
    // The N range asked for (before widening to the case's N), 1 .. limits::maxDesignBurns.
    void setRange(int minBurns, int maxBurns);
    int minBurns() const;
    int maxBurns() const;
    // The N range being designed (the asked range, widened to hold the case's N).
    int sweptMinBurns() const;
    int sweptMaxBurns() const;
    void selectBurns(int burns);
    int selectedBurns() const;

    model::DesignSweep* sweep() const { return m_sweep; }
    // The case's sweep is the one the sweep object holds (no change is waiting to restart it).
    bool isCurrent() const;
    // The designed point for N of the current case, if it has arrived.
    const model::DesignSweepPoint* currentPoint(int burns) const;
    // Starts any pending or cancelled sweep now, then runs the event loop until it is done.
    bool waitForSweep(int timeoutMs = 120000);
    // Resumes a cancelled sweep (the Design button).
    void resume();
    QString statusText() const;

    QCustomPlot* lossPlot() const { return m_loss; }
    QCustomPlot* steeringPlot() const { return m_steering; }
    OrbitView* orbitView() const { return m_orbit; }
    // The loss against the allowed total time, the second of the views beside the orbit.
    DesignTimeChart* timeChart() const { return m_timeChart; }
    QTabWidget* views() const { return m_views; }
    QTableWidget* burnsTable() const { return m_table; }
    QSpinBox* selectedBurnsBox() const { return m_selectBox; }
    QPushButton* cancelButton() const { return m_cancel; }
    // Beside the controls; the window gives it File > Export trajectory.
    QToolButton* exportTrajectoryButton() const { return m_exportTrajectory; }
    QCPGraph* designGraph() const { return m_designGraph; }
    QCPGraph* robbinsGraph() const { return m_robbinsGraph; }
    QCPGraph* verifyGraph() const { return m_verifyGraph; }
    QCPGraph* tangentGraph() const { return m_tangentGraph; }
    // The N shaded as the short-burn region.
    QList<int> shortBurnRegion() const { return m_region; }
    // Selects the N whose designed point is nearest `pixel` (within `tolerance` px).
    bool selectAtPixel(const QPointF& pixel, double tolerance = 14.0);

    QList<QCustomPlot*> plots() const override;
    QStringList plotNames() const override
    {
        return {QStringLiteral("design-loss"), QStringLiteral("design-steering"), QStringLiteral("design-orbit")};
    }

signals:
    void burnsSelected(int burns);
    // A point of the current case arrived, or the case changed (the banner's offer reads it).
    void designsChanged();

protected:
    void rebuild() override;
    QList<QWidget*> dimTargets() const override;

private:
    model::DesignSweepRequest wantedRequest() const;
    void schedule();
    void startSweep();
    void updateSelection();
    // designchart_panels.cpp: the controls, the plots and the table, built once.
    QLayout* buildControls();
    void buildLossPlot();
    void buildSteeringPlot();
    void connectControls();
    // rebuild's steps.
    void labelLossPlot();
    void fillLossGraphs();
    void frameLossPlot(int lo, int hi);
    void showSelected(int n, const model::DesignSweepPoint* point);   // its point, flight, steering, burns
    void fillTable(const model::DesignSweepPoint* point);
    void fillSteering(const model::DesignSweepPoint* point);

    model::DesignSweep* m_sweep;
    QTimer m_delay;
    bool m_hasCase = false;
    EscapeProblem m_problem;
    Target m_target = Target::fromC3(0.0);
    int m_caseBurns = 1;
    std::optional<int> m_picked;       // an N the user chose; else the case's N
    int m_shownTrajectory = 0;         // N whose flight the orbit view holds (0: none)
    quint64 m_shownGeneration = 0;
    QString m_why;                     // clearCase's reason
    QString m_progressText;
    bool m_updating = false;
    QList<int> m_region;

    DesignTimeChart* m_timeChart = nullptr;
    QTabWidget* m_views = nullptr;
    QSpinBox* m_minBox = nullptr;
    QSpinBox* m_maxBox = nullptr;
    QSpinBox* m_selectBox = nullptr;
    QPushButton* m_cancel = nullptr;
    QToolButton* m_exportTrajectory = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_status = nullptr;
    QCustomPlot* m_loss = nullptr;
    QCustomPlot* m_steering = nullptr;
    OrbitView* m_orbit = nullptr;
    QTableWidget* m_table = nullptr;
    QCPGraph* m_designGraph = nullptr;
    QCPGraph* m_robbinsGraph = nullptr;
    QCPGraph* m_verifyGraph = nullptr;
    QCPGraph* m_tangentGraph = nullptr;
    QCPGraph* m_selectedGraph = nullptr;
    QCPGraph* m_regionKey = nullptr;   // legend entry of the shading
};

} // namespace perigee::widgets
