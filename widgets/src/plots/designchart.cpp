#include "perigee/widgets/designchart.h"

#include "perigee/base/constants.h"
#include "perigee/base/limits.h"
#include "perigee/model/reasontext.h"
#include "perigee/widgets/designtimechart.h"
#include "perigee/widgets/orbitview.h"
#include "perigee/widgets/plotstyle.h"
#include "plots/designchart_detail.h"

#include <qcustomplot.h>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace perigee::widgets {

using designchart_detail::fixed;
using designchart_detail::regionColor;
using designchart_detail::speedText;

namespace {

QString statusWord(Status s)
{
    switch (s) {
    case Status::Ok: return QObject::tr("designed");
    case Status::Infeasible: return QObject::tr("infeasible");
    case Status::NotConverged: return QObject::tr("not converged");
    case Status::OutOfRange: return QObject::tr("out of range");
    default: return QObject::tr("no solution");
    }
}

} // namespace

DesignChart::DesignChart(QWidget* parent) : PlotBase(parent), m_sweep(new model::DesignSweep(this))
{
    setObjectName(QStringLiteral("designChart"));
    m_delay.setSingleShot(true);
    m_delay.setInterval(150);
    connect(&m_delay, &QTimer::timeout, this, &DesignChart::startSweep);

    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* splitter = new QSplitter(Qt::Horizontal);
    splitter->setObjectName(QStringLiteral("designSplitter"));
    layout->addWidget(splitter);

    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addLayout(buildControls());
    buildLossPlot();
    leftLayout->addWidget(m_loss, 1);
    // The loss against N, and against the allowed total time (a curve per N, the best N
    // within a required time).
    m_views = new QTabWidget;
    m_views->setObjectName(QStringLiteral("designViews"));
    m_views->setDocumentMode(true);
    m_views->addTab(left, tr("against N"));
    m_timeChart = new DesignTimeChart;
    m_views->addTab(m_timeChart, tr("against total time"));
    splitter->addWidget(m_views);

    m_orbit = new OrbitView;
    m_orbit->setObjectName(QStringLiteral("designOrbitView"));
    m_orbit->plot()->setObjectName(QStringLiteral("designOrbitPlot"));
    // Wide enough for the orbit view's compact legend in one row (parking orbit, burn arcs, coasts).
    m_orbit->plot()->setMinimumSize(306, 160);
    m_orbit->plot()->xAxis->ticker()->setTickCount(4);
    splitter->addWidget(m_orbit);

    auto* right = new QWidget;
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    buildSteeringPlot();
    rightLayout->addWidget(m_steering, 1);
    m_table = new QTableWidget;
    m_table->setObjectName(QStringLiteral("designBurnsTable"));
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->verticalHeader()->setVisible(false);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setMinimumSize(180, 80);
    rightLayout->addWidget(m_table, 1);
    splitter->addWidget(right);
    splitter->setStretchFactor(0, 5);
    splitter->setStretchFactor(1, 4);
    splitter->setStretchFactor(2, 4);
    splitter->setSizes({5600, 3600, 3800});
    connectControls();
    refresh();
}

DesignChart::~DesignChart() = default;

QList<QCustomPlot*> DesignChart::plots() const { return {m_loss, m_steering, m_orbit->plot()}; }

QList<QWidget*> DesignChart::dimTargets() const { return {m_loss, m_steering, m_orbit, m_table}; }

int DesignChart::minBurns() const { return m_minBox->value(); }
int DesignChart::maxBurns() const { return m_maxBox->value(); }

// The asked range widened to hold the case's N, unless that N is beyond design's cap (the
// status says so instead).
int DesignChart::sweptMinBurns() const
{
    return m_caseBurns >= 1 && m_caseBurns <= limits::maxDesignBurns ? std::min(minBurns(), m_caseBurns) : minBurns();
}

int DesignChart::sweptMaxBurns() const
{
    return m_caseBurns >= 1 && m_caseBurns <= limits::maxDesignBurns ? std::max(maxBurns(), m_caseBurns) : maxBurns();
}

int DesignChart::selectedBurns() const { return std::clamp(m_picked.value_or(m_caseBurns), sweptMinBurns(), sweptMaxBurns()); }

model::DesignSweepRequest DesignChart::wantedRequest() const
{
    model::DesignSweepRequest r;
    r.problem = m_problem;
    r.target = m_target;
    r.minBurns = sweptMinBurns();
    r.maxBurns = sweptMaxBurns();
    r.options = model::sweepOptions();
    return r;
}

