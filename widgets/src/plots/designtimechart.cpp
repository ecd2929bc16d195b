#include "perigee/widgets/designtimechart.h"

#include "perigee/base/constants.h"
#include "perigee/base/limits.h"
#include "perigee/model/reasontext.h"
#include "perigee/widgets/plotstyle.h"
#include "plots/designchart_detail.h"

#include <qcustomplot.h>

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

namespace perigee::widgets {

using designchart_detail::fixed;
using designchart_detail::speedText;

namespace {

constexpr double hour = constants::hour;

QDoubleSpinBox* hoursBox(const QString& name, double value, const QString& tip)
{
    auto* box = new QDoubleSpinBox;
    box->setObjectName(name);
    box->setRange(0.1, limits::maxDuration / hour);
    box->setDecimals(1);
    box->setValue(value);
    box->setSuffix(QStringLiteral(" h"));
    box->setKeyboardTracking(false);
    box->setToolTip(tip);
    return box;
}

} // namespace

DesignTimeChart::DesignTimeChart(QWidget* parent) : PlotBase(parent), m_tradeoff(new model::DesignTradeoff(this))
{
    setObjectName(QStringLiteral("designTimeChart"));
    m_delay.setSingleShot(true);
    m_delay.setInterval(250);
    // Designed only while shown (dozens of designs a case): a hidden view starts on showing.
    connect(&m_delay, &QTimer::timeout, this, [this] {
        if (m_hasCase && isVisible())
            m_tradeoff->start(wantedRequest());
        refresh();
    });
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);
    buildControls(column);
    buildPlot();
    column->addWidget(m_plot, 1);
    connect(m_tradeoff, &model::DesignTradeoff::progress, this, [this](int done, int total, const QString& what) {
        m_progress->setRange(0, total);
        m_progress->setValue(done);
        m_progressText = what;
        m_status->setText(statusText());
    });
    for (auto signal : {&model::DesignTradeoff::started, &model::DesignTradeoff::finished, &model::DesignTradeoff::cancelled})
        connect(m_tradeoff, signal, this, [this] {
            m_progressText.clear();
            refresh();
        });
    refresh();
}

DesignTimeChart::~DesignTimeChart() = default;

