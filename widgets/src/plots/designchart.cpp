#include "perigee/widgets/designchart.h"

#include "perigee/base/constants.h"
#include "perigee/base/limits.h"
#include "perigee/model/reasontext.h"
#include "perigee/widgets/orbitview.h"
#include "perigee/widgets/plotstyle.h"

#include <qcustomplot.h>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace perigee::widgets {

namespace {

constexpr double kDegree = constants::pi / 180.0;
const QColor regionColor(214, 39, 40, 38);

QString speedText(double si, UnitSystem u, int decimals = 2) { return plotstyle::quantity(si, u, Quantity::Speed, decimals); }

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

QCPGraph* makeGraph(QCustomPlot* plot, const QString& name, const QPen& pen, QCPScatterStyle::ScatterShape shape, double size)
{
    QCPGraph* g = plot->addGraph();
    g->setName(name);
    g->setPen(pen);
    g->setScatterStyle(QCPScatterStyle(shape, pen.color(), shape == QCPScatterStyle::ssCross ? pen.color() : Qt::white, size));
    return g;
}

QTableWidgetItem* cellItem(const QString& text)
{
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

QString fixed(double value, int decimals) { return std::isfinite(value) ? QString::number(value, 'f', decimals) : QStringLiteral("-"); }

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
    auto* controls = new QHBoxLayout;
    m_minBox = new QSpinBox;
    m_minBox->setObjectName(QStringLiteral("designMinBurns"));
    m_maxBox = new QSpinBox;
    m_maxBox->setObjectName(QStringLiteral("designMaxBurns"));
    for (QSpinBox* box : {m_minBox, m_maxBox}) {
        box->setRange(1, limits::maxDesignBurns);
        box->setKeyboardTracking(false);
    }
    m_minBox->setValue(defaultMinBurns);
    m_maxBox->setValue(defaultMaxBurns);
    m_minBox->setToolTip(tr("Least N designed (1 to %1); the range widens to hold the workbench's N").arg(limits::maxDesignBurns));
    m_maxBox->setToolTip(tr("Most N designed (1 to %1, design's cap; see docs/design.md)").arg(limits::maxDesignBurns));
    m_selectBox = new QSpinBox;
    m_selectBox->setObjectName(QStringLiteral("designSelectedBurns"));
    m_selectBox->setRange(1, limits::maxDesignBurns);
    m_selectBox->setToolTip(tr("The N whose flight, steering and burns are shown (or click a point)"));
    m_cancel = new QPushButton(tr("Cancel"));
    m_cancel->setObjectName(QStringLiteral("designCancel"));
    m_cancel->setToolTip(tr("Stop designing (the points so far stay); press again to resume"));
    auto* progress = new QProgressBar;
    progress->setObjectName(QStringLiteral("designProgress"));
    progress->setTextVisible(true);
    progress->setMaximumWidth(200);
    progress->setMinimumWidth(80);
    progress->setVisible(false);
    controls->addWidget(new QLabel(tr("N")));
    controls->addWidget(m_minBox);
    controls->addWidget(new QLabel(tr("to")));
    controls->addWidget(m_maxBox);
    controls->addSpacing(6);
    controls->addWidget(new QLabel(tr("show")));
    controls->addWidget(m_selectBox);
    controls->addWidget(m_cancel);
    controls->addStretch(1);
    leftLayout->addLayout(controls);
    m_status = new QLabel;
    m_status->setObjectName(QStringLiteral("designStatus"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_status->setMinimumWidth(120);
    auto* statusRow = new QHBoxLayout;
    statusRow->addWidget(m_status, 1);
    statusRow->addWidget(progress, 0, Qt::AlignTop);
    leftLayout->addLayout(statusRow);

    m_loss = new QCustomPlot;
    m_loss->setObjectName(QStringLiteral("designLossPlot"));
    m_loss->setMinimumSize(280, 160);
    plotstyle::applyBaseStyle(m_loss);
    m_loss->yAxis->setScaleType(QCPAxis::stLogarithmic);
    m_loss->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    m_loss->yAxis->setNumberFormat(QStringLiteral("gb"));
    auto ticker = QSharedPointer<QCPAxisTickerFixed>(new QCPAxisTickerFixed);
    ticker->setTickStep(1.0);
    ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
    m_loss->xAxis->setTicker(ticker);
    m_loss->xAxis->setLabel(tr("number of burns N"));
    m_loss->legend->setVisible(true);
    QFont legendFont = plotstyle::baseFont();
    legendFont.setPointSizeF(7.5);
    m_loss->legend->setFont(legendFont);
    m_loss->legend->setIconSize(18, 9);
    m_loss->legend->setRowSpacing(0);
    plotstyle::placeLegendOutside(m_loss, Qt::BottomEdge);
    m_loss->legend->setFillOrder(QCPLegend::foColumnsFirst);
    m_loss->legend->setWrap(2);
    m_regionKey = m_loss->addGraph();
    m_regionKey->setPen(QPen(regionColor.darker(160), 1.0));
    m_regionKey->setBrush(QColor(regionColor.red(), regionColor.green(), regionColor.blue(), 90));
    m_designGraph = makeGraph(m_loss, QString(), QPen(plotstyle::seriesColor(0), 2.2), QCPScatterStyle::ssCircle, 8);
    m_robbinsGraph = makeGraph(m_loss, QString(), QPen(plotstyle::seriesColor(1), 1.4, Qt::DashLine), QCPScatterStyle::ssSquare, 7);
    m_verifyGraph = makeGraph(m_loss, QString(), QPen(plotstyle::seriesColor(2), 1.4, Qt::DotLine), QCPScatterStyle::ssTriangle, 8);
    m_tangentGraph = makeGraph(m_loss, QString(), QPen(QColor(110, 110, 110), 1.4, Qt::DashDotLine), QCPScatterStyle::ssCross, 8);
    m_selectedGraph = m_loss->addGraph();
    m_selectedGraph->setLineStyle(QCPGraph::lsNone);
    m_selectedGraph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(20, 20, 20), 2.0), Qt::NoBrush, 17));
    m_selectedGraph->setPen(QPen(QColor(20, 20, 20), 2.0));
    leftLayout->addWidget(m_loss, 1);
    splitter->addWidget(left);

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
    m_steering = new QCustomPlot;
    m_steering->setObjectName(QStringLiteral("designSteeringPlot"));
    m_steering->setMinimumSize(180, 110);
    plotstyle::applyBaseStyle(m_steering);
    m_steering->xAxis->setLabel(tr("time since ignition (s)"));
    m_steering->xAxis->ticker()->setTickCount(4);
    m_steering->yAxis->ticker()->setTickCount(4);
    m_steering->yAxis->setLabel(tr("pitch (deg)"));
    m_steering->setToolTip(tr("Pitch of the thrust above the local horizontal (deg, positive outward) against the time since each burn's ignition (s): the designed cubic per burn"));
    m_steering->legend->setVisible(true);
    QFont small = plotstyle::baseFont();
    small.setPointSizeF(7.5);
    m_steering->legend->setFont(small);
    m_steering->legend->setIconSize(16, 8);
    m_steering->legend->setRowSpacing(0);
    plotstyle::placeLegendOutside(m_steering, Qt::BottomEdge);
    m_steering->legend->setFillOrder(QCPLegend::foColumnsFirst);
    m_steering->legend->setWrap(3);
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

