#pragma once

#include "perigee/base/units.h"

#include <QList>
#include <QString>
#include <QWidget>

class QCustomPlot;

namespace perigee::widgets {

// Base of every plot widget: a pure view of core data. Subclasses keep the last data they were
// given (SI) and redraw it in the current unit system; every set* call queues one replot.
class PlotBase : public QWidget {
    Q_OBJECT
public:
    explicit PlotBase(QWidget* parent = nullptr);
    ~PlotBase() override;

    // Dims the plot (opacity 0.35) to say that it shows the last valid inputs, not the current
    // (infeasible) ones. The data stays visible.
    void setStale(bool stale);
    bool isStale() const { return m_stale; }

    UnitSystem units() const { return m_units; }
    // Redraws the stored data with every label and axis in `system`.
    void setUnits(UnitSystem system);

    // The QCustomPlots this widget shows, for export and tests, with a short file-name stem each
    // (e.g. "schedule", "families-vinf").
    virtual QList<QCustomPlot*> plots() const = 0;
    virtual QStringList plotNames() const = 0;

signals:
    void staleChanged(bool stale);

protected:
    // Rebuilds every plottable from the stored data in m_units; must not replot.
    virtual void rebuild() = 0;
    // Rebuild, then one queued replot of every plot.
    void refresh();
    void queueReplot();
    // Widgets dimmed by setStale (default: plots()).
    virtual QList<QWidget*> dimTargets() const;
    // Replots a plot whose replot was held back while it was hidden.
    bool eventFilter(QObject* watched, QEvent* event) override;

    UnitSystem m_units = UnitSystem::SI;

private:
    void applyDimming();
    bool m_stale = false;
};

} // namespace perigee::widgets