void DesignTimeChart::buildControls(QVBoxLayout* column)
{
    auto* row = new QHBoxLayout;
    m_minBox = new QSpinBox;
    m_minBox->setObjectName(QStringLiteral("designTimeMinBurns"));
    m_maxBox = new QSpinBox;
    m_maxBox->setObjectName(QStringLiteral("designTimeMaxBurns"));
    for (QSpinBox* box : {m_minBox, m_maxBox}) {
        box->setRange(limits::minBurns, limits::maxDesignBurns);
        box->setKeyboardTracking(false);
        box->setToolTip(tr("The N drawn, one curve each (1 to %1)").arg(limits::maxDesignBurns));
    }
    m_minBox->setValue(1);
    m_maxBox->setValue(6);
    m_sweepTo = hoursBox(QStringLiteral("designTimeSweepTo"), 48.0,
                         tr("The longest allowed total time swept (burn 1's ignition to the end of the last burn); the 12 "
                            "times are equally spaced from a twelfth of it"));
    m_required = hoursBox(QStringLiteral("designTimeRequired"), 24.0,
                          tr("The total time the mission allows: the best N is the one with the least loss within it"));
    m_use = new QPushButton(tr("Use best N"));
    m_use->setObjectName(QStringLiteral("designTimeUse"));
    m_use->setToolTip(tr("Set the workbench's N to the best N within the required total time"));
    m_cancel = new QPushButton(tr("Cancel"));
    m_cancel->setObjectName(QStringLiteral("designTimeCancel"));
    m_cancel->setToolTip(tr("Stop designing; press again to design the current case"));
    m_progress = new QProgressBar;
    m_progress->setObjectName(QStringLiteral("designTimeProgress"));
    m_progress->setMaximumWidth(160);
    m_progress->setMinimumWidth(70);
    row->addWidget(new QLabel(tr("N")));
    row->addWidget(m_minBox);
    row->addWidget(new QLabel(tr("to")));
    row->addWidget(m_maxBox);
    row->addSpacing(6);
    row->addWidget(new QLabel(tr("times to")));
    row->addWidget(m_sweepTo);
    row->addStretch(1);
    column->addLayout(row);
    // A second row keeps the tab as narrow as its other view.
    auto* actions = new QHBoxLayout;
    actions->addWidget(new QLabel(tr("required")));
    actions->addWidget(m_required);
    actions->addWidget(m_use);
    actions->addWidget(m_cancel);
    actions->addWidget(m_progress);
    actions->addStretch(1);
    column->addLayout(actions);
    m_status = new QLabel;
    m_status->setObjectName(QStringLiteral("designTimeStatus"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(m_status);
    for (QSpinBox* box : {m_minBox, m_maxBox})
        connect(box, &QSpinBox::valueChanged, this, [this] {
            if (m_maxBox->value() < m_minBox->value())
                m_maxBox->setValue(m_minBox->value());
            schedule();
        });
    for (QDoubleSpinBox* box : {m_sweepTo, m_required})
        connect(box, &QDoubleSpinBox::valueChanged, this, &DesignTimeChart::schedule);
    connect(m_use, &QPushButton::clicked, this, [this] {
        if (const int n = bestBurns())
            emit useBurns(n);
    });
    connect(m_cancel, &QPushButton::clicked, this, [this] {
        if (m_tradeoff->isRunning() || m_delay.isActive()) {
            m_delay.stop();
            m_tradeoff->cancel();
        } else if (m_hasCase) {
            m_tradeoff->start(wantedRequest());
        }
        refresh();
    });
}

void DesignTimeChart::buildPlot()
{
    m_plot = new QCustomPlot;
    m_plot->setObjectName(QStringLiteral("designTimePlot"));
    m_plot->setMinimumSize(280, 160);
    designchart_detail::styleLossPlot(m_plot, 2);
    m_plot->xAxis->setLabel(tr("allowed total time (h)"));
    m_plot->setToolTip(tr("<p>The least gravity loss \u0394V* of N burns within each allowed total time (burn 1's ignition "
                          "to the end of the last burn; the finite-burn design, "
                          "docs/design.md), one curve per N; the open marker is each N's time-open design, at its own "
                          "time. The dashed line is the required total time; the ringed point is the best N within it.</p>"));
}

model::DesignTradeoffRequest DesignTimeChart::wantedRequest() const
{
    model::DesignTradeoffRequest r;
    r.problem = m_problem;
    r.target = m_target;
    r.minBurns = m_minBox->value();
    r.maxBurns = std::max(m_minBox->value(), m_maxBox->value());
    r.sweepTime = m_sweepTo->value() * hour;
    r.requiredTime = m_required->value() * hour;
    return r;
}

bool DesignTimeChart::isCurrent() const
{
    return m_hasCase && !m_delay.isActive() && m_tradeoff->hasRequest() && m_tradeoff->request() == wantedRequest();
}

int DesignTimeChart::bestBurns() const
{
    const auto& r = m_tradeoff->result();
    return isCurrent() && r && r->choice.best ? r->choice.best->burns : 0;
}

bool DesignTimeChart::waitForTradeoff(int timeoutMs)
{
    if (!m_hasCase)
        return true;
    if (!isCurrent() || !m_tradeoff->isLive()) {
        m_delay.stop();
        m_tradeoff->start(wantedRequest());
    }
    return m_tradeoff->waitForFinished(timeoutMs);
}

void DesignTimeChart::setCase(const EscapeProblem& problem, const Target& target)
{
    m_problem = problem;
    m_target = target;
    m_hasCase = true;
    m_why.clear();
    schedule();
}

void DesignTimeChart::clearCase(const QString& why)
{
    m_hasCase = false;
    m_why = why;
    m_delay.stop();
    m_tradeoff->cancel();
    refresh();
}

void DesignTimeChart::schedule()
{
    if (!m_hasCase)
        return;
    if (m_tradeoff->isLive() && m_tradeoff->request() == wantedRequest()) {
        m_delay.stop();
        refresh();
        return;
    }
    // Another case or control: stop the running computation now, dim what is shown, and start
    // once the edits pause.
    m_tradeoff->cancel();
    m_delay.start();
    refresh();
}

void DesignTimeChart::showEvent(QShowEvent* event)
{
    PlotBase::showEvent(event);
    schedule();
}

void DesignTimeChart::rebuild()
{
    m_plot->yAxis->setLabel(plotstyle::axisLabel(tr("gravity loss"), m_units, Quantity::Speed));
    m_plot->clearGraphs();
    m_plot->clearItems();
    const auto& shown = isCurrent() ? m_tradeoff->result() : m_tradeoff->lastResult();
    const model::DesignTradeoffRequest& request = isCurrent() ? m_tradeoff->request() : m_tradeoff->lastRequest();
    if (m_hasCase && shown) {
        fillCurves(*shown, request);
        markBest(*shown, request);
    } else {
        m_plot->xAxis->setRange(0.0, m_sweepTo->value() * 1.1);
        m_plot->yAxis->setRange(1.0, 1000.0);
    }
    const bool running = m_tradeoff->isRunning() || m_delay.isActive();
    m_cancel->setText(running ? tr("Cancel") : tr("Design"));
    m_cancel->setEnabled(m_hasCase && (running || !isCurrent() || !m_tradeoff->result()));
    m_progress->setVisible(running);
    const int best = bestBurns();
    m_use->setText(best ? tr("Use N = %1").arg(best) : tr("Use best N"));
    m_use->setEnabled(best > 0);
    m_status->setText(statusText());
    setStale(m_hasCase && !isCurrent() && shown.has_value());
}

// One curve per N through its ok points in time order (a time past the time-open design's own
// is that design), the time-open designs as open markers, and each curve's N at its right end
// (the curves carry their N; the legend explains the markers).
void DesignTimeChart::fillCurves(const model::DesignTradeoffResult& result, const model::DesignTradeoffRequest& request)
{
    const double speed = unitFactor(m_units, Quantity::Speed);
    QCPGraph* open = m_plot->addGraph();
    open->setName(tr("time-open design"));
    open->setLineStyle(QCPGraph::lsNone);
    open->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(QColor(40, 40, 40), 1.4), Qt::white, 9));
    double xMax = request.sweepTime, yMin = HUGE_VAL, yMax = -HUGE_VAL;
    std::vector<std::tuple<int, double, double>> ends; // N, x, y of each curve's last point
    for (const DesignTimeSweep& n : result.sweep) {
        std::map<double, double> curve;
        for (const DesignTradeoffPoint& t : n.points)
            if (t.gravityLoss)
                curve[t.totalTime / hour] = *t.gravityLoss / speed;
        if (curve.empty())
            continue;
        QCPGraph* g = m_plot->addGraph();
        g->setName(tr("N = %1").arg(n.burns));
        g->setPen(plotstyle::burnsPen(n.burns, 1.8));
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, plotstyle::burnsColor(n.burns), Qt::white, 5));
        g->removeFromLegend();
        QVector<double> xs, ys;
        for (const auto& [x, y] : curve) {
            xs << x;
            ys << y;
            yMin = std::min(yMin, y);
            yMax = std::max(yMax, y);
        }
        g->setData(xs, ys, true);
        if (n.open.ok()) {
            open->addData(n.open.totalTime / hour, n.open.gravityLoss / speed);
            xMax = std::max(xMax, n.open.totalTime);
        }
        ends.emplace_back(n.burns, xs.back(), ys.back());
    }
    // Room on the right for the N labels, and above the curves for the required time's.
    m_plot->xAxis->setRange(0.0, xMax / hour * 1.14);
    if (yMin <= yMax)
        m_plot->yAxis->setRange(yMin / 1.5, yMax * 3.0);
    else
        m_plot->yAxis->setRange(1.0, 1000.0);
    labelCurves(ends);
}

