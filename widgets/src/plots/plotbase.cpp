#include "perigee/widgets/plotbase.h"

#include <qcustomplot.h>

#include <QEvent>
#include <QGraphicsOpacityEffect>

namespace perigee::widgets {

namespace {
constexpr double staleOpacity = 0.35;
constexpr const char* replotWhenShown = "perigeeReplotWhenShown";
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
    // A plot in a window on screen but itself hidden (another tab) is replotted when it is
    // shown: a slider change then paints only what the user can see. Exports render through
    // QCustomPlot::draw and do not depend on the last replot.
    for (QCustomPlot* plot : plots()) {
        if (!plot->isVisible() && plot->window()->isVisible()) {
            if (!plot->property(replotWhenShown).toBool()) {
                plot->setProperty(replotWhenShown, true);
                plot->installEventFilter(this);
            }
            continue;
        }
        plot->replot(QCustomPlot::rpQueuedReplot);
    }
}

bool PlotBase::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::Show) {
        auto* plot = qobject_cast<QCustomPlot*>(watched);
        if (plot && plot->property(replotWhenShown).toBool()) {
            plot->setProperty(replotWhenShown, false);
            plot->replot(QCustomPlot::rpQueuedReplot);
        }
    }
    return QWidget::eventFilter(watched, event);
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