bool DesignChart::isCurrent() const
{
    return m_hasCase && !m_delay.isActive() && m_sweep->hasRequest() && m_sweep->request() == wantedRequest();
}

const model::DesignSweepPoint* DesignChart::currentPoint(int burns) const { return isCurrent() ? m_sweep->point(burns) : nullptr; }

void DesignChart::setCase(const EscapeProblem& problem, const Target& target, int caseBurns)
{
    m_problem = problem;
    m_target = target;
    m_caseBurns = caseBurns;
    m_hasCase = true;
    m_why.clear();
    m_timeChart->setCase(problem, target);
    schedule();
}

void DesignChart::clearCase(const QString& why)
{
    m_hasCase = false;
    m_why = why;
    m_timeChart->clearCase(why);
    m_delay.stop();
    m_sweep->cancel();
    m_progressText.clear();
    refresh();
    emit designsChanged();
}

void DesignChart::setRange(int lo, int hi)
{
    lo = std::clamp(lo, 1, limits::maxDesignBurns);
    hi = std::clamp(hi, lo, limits::maxDesignBurns);
    m_updating = true;
    m_minBox->setValue(lo);
    m_maxBox->setValue(hi);
    m_updating = false;
    schedule();
}

void DesignChart::selectBurns(int burns)
{
    m_picked = std::clamp(burns, 1, limits::maxDesignBurns);
    refresh();
    emit burnsSelected(selectedBurns());
}

void DesignChart::schedule()
{
    if (!m_hasCase)
        return;
    if (m_sweep->isLive() && m_sweep->request() == wantedRequest()) {
        m_delay.stop();
        refresh();
        return;
    }
    // The shown points belong to another case: stop designing them now, dim them, and start
    // this case's sweep once the edits pause (a dragged slider does not queue one per pixel).
    m_sweep->cancel();
    m_delay.start();
    refresh();
    emit designsChanged();
}

void DesignChart::startSweep()
{
    if (!m_hasCase)
        return;
    m_sweep->start(wantedRequest());
    refresh();
    emit designsChanged();
}

void DesignChart::resume()
{
    if (!m_hasCase)
        return;
    m_delay.stop();
    startSweep();
}

bool DesignChart::waitForSweep(int timeoutMs)
{
    if (!m_hasCase)
        return true;
    if (!isCurrent() || !m_sweep->isLive())
        resume();
    return m_sweep->waitForFinished(timeoutMs);
}

bool DesignChart::selectAtPixel(const QPointF& pixel, double tolerance)
{
    double best = tolerance;
    int bestN = 0;
    for (auto it = m_designGraph->data()->constBegin(); it != m_designGraph->data()->constEnd(); ++it) {
        const QPointF p(m_loss->xAxis->coordToPixel(it->key), m_loss->yAxis->coordToPixel(it->value));
        const double d = std::hypot(p.x() - pixel.x(), p.y() - pixel.y());
        if (d < best) {
            best = d;
            bestN = static_cast<int>(std::lround(it->key));
        }
    }
    // A click anywhere in a burn's column (no point nearby) still picks that N.
    if (bestN == 0 && m_loss->axisRect()->rect().contains(pixel.toPoint())) {
        const int n = static_cast<int>(std::lround(m_loss->xAxis->pixelToCoord(pixel.x())));
        if (m_sweep->point(n) && std::abs(m_loss->xAxis->coordToPixel(n) - pixel.x()) < tolerance)
            bestN = n;
    }
    if (bestN == 0)
        return false;
    selectBurns(bestN);
    return true;
}

