#pragma once

#include "perigee/base/problem.h"
#include "perigee/model/designtradeoff.h"
#include "perigee/widgets/plotbase.h"

#include <QTimer>

#include <tuple>
#include <vector>

class QCPItemStraightLine;
class QCPItemText;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace perigee::widgets {

// The loss against the allowed total time of the finite-burn design, one curve per N (core's
// designTimeSweep through model::DesignTradeoff), with the required time as a vertical line
// and the best N within it (designBestWithin, what `perigee-cli design --best` answers)
// named, one click from being used. Computed in the background: progress, Cancel, and a new
// computation when the case or a control changes.
class DesignTimeChart : public PlotBase {
    Q_OBJECT
public:
    explicit DesignTimeChart(QWidget* parent = nullptr);
    ~DesignTimeChart() override;

    void setCase(const EscapeProblem& problem, const Target& target);
    void clearCase(const QString& why);
    model::DesignTradeoff* tradeoff() const { return m_tradeoff; }
    // The shown result belongs to the current case and controls.
    bool isCurrent() const;
    bool waitForTradeoff(int timeoutMs = 120000);
    // The best N within the required time of the current result; 0: none.
    int bestBurns() const;

    QCustomPlot* plot() const { return m_plot; }
    QPushButton* useButton() const { return m_use; }
    QPushButton* cancelButton() const { return m_cancel; }
    QDoubleSpinBox* requiredTimeBox() const { return m_required; }
    QLabel* statusLabel() const { return m_status; }
    QList<QCustomPlot*> plots() const override { return {m_plot}; }
    QStringList plotNames() const override { return {QStringLiteral("design-time")}; }

signals:
    // "Use N = k": the best N within the required time.
    void useBurns(int burns);

protected:
    void rebuild() override;
    void showEvent(QShowEvent* event) override;

private:
    model::DesignTradeoffRequest wantedRequest() const;
    void schedule();
    void buildControls(class QVBoxLayout* column);
    void buildPlot();
    void fillCurves(const model::DesignTradeoffResult& result, const model::DesignTradeoffRequest& request);
    void labelCurves(std::vector<std::tuple<int, double, double>> ends);
    void markBest(const model::DesignTradeoffResult& result, const model::DesignTradeoffRequest& request);
    QString statusText() const;

    model::DesignTradeoff* m_tradeoff;
    QTimer m_delay;
    bool m_hasCase = false;
    EscapeProblem m_problem;
    Target m_target = Target::fromC3(0.0);
    QString m_why;
    QString m_progressText;

    QSpinBox* m_minBox = nullptr;
    QSpinBox* m_maxBox = nullptr;
    QDoubleSpinBox* m_sweepTo = nullptr;
    QDoubleSpinBox* m_required = nullptr;
    QPushButton* m_use = nullptr;
    QPushButton* m_cancel = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_status = nullptr;
    QCustomPlot* m_plot = nullptr;
    QCPItemStraightLine* m_requiredLine = nullptr;
    QCPItemText* m_requiredLabel = nullptr;
};

} // namespace perigee::widgets