// Each curve's N beside its last point, pushed apart where curves end close together: at
// least a text line (14 px of the axis rect's height) between labels, in decades of the log axis.
void DesignTimeChart::labelCurves(std::vector<std::tuple<int, double, double>> ends)
{
    std::sort(ends.begin(), ends.end(), [](const auto& a, const auto& b) { return std::get<2>(a) > std::get<2>(b); });
    const QCPRange range = m_plot->yAxis->range();
    const double decades = std::log10(range.upper / range.lower);
    const double gap = decades * 14.0 / std::max(m_plot->axisRect()->height(), 60);
    double previous = HUGE_VAL;
    for (const auto& [burns, x, y] : ends) {
        const double at = std::min(std::log10(y), previous - gap);
        previous = at;
        auto* label = new QCPItemText(m_plot);
        label->setFont(plotstyle::annotationFont());
        label->setColor(plotstyle::burnsColor(burns));
        label->setPositionAlignment(Qt::AlignLeft | Qt::AlignVCenter);
        label->position->setCoords(x, std::pow(10.0, at));
        label->setPadding(QMargins(6, 0, 0, 0));
        label->setText(tr("N = %1").arg(burns));
        label->setClipToAxisRect(false);
    }
}

void DesignTimeChart::markBest(const model::DesignTradeoffResult& result, const model::DesignTradeoffRequest& request)
{
    m_requiredLine = new QCPItemStraightLine(m_plot);
    m_requiredLine->setPen(QPen(QColor(60, 60, 60), 1.3, Qt::DashLine));
    m_requiredLine->point1->setCoords(request.requiredTime / hour, 1.0);
    m_requiredLine->point2->setCoords(request.requiredTime / hour, 10.0);
    m_requiredLabel = new QCPItemText(m_plot);
    m_requiredLabel->setFont(plotstyle::annotationFont());
    m_requiredLabel->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    m_requiredLabel->position->setCoords(request.requiredTime / hour, 0.0);
    m_requiredLabel->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_requiredLabel->setPadding(QMargins(4, 3, 0, 0));
    m_requiredLabel->setText(tr("required %1 h").arg(fixed(request.requiredTime / hour, 1)));
    if (!result.choice.best)
        return;
    const DesignBest& best = *result.choice.best;
    const double speed = unitFactor(m_units, Quantity::Speed);
    QCPGraph* ring = m_plot->addGraph();
    ring->setLineStyle(QCPGraph::lsNone);
    ring->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(20, 20, 20), 2.0), Qt::NoBrush, 15));
    ring->setPen(QPen(QColor(20, 20, 20), 2.0));
    ring->addData(best.totalTime / hour, best.gravityLoss / speed);
    ring->setName(tr("best within %1 h: N = %2, %3").arg(fixed(request.requiredTime / hour, 1)).arg(best.burns).arg(speedText(best.gravityLoss, m_units)));
}

