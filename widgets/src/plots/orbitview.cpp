#include "perigee/widgets/orbitview.h"

#include "perigee/model/orbitgeometry.h"
#include "perigee/model/targettext.h"
#include "perigee/widgets/plotstyle.h"

#include <QKeyEvent>
#include <QVBoxLayout>

#include <functional>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace perigee::widgets {

namespace {
// Fixed margins: the axis rect's size does not hang on the tick labels, so the ranges that
// keepEqualAspect sets do not move the layout it measured.
const QMargins plotMargins(78, 12, 16, 48);
constexpr int conicSamples = 241; // odd: E = pi (apogee) is a sample
constexpr int compactLegendWidth = 560; // px: narrower plots get short legend entries
const double nan = std::numeric_limits<double>::quiet_NaN();

QCPCurve* makeCurve(QCustomPlot* plot, const QPen& pen, const QString& name)
{
    auto* curve = new QCPCurve(plot->xAxis, plot->yAxis);
    curve->setPen(pen);
    curve->setName(name);
    curve->setSelectable(QCP::stNone);
    return curve;
}

// The conic (perigee on +x, model::conicPoints) in display units.
void fillConic(QCPCurve* curve, double p, double e, double thetaFrom, double thetaTo, double scale)
{
    const QVector<QPointF> points = model::conicPoints({p, e}, thetaFrom, thetaTo, conicSamples);
    QVector<QCPCurveData> data(points.size());
    for (int i = 0; i < points.size(); ++i)
        data[i] = QCPCurveData(i, points[i].x() / scale, points[i].y() / scale);
    curve->data()->set(data, true);
}

// QCustomPlot renders exports (savePng, savePdf, toPainter) through draw() at the export's
// viewport without a replot, so beforeReplot never sees that size; this hook lets the orbit
// view set the equal-aspect ranges for the export viewport and restore its own afterwards.
class AspectPlot : public QCustomPlot {
public:
    using QCustomPlot::QCustomPlot;
    std::function<void()> beforeDraw, afterDraw;
    // Lays the plot out in its current viewport now, as replot and draw do before painting:
    // the axis rect is then the size it is drawn at (the legend row and the title taken off).
    void layoutNow() { updateLayout(); }

protected:
    void draw(QCPPainter* painter) override
    {
        if (beforeDraw)
            beforeDraw();
        QCustomPlot::draw(painter);
        if (afterDraw)
            afterDraw();
    }
};
} // namespace