QString DesignChart::statusText() const
{
    const UnitSystem u = m_units;
    if (!m_hasCase)
        return m_why.isEmpty() ? tr("Waiting for a valid problem to design.") : m_why;
    QStringList lines;
    if (m_caseBurns > limits::maxDesignBurns)
        lines << tr("The workbench's N = %1 is beyond design's N = 1 to %2.").arg(m_caseBurns).arg(limits::maxDesignBurns);
    if (!isCurrent())
        lines << tr("The case changed: designing it shortly (the dimmed points are the previous case's).");
    else if (!m_progressText.isEmpty())
        lines << m_progressText + QStringLiteral("\u2026");
    const int n = selectedBurns();
    if (const model::DesignSweepPoint* p = isCurrent() ? m_sweep->point(n) : nullptr) {
        const DesignResult& d = p->design;
        if (!p->error.empty()) {
            lines << tr("N = %1: %2").arg(n).arg(model::reasonText(p->error, u));
        } else if (d.ok() || !d.burns.empty()) {
            QString text = tr("N = %1 %2: gravity loss %3, propellant %4 %, total time %5 h")
                               .arg(n)
                               .arg(statusWord(d.status), speedText(d.gravityLoss, u), fixed(100.0 * d.propellantFraction, 2),
                                    fixed(d.totalTime / 3600.0, 2));
            QStringList compare;
            if (d.robbinsLoss)
                compare << tr("Robbins %1").arg(speedText(*d.robbinsLoss, u));
            if (d.verifyLoss)
                compare << tr("primer law %1").arg(speedText(*d.verifyLoss, u));
            if (d.tangentLoss)
                compare << tr("tangent %1").arg(speedText(*d.tangentLoss, u));
            if (!compare.isEmpty())
                text += QStringLiteral(" (") + compare.join(QStringLiteral(", ")) + QLatin1Char(')');
            lines << text + QLatin1Char('.');
            if (!d.ok())
                lines << model::reasonText(d.reason, u);
        } else {
            lines << tr("N = %1 %2: %3").arg(n).arg(statusWord(d.status), model::reasonText(d.reason, u));
        }
    } else if (isCurrent()) {
        lines << tr("N = %1: not designed yet.").arg(n);
    }
    return lines.join(QLatin1Char('\n'));
}

void DesignChart::rebuild()
{
    m_orbit->setUnits(m_units);
    m_timeChart->setUnits(m_units);
    labelLossPlot();
    fillLossGraphs();
    const int lo = m_hasCase ? sweptMinBurns() : minBurns();
    const int hi = m_hasCase ? sweptMaxBurns() : maxBurns();
    frameLossPlot(lo, hi);

    const int n = selectedBurns();
    m_updating = true;
    m_selectBox->setRange(lo, hi);
    m_selectBox->setValue(n);
    m_updating = false;
    const model::DesignSweepPoint* point = m_hasCase && isCurrent() ? m_sweep->point(n) : nullptr;
    if (!point && m_hasCase)
        point = m_sweep->point(n); // the dimmed previous case's, while the new one waits
    showSelected(n, point);

    m_cancel->setText(m_sweep->isRunning() || m_delay.isActive() ? tr("Cancel") : tr("Design"));
    const bool complete = isCurrent() && static_cast<int>(m_sweep->points().size()) == hi - lo + 1;
    m_cancel->setEnabled(m_hasCase && (m_sweep->isRunning() || m_delay.isActive() || !complete));
    m_status->setText(statusText());
    setStale(m_hasCase && !isCurrent() && !m_sweep->points().empty());
}

void DesignChart::labelLossPlot()
{
    const UnitSystem u = m_units;
    const QString speedUnit = QString::fromLatin1(unitName(u, Quantity::Speed));
    m_loss->yAxis->setLabel(plotstyle::axisLabel(tr("gravity loss \u0394V*"), u, Quantity::Speed));
    const double tbMax = m_hasCase ? m_problem.maxBurnTime() : 0.0;
    m_loss->setToolTip(tr("<p>Gravity loss c ln(m0/mf) \u2212 \u0394V_I in %1 against the number of burns N. Click a point to show "
                          "its flight, steering and burns.</p>"
                          "<p><b>designed optimum</b>: the least-propellant N-burn departure of the integrated trajectory "
                          "(a cubic pitch per burn, NLopt SLSQP; docs/design.md)<br>"
                          "<b>Singleton / Robbins</b>: Robbins' loss (3.1-2) of Singleton's time-open schedule, where every burn "
                          "is short<br><b>Singleton, primer law</b>: that schedule integrated with primer steering (verify)<br>"
                          "<b>tangent baseline</b>: tangent steering, burns 1..N\u22121 of T/N each, centroids at perigee<br>"
                          "<b>shaded</b>: N whose Singleton schedule has a burn over Tb_max = %2 s, where Robbins' model fails</p>")
                           .arg(speedUnit, fixed(tbMax, 1)));
    m_designGraph->setName(tr("designed (%1)").arg(speedUnit));
    m_robbinsGraph->setName(tr("Singleton / Robbins"));
    m_verifyGraph->setName(tr("Singleton, primer law"));
    m_tangentGraph->setName(tr("tangent baseline"));
    m_regionKey->setName(tr("shaded: Tb > Tb_max = %1 s").arg(fixed(tbMax, 0)));
}