QString DesignTimeChart::statusText() const
{
    if (!m_hasCase)
        return m_why.isEmpty() ? tr("Waiting for a valid problem to design.") : m_why;
    if (!isCurrent())
        return m_tradeoff->isRunning() && !m_progressText.isEmpty() ? m_progressText + QStringLiteral("\u2026")
                                                                     : tr("The case or a control changed: designing shortly (the dimmed curves are the previous ones).");
    const auto& r = m_tradeoff->result();
    if (!r)
        return m_tradeoff->isRunning() ? (m_progressText.isEmpty() ? tr("Designing\u2026") : m_progressText + QStringLiteral("\u2026"))
                                       : tr("Cancelled: press Design to design the current case.");
    const double required = m_tradeoff->request().requiredTime / hour;
    if (!r->choice.best)
        return tr("No N of %1 to %2 has a design within %3 h: allow more time or change N.")
            .arg(m_tradeoff->request().minBurns)
            .arg(m_tradeoff->request().maxBurns)
            .arg(fixed(required, 1));
    const DesignBest& b = *r->choice.best;
    QString text = tr("Best within %1 h: N = %2 loses %3 in %4 h.")
                       .arg(fixed(required, 1))
                       .arg(b.burns)
                       .arg(speedText(b.gravityLoss, m_units), fixed(b.totalTime / hour, 2));
    if (b.next)
        text += tr(" With more time, N = %1 would lose %2 less (time-open, %3 h).")
                    .arg(b.next->burnCount)
                    .arg(speedText(b.gravityLoss - b.next->gravityLoss, m_units), fixed(b.next->totalTime / hour, 1));
    return text;
}

} // namespace perigee::widgets