OrbitView::OrbitView(QWidget* parent) : PlotBase(parent), m_plot(new AspectPlot(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    m_plot->setObjectName(QStringLiteral("orbitPlot"));
    m_plot->setMinimumSize(300, 260);
    plotstyle::applyBaseStyle(m_plot);
    m_plot->axisRect()->setAutoMargins(QCP::msNone);
    m_plot->axisRect()->setMargins(plotMargins);
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->legend->setVisible(true);
    // The hyperbola leaves through the upper left and the coasts fill the left and the bottom:
    // the upper right is the emptiest corner. A small font and a see-through fill keep the
    // legend from hiding the orbits in a small pane.
    plotstyle::placeLegendOutside(m_plot, Qt::BottomEdge);
    QFont legendFont = plotstyle::baseFont();
    legendFont.setPointSizeF(7.5);
    m_plot->legend->setFont(legendFont);
    m_plot->legend->setBrush(QColor(255, 255, 255, 170));
    m_plot->legend->setIconSize(18, 9);
    m_plot->legend->setRowSpacing(0);
    m_plot->installEventFilter(this);
    // Distances run to six digits: keepEqualAspect sets one tick per ~90 px of width so that
    // the labels stay apart in a small pane.
    m_plot->xAxis->ticker()->setTickStepStrategy(QCPAxisTicker::tssMeetTickCount);
    m_plot->setFocusPolicy(Qt::ClickFocus); // Home resets the zoom once the view was clicked
    m_plot->setToolTip(tr("Drag to pan, wheel to zoom; the zoom is kept while parameters change. "
                          "Double-click or Home frames every orbit again."));
    connect(m_plot, &QCustomPlot::mouseDoubleClick, this, [this] { resetView(); });
    m_plot->legend->setMargins(QMargins(5, 3, 5, 3));
    connect(m_plot, &QCustomPlot::beforeReplot, this, &OrbitView::keepEqualAspect);
    auto* aspect = static_cast<AspectPlot*>(m_plot);
    aspect->beforeDraw = [this] {
        m_savedX = m_plot->xAxis->range();
        m_savedY = m_plot->yAxis->range();
        m_savedLastX = m_lastX;
        m_savedLastY = m_lastY;
        keepEqualAspect();
    };
    aspect->afterDraw = [this] {
        m_plot->xAxis->setRange(m_savedX);
        m_plot->yAxis->setRange(m_savedY);
        m_lastX = m_savedLastX;
        m_lastY = m_savedLastY;
    };
    rebuild();
}

void OrbitView::setGeometry(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units)
{
    setOrbits(problem, schedule, units);
}

void OrbitView::setOrbits(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units)
{
    m_problem = problem;
    m_schedule = schedule;
    m_hasSchedule = true;
    m_parkingOnly = false;
    m_units = units;
    refresh();
}

void OrbitView::setTrajectory(const std::vector<TrajectorySample>& samples)
{
    m_samples = samples;
    m_reframe = false; // keep the user's zoom: the arcs belong to the geometry already framed
    refresh();
}

void OrbitView::setFlight(const EscapeProblem& problem, const std::vector<TrajectorySample>& samples, UnitSystem units)
{
    m_problem = problem;
    m_hasSchedule = false;
    m_parkingOnly = true;
    m_samples = samples;
    m_units = units;
    m_reframe = true;
    refresh();
}

void OrbitView::clear()
{
    m_hasSchedule = false;
    m_parkingOnly = false;
    m_samples.clear();
    refresh();
}

bool OrbitView::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_plot && event->type() == QEvent::KeyPress && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Home) {
        resetView();
        return true;
    }
    if (watched == m_plot && event->type() == QEvent::Resize && (m_plot->width() < compactLegendWidth) != m_compactLegend) {
        m_reframe = false; // keep the user's view
        refresh();
    }
    return PlotBase::eventFilter(watched, event);
}

void OrbitView::resetView()
{
    m_userView = false;
    frameAll();
    queueReplot();
}

double OrbitView::xScale() const
{
    const int w = m_plot->axisRect()->width();
    return w > 0 ? m_plot->xAxis->range().size() / w : 0.0;
}

double OrbitView::yScale() const
{
    const int h = m_plot->axisRect()->height();
    return h > 0 ? m_plot->yAxis->range().size() / h : 0.0;
}

void OrbitView::keepEqualAspect()
{
    QCPAxis* x = m_plot->xAxis;
    QCPAxis* y = m_plot->yAxis;
    // A range changed since we last set it: the user panned or zoomed; keep what they see.
    if (x->range() != m_lastX || y->range() != m_lastY) {
        m_box = QRectF(x->range().lower, y->range().lower, x->range().size(), y->range().size());
        m_userView = true; // kept across parameter changes until Home or a double-click
    }
    // The axis rect as it will be drawn at this viewport (a replot, a resize, an export): the
    // legend below it and the title above take their share of the height.
    static_cast<AspectPlot*>(m_plot)->layoutNow();
    const double w = m_plot->axisRect()->width();
    const double h = m_plot->axisRect()->height();
    if (w <= 0 || h <= 0 || m_box.width() <= 0 || m_box.height() <= 0)
        return;
    x->ticker()->setTickCount(std::clamp(static_cast<int>(w / 90.0), 2, 8));
    // The whole box in view on the tighter axis; the other axis at the same scale.
    const double perPixel = std::max(m_box.width() / w, m_box.height() / h);
    const QPointF centre = m_box.center();
    x->setRange(centre.x() - 0.5 * perPixel * w, centre.x() + 0.5 * perPixel * w);
    y->setRange(centre.y() - 0.5 * perPixel * h, centre.y() + 0.5 * perPixel * h);
    y->setScaleRatio(x, 1.0);
    m_lastX = x->range();
    m_lastY = y->range();
}