void DesignChart::fillLossGraphs()
{
    const double speed = unitFactor(m_units, Quantity::Speed);
    QVector<double> dn, dl, rn, rl, vn, vl, tn, tl;
    m_region.clear();
    m_loss->clearItems();
    const bool showPoints = m_hasCase;
    if (showPoints) {
        for (const auto& [n, p] : m_sweep->points()) {
            const DesignResult& d = p.design;
            if (p.error.empty() && d.ok()) {
                dn << n;
                dl << d.gravityLoss / speed;
            }
            if (d.robbinsLoss) {
                rn << n;
                rl << *d.robbinsLoss / speed;
            }
            if (d.verifyLoss) {
                vn << n;
                vl << *d.verifyLoss / speed;
            }
            if (d.tangentLoss) {
                tn << n;
                tl << *d.tangentLoss / speed;
            }
            if (p.shortBurnBroken()) {
                m_region << n;
                auto* rect = new QCPItemRect(m_loss);
                rect->setLayer(QStringLiteral("grid"));
                rect->setPen(Qt::NoPen);
                rect->setBrush(regionColor);
                rect->topLeft->setTypeX(QCPItemPosition::ptPlotCoords);
                rect->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
                rect->bottomRight->setTypeX(QCPItemPosition::ptPlotCoords);
                rect->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
                rect->topLeft->setCoords(n - 0.5, 0.0);
                rect->bottomRight->setCoords(n + 0.5, 1.0);
                rect->setClipToAxisRect(true);
            }
        }
    }
    m_designGraph->setData(dn, dl, true);
    m_robbinsGraph->setData(rn, rl, true);
    m_verifyGraph->setData(vn, vl, true);
    m_tangentGraph->setData(tn, tl, true);
    // The shading's legend entry only when some N is shaded.
    if (m_region.isEmpty())
        m_regionKey->removeFromLegend();
    else if (!m_loss->legend->hasItemWithPlottable(m_regionKey))
        m_regionKey->addToLegend();
    for (QCPGraph* g : {m_robbinsGraph, m_verifyGraph, m_tangentGraph}) {
        if (g->data()->isEmpty())
            g->removeFromLegend();
        else if (!m_loss->legend->hasItemWithPlottable(g))
            g->addToLegend();
    }
    if (m_regionKey->visible() && !m_region.isEmpty()) {
        // keep the legend order: shading last
        m_regionKey->removeFromLegend();
        m_regionKey->addToLegend();
    }
}

void DesignChart::frameLossPlot(int lo, int hi)
{
    m_loss->xAxis->setRange(lo - 0.6, hi + 0.6);
    double yMin = HUGE_VAL, yMax = -HUGE_VAL;
    for (QCPGraph* g : {m_designGraph, m_robbinsGraph, m_verifyGraph, m_tangentGraph})
        for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
            if (it->value > 0.0 && std::isfinite(it->value)) {
                yMin = std::min(yMin, it->value);
                yMax = std::max(yMax, it->value);
            }
    if (yMin <= yMax)
        m_loss->yAxis->setRange(yMin / 1.6, yMax * 1.6);
    else
        m_loss->yAxis->setRange(1.0, 1000.0);
}

void DesignChart::showSelected(int n, const model::DesignSweepPoint* point)
{
    const UnitSystem u = m_units;
    const double speed = unitFactor(u, Quantity::Speed);
    QVector<double> sx, sy;
    if (point && point->design.ok()) {
        sx << n;
        sy << point->design.gravityLoss / speed;
        m_selectedGraph->setName(tr("N = %1: %2").arg(n).arg(speedText(point->design.gravityLoss, u)));
        m_selectedGraph->addToLegend();
    } else {
        m_selectedGraph->removeFromLegend();
    }
    m_selectedGraph->setData(sx, sy, true);

    // The selected N's flight, steering and burns.
    const quint64 generation = m_sweep->generation();
    if (point && !point->trajectory.empty()) {
        if (m_shownTrajectory != n || m_shownGeneration != generation) {
            m_orbit->setFlight(m_sweep->request().problem, point->trajectory, u);
            m_shownTrajectory = n;
            m_shownGeneration = generation;
        }
    } else if (m_shownTrajectory != 0 && (!point || m_shownGeneration != generation || m_shownTrajectory != n)) {
        m_orbit->clear();
        m_shownTrajectory = 0;
    }
    fillSteering(point);
    fillTable(point);
}

} // namespace perigee::widgets