    auto rangeEdited = [this] {
        if (m_updating)
            return;
        setRange(m_minBox->value(), m_maxBox->value());
    };
    connect(m_minBox, &QSpinBox::valueChanged, this, rangeEdited);
    connect(m_maxBox, &QSpinBox::valueChanged, this, rangeEdited);
    connect(m_selectBox, &QSpinBox::valueChanged, this, [this](int n) {
        if (!m_updating)
            selectBurns(n);
    });
    connect(m_cancel, &QPushButton::clicked, this, [this] {
        if (m_sweep->isRunning() || m_delay.isActive()) {
            m_delay.stop();
            m_sweep->cancel();
            m_progressText = tr("cancelled: press Design to finish the sweep");
        } else {
            resume();
        }
        refresh();
    });
    connect(m_loss, &QCustomPlot::mousePress, this, [this](QMouseEvent* event) { selectAtPixel(event->position()); });
    connect(m_sweep, &model::DesignSweep::pointReady, this, [this] {
        refresh();
        emit designsChanged();
    });
    connect(m_sweep, &model::DesignSweep::progress, this, [this, progress](int done, int total, const QString& what) {
        m_progressText = what;
        progress->setRange(0, total);
        progress->setValue(done);
        progress->setFormat(tr("N %1 of %2").arg(std::min(done + 1, total)).arg(total));
        progress->setToolTip(what);
        m_status->setText(statusText());
    });
    connect(m_sweep, &model::DesignSweep::started, progress, [progress] { progress->setVisible(true); });
    connect(m_sweep, &model::DesignSweep::finished, this, [this, progress] {
        progress->setVisible(false);
        m_progressText.clear();
        refresh();
        emit designsChanged();
    });
    connect(m_sweep, &model::DesignSweep::cancelled, progress, [progress] { progress->setVisible(false); });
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
    r.c3 = m_c3;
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

void DesignChart::setCase(const EscapeProblem& problem, double c3, int caseBurns)
{
    m_problem = problem;
    m_c3 = c3;
    m_caseBurns = caseBurns;
    m_hasCase = true;
    m_why.clear();
    schedule();
}

void DesignChart::clearCase(const QString& why)
{
    m_hasCase = false;
    m_why = why;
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
        if (!p->error.isEmpty()) {
            lines << tr("N = %1: %2").arg(n).arg(p->error);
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
    const UnitSystem u = m_units;
    m_orbit->setUnits(u);
    const double speed = unitFactor(u, Quantity::Speed);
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
    QVector<double> dn, dl, rn, rl, vn, vl, tn, tl;
    m_region.clear();
    m_loss->clearItems();
    const bool showPoints = m_hasCase;
    if (showPoints) {
        for (const auto& [n, p] : m_sweep->points()) {
            const DesignResult& d = p.design;
            if (p.error.isEmpty() && d.ok()) {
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

    const int lo = m_hasCase ? sweptMinBurns() : minBurns();
    const int hi = m_hasCase ? sweptMaxBurns() : maxBurns();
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

    const int n = selectedBurns();
    m_updating = true;
    m_selectBox->setRange(lo, hi);
    m_selectBox->setValue(n);
    m_updating = false;
    const model::DesignSweepPoint* point = m_hasCase && isCurrent() ? m_sweep->point(n) : nullptr;
    if (!point && m_hasCase)
        point = m_sweep->point(n); // the dimmed previous case's, while the new one waits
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

    m_cancel->setText(m_sweep->isRunning() || m_delay.isActive() ? tr("Cancel") : tr("Design"));
    const bool complete = isCurrent() && static_cast<int>(m_sweep->points().size()) == hi - lo + 1;
    m_cancel->setEnabled(m_hasCase && (m_sweep->isRunning() || m_delay.isActive() || !complete));
    m_status->setText(statusText());
    setStale(m_hasCase && !isCurrent() && !m_sweep->points().empty());
}

void DesignChart::fillSteering(const model::DesignSweepPoint* point)
{
    m_steering->clearGraphs();
    if (!point || point->design.burns.empty()) {
        m_steering->legend->setVisible(false);
        m_steering->xAxis->setRange(0.0, 1.0);
        m_steering->yAxis->setRange(-10.0, 10.0);
        return;
    }
    double tMax = 0.0, pMin = HUGE_VAL, pMax = -HUGE_VAL;
    const auto& burns = point->design.burns;
    for (const DesignedBurn& b : burns) {
        QVector<double> t, p;
        for (const SteeringSample& s : b.steering) {
            t << s.time;
            p << s.pitch / kDegree;
            tMax = std::max(tMax, s.time);
            pMin = std::min(pMin, s.pitch / kDegree);
            pMax = std::max(pMax, s.pitch / kDegree);
        }
        QCPGraph* g = m_steering->addGraph();
        g->setPen(plotstyle::burnsPen(b.index, 1.8));
        // Short names: the legend wraps three to a row at the window's minimum size; the burns
        // table beside it gives each burn's time.
        g->setName(tr("burn %1").arg(b.index));
        g->setData(t, p, true);
        if (burns.size() > 6 && b.index > 3 && b.index < static_cast<int>(burns.size()))
            g->removeFromLegend();
    }
    m_steering->legend->setVisible(true);
    const double pad = std::max(1.0, 0.1 * (pMax - pMin));
    m_steering->xAxis->setRange(0.0, tMax > 0.0 ? tMax * 1.02 : 1.0);
    m_steering->yAxis->setRange(pMin - pad, pMax + pad);
}

void DesignChart::fillTable(const model::DesignSweepPoint* point)
{
    const UnitSystem u = m_units;
    const QString speed = QString::fromLatin1(unitName(u, Quantity::Speed));
    const QString distance = QString::fromLatin1(unitName(u, Quantity::Distance));
    const QStringList headers{tr("k"),
                              tr("ignition (s)"),
                              tr("centroid (s)"),
                              tr("Tb (s)"),
                              tr("\u0394v (%1)").arg(speed),
                              tr("loss (%1)").arg(speed),
                              tr("perigee (%1)").arg(distance),
                              tr("apogee (%1)").arg(distance),
                              tr("lowest perigee (%1)").arg(distance)};
    const QStringList tips{tr("Burn number k"),
                           tr("Ignition time since burn 1's ignition, s"),
                           tr("Centroid offset: the thrust centroid minus the perigee passage of the coast before the burn, s "
                              "(none for burn 1)"),
                           tr("Burn time, s (the last burn ends on the target energy)"),
                           tr("\u0394v delivered, c ln(m_start/m_end), %1").arg(speed),
                           tr("Gravity loss of the burn: delivered minus the drop of the impulsive cost-to-go across it, %1").arg(speed),
                           tr("Osculating perigee altitude after the burn, %1").arg(distance),
                           tr("Osculating apogee altitude after the burn, %1 ('open' when the orbit is open)").arg(distance),
                           tr("Lowest osculating perigee altitude during the burn, %1 (kept above the floor)").arg(distance)};
    m_table->setColumnCount(static_cast<int>(headers.size()));
    m_table->setHorizontalHeaderLabels(headers);
    for (int c = 0; c < tips.size(); ++c)
        if (QTableWidgetItem* h = m_table->horizontalHeaderItem(c))
            h->setToolTip(tips[c]);
    if (!point) {
        m_table->setRowCount(0);
        return;
    }
    const auto& burns = point->design.burns;
    m_table->setRowCount(static_cast<int>(burns.size()));
    for (int k = 0; k < static_cast<int>(burns.size()); ++k) {
        const DesignedBurn& b = burns[static_cast<std::size_t>(k)];
        const QStringList row{QString::number(b.index),
                              fixed(b.ignitionTime, 1),
                              b.centroidOffset ? fixed(*b.centroidOffset, 1) : QStringLiteral("-"),
                              fixed(b.burnTime, 1),
                              fixed(toDisplay(u, Quantity::Speed, b.deliveredDv), 1),
                              fixed(toDisplay(u, Quantity::Speed, b.gravityLoss), 2),
                              fixed(toDisplay(u, Quantity::Distance, b.perigeeAltitude), 1),
                              b.apogeeAltitude ? fixed(toDisplay(u, Quantity::Distance, *b.apogeeAltitude), 0) : tr("open"),
                              fixed(toDisplay(u, Quantity::Distance, b.minPerigeeAltitude), 1)};
        for (int c = 0; c < row.size(); ++c)
            m_table->setItem(k, c, cellItem(row[c]));
    }
}

} // namespace perigee::widgets