void OrbitView::frameAll()
{
    double xMin = std::numeric_limits<double>::infinity(), xMax = -xMin, yMin = xMin, yMax = -xMin;
    for (int i = 0; i < m_plot->plottableCount(); ++i) {
        auto* curve = qobject_cast<QCPCurve*>(m_plot->plottable(i));
        if (!curve)
            continue;
        for (auto it = curve->data()->constBegin(); it != curve->data()->constEnd(); ++it) {
            if (std::isnan(it->key) || std::isnan(it->value))
                continue;
            xMin = std::min(xMin, it->key);
            xMax = std::max(xMax, it->key);
            yMin = std::min(yMin, it->value);
            yMax = std::max(yMax, it->value);
        }
    }
    if (!(xMax > xMin) || !(yMax > yMin)) {
        xMin = yMin = -1.0;
        xMax = yMax = 1.0;
    }
    const double padX = 0.06 * (xMax - xMin), padY = 0.06 * (yMax - yMin);
    m_box = QRectF(xMin - padX, yMin - padY, xMax - xMin + 2 * padX, yMax - yMin + 2 * padY);
    // Make the next keepEqualAspect apply m_box rather than read the ranges back.
    m_plot->xAxis->setRange(m_box.left(), m_box.right());
    m_plot->yAxis->setRange(m_box.top(), m_box.bottom());
    m_lastX = m_plot->xAxis->range();
    m_lastY = m_plot->yAxis->range();
}

bool OrbitView::updateInPlace()
{
    // Same plottables as last time (a slider moved within one N): new data and names only.
    if (!m_hasSchedule || !m_samples.empty() || !m_parking || !m_hyperbola || !m_arcs.isEmpty() || m_coastPath
        || m_builtUnits != m_units || m_coasts.size() != static_cast<int>(m_schedule.coasts.size()))
        return false;
    fillOrbits();
    if ((m_reframe && !m_userView) || m_box.isEmpty())
        frameAll();
    m_reframe = true;
    return true;
}

void OrbitView::fillOrbits()
{
    const UnitSystem u = m_units;
    const double scale = unitFactor(u, Quantity::Distance);
    const double mu = m_problem.gravitationalParameter;
    const double radius = m_problem.parkingRadius;
    // A small pane gets short legend entries (the schedule chart prints each coast's a and T).
    m_compactLegend = m_plot->width() < compactLegendWidth;
    const bool full = !m_compactLegend;
    fillParking(full);
    const int coastCount = static_cast<int>(m_schedule.coasts.size());
    for (int k = 0; k < coastCount; ++k) {
        const Coast& c = m_schedule.coasts[static_cast<std::size_t>(k)];
        // Perigee at R: e = 1 - R/a, p = a (1 - e^2).
        const double e = 1.0 - radius / c.semiMajorAxis;
        const double p = c.semiMajorAxis * (1.0 - e * e);
        QCPCurve* curve = m_coasts[k];
        curve->setName(full && coastCount <= 8 ? tr("Coast %1: a = %2, T = %3 h")
                                             .arg(c.index)
                                             .arg(plotstyle::quantity(c.semiMajorAxis, u, Quantity::Distance, 0),
                                                  plotstyle::number(c.period / 3600.0, 2))
                                       : tr("Coast %1").arg(c.index));
        fillConic(curve, p, e, 0.0, 2.0 * std::numbers::pi, scale);
    }
    // A bound target: the final ellipse, perigee at R, a = -mu/C3 (core's finalOrbit),
    // e = 1 - R/a as for the coasts.
    if (const auto final = finalOrbit(m_problem, Target::fromC3(m_schedule.c3))) {
        const double e = 1.0 - radius / final->semiMajorAxis;
        m_hyperbola->setName(full ? tr("Final orbit, %1").arg(model::targetTitle(m_problem, m_schedule.c3, u)) : tr("Final orbit"));
        fillConic(m_hyperbola, final->semiMajorAxis * (1.0 - e * e), e, 0.0, 2.0 * std::numbers::pi, scale);
        return;
    }
    // Departure hyperbola (parabola at V_inf = 0) with perigee at R, drawn out to the
    // largest apogee (or 3 R): e = 1 + R V_inf^2 / mu, p = R (1 + e).
    const double vinf = std::max(m_schedule.vinf, 0.0);
    const double e = 1.0 + radius * vinf * vinf / mu;
    const double p = radius * (1.0 + e);
    double reach = std::max(3.0 * radius, 1.05 * m_problem.parkingApogeeRadius);
    for (const Coast& c : m_schedule.coasts)
        reach = std::max(reach, (2.0 * c.semiMajorAxis - radius) * 1.05); // apogee 2a - R
    const double cosEnd = std::clamp((p / reach - 1.0) / e, -1.0, 1.0);
    m_hyperbola->setName(full ? tr("Departure, V∞ = %1").arg(plotstyle::quantity(vinf, u, Quantity::Speed, 0)) : tr("Departure"));
    fillConic(m_hyperbola, p, e, 0.0, std::acos(cosEnd), scale);
}

