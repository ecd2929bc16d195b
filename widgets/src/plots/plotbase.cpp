#include "perigee/widgets/plotbase.h"

#include <qcustomplot.h>

#include <QGraphicsOpacityEffect>

namespace perigee::widgets {

namespace {
constexpr double staleOpacity = 0.35;
}

PlotBase::PlotBase(QWidget* parent) : QWidget(parent) {}

PlotBase::~PlotBase() = default;

void PlotBase::setStale(bool stale)
{
    if (stale == m_stale)
        return;
    m_stale = stale;
    applyDimming();
    emit staleChanged(stale);
}

void PlotBase::setUnits(UnitSystem system)
{
    if (system == m_units)
        return;
    m_units = system;
    refresh();
}

void PlotBase::refresh()
{
    rebuild();
    queueReplot();
}

void PlotBase::queueReplot()
{
    for (QCustomPlot* plot : plots())
        plot->replot(QCustomPlot::rpQueuedReplot);
}

QList<QWidget*> PlotBase::dimTargets() const
{
    QList<QWidget*> targets;
    for (QCustomPlot* plot : plots())
        targets.append(plot);
    return targets;
}

void PlotBase::applyDimming()
{
    for (QWidget* target : dimTargets()) {
        if (m_stale) {
            auto* effect = new QGraphicsOpacityEffect(target);
            effect->setOpacity(staleOpacity);
            target->setGraphicsEffect(effect); // takes ownership, deletes any previous effect
        } else {
            target->setGraphicsEffect(nullptr);
        }
    }
}

} // namespace perigee::widgets