// The parking circle, or the parking ellipse with its perigee on +x where the burns are.
void OrbitView::fillParking(bool fullName)
{
    const UnitSystem u = m_units;
    const model::PerigeeConic parking = model::parkingConic(m_problem);
    QString name = tr("Parking orbit");
    if (fullName && m_problem.ellipticParking())
        name = tr("Parking orbit, %1 \u00D7 %2 altitude")
                   .arg(plotstyle::quantity(m_problem.parkingRadius - m_problem.bodyRadius, u, Quantity::Distance, 1),
                        plotstyle::quantity(m_problem.parkingApogeeRadius - m_problem.bodyRadius, u, Quantity::Distance, 0));
    else if (fullName)
        name = tr("Parking orbit, R = %1").arg(plotstyle::quantity(m_problem.parkingRadius, u, Quantity::Distance, 0));
    m_parking->setName(name);
    fillConic(m_parking, parking.semiLatusRectum, parking.eccentricity, 0.0, 2.0 * std::numbers::pi,
              unitFactor(u, Quantity::Distance));
}

void OrbitView::rebuild()
{
    if (updateInPlace())
        return;
    if (m_userView && m_builtUnits != m_units) {
        // The user's view in the new distance unit.
        const double k = unitFactor(m_builtUnits, Quantity::Distance) / unitFactor(m_units, Quantity::Distance);
        m_box = QRectF(m_box.left() * k, m_box.top() * k, m_box.width() * k, m_box.height() * k);
        m_plot->xAxis->setRange(m_box.left(), m_box.right());
        m_plot->yAxis->setRange(m_box.top(), m_box.bottom());
        m_lastX = m_plot->xAxis->range();
        m_lastY = m_plot->yAxis->range();
    }
    m_builtUnits = m_units;
    m_plot->clearPlottables();
    m_parking = nullptr;
    m_hyperbola = nullptr;
    m_coastPath = nullptr;
    m_coasts.clear();
    m_arcs.clear();
    const UnitSystem u = m_units;
    m_plot->xAxis->setLabel(plotstyle::axisLabel(QStringLiteral("x"), u, Quantity::Distance));
    m_plot->yAxis->setLabel(plotstyle::axisLabel(QStringLiteral("y"), u, Quantity::Distance));

    if (m_hasSchedule) {
        m_parking = makeCurve(m_plot, QPen(QColor(60, 60, 60), 1.6), QString());
        m_parking->setBrush(QColor(230, 236, 245));
        const int coastCount = static_cast<int>(m_schedule.coasts.size());
        for (int k = 0; k < coastCount; ++k) {
            auto* curve = makeCurve(m_plot, QPen(plotstyle::seriesColor(k), 1.4), QString());
            if (coastCount > 8 && k > 0 && k < coastCount - 1)
                curve->removeFromLegend();
            m_coasts.append(curve);
        }
        m_hyperbola = makeCurve(m_plot, QPen(QColor(0, 0, 0), 2.0, Qt::DashLine), QString());
        fillOrbits();
    } else if (m_parkingOnly) {
        m_parking = makeCurve(m_plot, QPen(QColor(60, 60, 60), 1.6), QString());
        m_parking->setBrush(QColor(230, 236, 245));
        m_compactLegend = m_plot->width() < compactLegendWidth;
        fillParking(!m_compactLegend);
    }

    if (!m_samples.empty())
        drawTrajectory();

    m_plot->legend->setVisible(m_plot->plottableCount() > 0);
    // Below the orbits, three entries a row (foColumnsFirst: up to `wrap` columns a row).
    m_plot->legend->setWrap(3);
    m_plot->legend->setFillOrder(QCPLegend::foColumnsFirst, true);
    if ((m_reframe && !m_userView) || m_box.isEmpty())
        frameAll();
    m_reframe = true;
}

// The integrated path turned so that the thrust-acceleration centroid of burn 1 (weights
// F/m ~ 1/massFraction, Singleton A-20) lies on +x, the analytic perigee: that angle.
double OrbitView::burnCentroidAngle() const
{
    double angle = 0.0;
    double sw = 0.0, stw = 0.0;
    double tc = 0.0;
    for (std::size_t i = 1; i < m_samples.size() && m_samples[i - 1].thrusting && m_samples[i].thrusting; ++i) {
        const TrajectorySample& a = m_samples[i - 1];
        const TrajectorySample& b = m_samples[i];
        const double dt = b.time - a.time;
        const double wa = 1.0 / a.massFraction, wb = 1.0 / b.massFraction;
        sw += 0.5 * (wa + wb) * dt;
        stw += 0.5 * (wa * a.time + wb * b.time) * dt;
    }
    if (sw > 0) {
        tc = stw / sw;
        for (std::size_t i = 1; i < m_samples.size(); ++i) {
            if (m_samples[i].time >= tc) {
                const TrajectorySample& a = m_samples[i - 1];
                const TrajectorySample& b = m_samples[i];
                const double s = b.time > a.time ? (tc - a.time) / (b.time - a.time) : 0.0;
                const Eigen::Vector3d r = a.position + s * (b.position - a.position);
                angle = std::atan2(r.y(), r.x());
                break;
            }
        }
    }
    return angle;
}

// The integrated samples: each burn's arc in red over the dotted integrated coasts.
void OrbitView::drawTrajectory()
{
    const double scale = unitFactor(m_units, Quantity::Distance);
    const double angle = burnCentroidAngle();
    const double ca = std::cos(-angle), sa = std::sin(-angle);
    auto rotatedX = [&](const TrajectorySample& s) { return (ca * s.position.x() - sa * s.position.y()) / scale; };
    auto rotatedY = [&](const TrajectorySample& s) { return (sa * s.position.x() + ca * s.position.y()) / scale; };

    QVector<double> ct, cx, cy;
    QVector<double> at, ax, ay;
    int burnNumber = 0;
    auto flushArc = [&]() {
        if (at.size() < 2) {
            at.clear(); ax.clear(); ay.clear();
            return;
        }
        ++burnNumber;
        auto* arc = makeCurve(m_plot, QPen(QColor(214, 39, 40), 3.2), m_compactLegend ? tr("Burn arcs") : tr("Integrated burn arcs"));
        arc->setData(at, ax, ay, true);
        if (burnNumber > 1)
            arc->removeFromLegend();
        m_arcs.append(arc);
        at.clear(); ax.clear(); ay.clear();
    };
    for (std::size_t i = 0; i < m_samples.size(); ++i) {
        const TrajectorySample& s = m_samples[i];
        const double t = static_cast<double>(i);
        if (s.thrusting) {
            at.append(t); ax.append(rotatedX(s)); ay.append(rotatedY(s));
            if (!ct.isEmpty() && !std::isnan(cx.back())) {
                ct.append(t - 0.5); cx.append(nan); cy.append(nan);
            }
        } else {
            flushArc();
            ct.append(t); cx.append(rotatedX(s)); cy.append(rotatedY(s));
        }
    }
    flushArc();
    if (ct.size() >= 2) {
        m_coastPath = makeCurve(m_plot, QPen(QColor(120, 120, 120), 1.0, Qt::DotLine), m_compactLegend ? tr("Coasts (integrated)") : tr("Integrated coasts"));
        m_coastPath->setData(ct, cx, cy, true);
    }
}

} // namespace perigee::widgets
