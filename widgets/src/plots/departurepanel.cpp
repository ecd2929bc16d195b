#include "perigee/widgets/departurepanel.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/flight/dynamics.h"
#include "perigee/model/reasontext.h"
#include "perigee/model/targettext.h"
#include "perigee/widgets/plotstyle.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace perigee::widgets {

namespace {

constexpr double kDegree = constants::pi / 180.0;

QDoubleSpinBox* angleSpin(double lo, double hi)
{
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setDecimals(3);
    s->setSingleStep(0.5);
    s->setSuffix(QStringLiteral(" °"));
    s->setKeyboardTracking(true);
    return s;
}

double raDeg(double radians)
{
    const double d = std::fmod(radians / kDegree, 360.0);
    return d < 0.0 ? d + 360.0 : d;
}

QColor branchColor(DepartureBranch branch) { return plotstyle::seriesColor(branch == DepartureBranch::Descending ? 1 : 0); }

QString branchName(DepartureBranch branch) { return QString::fromLatin1(departureBranchName(branch)); }

// One scatter graph of (RA, Dec) points.
void addPoints(QCustomPlot* plot, const QString& name, const QVector<double>& ra, const QVector<double>& dec, const QColor& color,
               QCPScatterStyle::ScatterShape shape, double size)
{
    QCPGraph* g = plot->addGraph();
    g->setName(name);
    g->setLineStyle(QCPGraph::lsNone);
    g->setScatterStyle(QCPScatterStyle(shape, color, shape == QCPScatterStyle::ssStar ? color : Qt::white, size));
    g->setPen(QPen(color, 2.0));
    g->setData(ra, dec, true);
}

QString symbolsToolTip()
{
    return DeparturePanel::tr(
        "<p>RLA, DLA: right ascension and declination of the outgoing asymptote (the direction the escape "
        "leaves in, body equatorial frame).<br>i: inclination of the parking plane; RAAN: right ascension of "
        "its ascending node.<br>u: argument of latitude of burn 1's ignition, from the ascending node along "
        "the motion.<br>Ascending / descending: the two planes through the asymptote, reached moving north or "
        "south.<br>T: burn 1's ignition to the end of the last burn.<br>Ignition: a burn's start after burn 1's "
        "ignition; Tb: its duration; RAAN and i after it: the osculating plane.<br>Gravity loss: Δv less the "
        "one impulse that reaches the same C3; Δv: the sum of c ln(m_start/m_end) over the burns.<br>No J2: the "
        "point-mass answer; miss if J2 ignored: where that answer goes when flown with J2.</p>");
}

} // namespace

DeparturePanel::DeparturePanel(QWidget* parent) : PlotBase(parent)
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* left = new QVBoxLayout;
    layout->addLayout(left, 0);
    left->addWidget(buildControls());
    m_status = new QLabel;
    m_status->setObjectName(QStringLiteral("departureStatus"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_status->setMinimumWidth(260);
    m_status->setToolTip(symbolsToolTip());
    m_branches = new QLabel;
    m_branches->setObjectName(QStringLiteral("departureBranches"));
    m_branches->setTextFormat(Qt::RichText);
    m_branches->setWordWrap(true);
    m_branches->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_branches->setToolTip(symbolsToolTip());
    // The answer grows with N: it scrolls under the form, so the tab keeps the window's height.
    auto* answer = new QWidget;
    auto* answerLayout = new QVBoxLayout(answer);
    answerLayout->setContentsMargins(0, 0, 0, 0);
    answerLayout->addWidget(m_status);
    answerLayout->addWidget(m_branches);
    answerLayout->addStretch(1);
    auto* scroll = new QScrollArea;
    scroll->setWidget(answer);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    left->addWidget(scroll, 1);

    buildPlots();
    // Sky map and zoom side by side: the tab must not raise the window's minimum height.
    layout->addWidget(m_plot, 3);
    layout->addWidget(m_zoom, 1);

    writeControls();
    connectControls();
    m_job.onResult([this](const model::DepartureAnswer& answer) { onAnswer(answer); });
    refresh();
}

QWidget* DeparturePanel::buildControls()
{
    auto* box = new QGroupBox(tr("Outgoing asymptote and parking plane"));
    auto* form = new QFormLayout(box);
    m_inclination = angleSpin(0.0, 180.0);
    m_inclination->setObjectName(QStringLiteral("departureInclination"));
    m_inclinationSlider = new QSlider(Qt::Horizontal);
    m_inclinationSlider->setRange(0, 1800);
    m_inclinationSlider->setObjectName(QStringLiteral("departureInclinationSlider"));
    auto* incRow = new QHBoxLayout;
    incRow->addWidget(m_inclinationSlider, 1);
    incRow->addWidget(m_inclination);
    form->addRow(tr("Inclination i:"), incRow);
    m_inclination->setToolTip(tr("i: the parking orbit's inclination to the body's equator"));
    m_inclinationSlider->setToolTip(m_inclination->toolTip());
    m_rla = angleSpin(0.0, 360.0);
    m_rla->setWrapping(true);
    m_rla->setObjectName(QStringLiteral("departureRla"));
    form->addRow(tr("RLA:"), m_rla);
    m_rla->setToolTip(tr("RLA: right ascension of the outgoing asymptote (body equatorial frame)"));
    m_dla = angleSpin(-90.0, 90.0);
    m_dla->setObjectName(QStringLiteral("departureDla"));
    form->addRow(tr("DLA:"), m_dla);
    m_dla->setToolTip(tr("DLA: declination of the outgoing asymptote; reachable when |DLA| <= min(i, 180° - i)"));
    m_target = new QLabel;
    m_target->setObjectName(QStringLiteral("departureTarget"));
    m_target->setWordWrap(true);
    m_target->setToolTip(tr("The workbench's target and Burns N, set with the Target and Burns N controls: the departure "
                            "flies the same escape. C3 = V∞², the energy left on the asymptote."));
    form->addRow(tr("Target:"), m_target);
    m_schedule = new QComboBox;
    m_schedule->setObjectName(QStringLiteral("departureSchedule"));
    m_schedule->addItem(tr("Singleton (short burns)"), static_cast<int>(DepartureSchedule::Singleton));
    m_schedule->addItem(tr("Design engine (any burn)"), static_cast<int>(DepartureSchedule::Design));
    m_schedule->setToolTip(tr("Singleton: his time-open schedule, primer steering, each burn centred on perigee; only "
                              "where every burn is short. Design engine: its least-loss burns (durations, ignition "
                              "offsets, pitch programmes), any burn length."));
    form->addRow(tr("Schedule:"), m_schedule);
    m_j2 = new QCheckBox(tr("J2 (the body's gravity model)"));
    m_j2->setObjectName(QStringLiteral("departureJ2"));
    form->addRow(m_j2);
    m_exportTrajectory = new QToolButton;
    m_exportTrajectory->setObjectName(QStringLiteral("departureExportTrajectory"));
    form->addRow(m_exportTrajectory);
    return box;
}

void DeparturePanel::buildPlots()
{
    m_plot = new QCustomPlot;
    m_plot->setObjectName(QStringLiteral("departureSkyPlot"));
    m_plot->setMinimumSize(360, 180);
    plotstyle::applyBaseStyle(m_plot);
    plotstyle::setTitle(m_plot, tr("Sky map (body equatorial frame)"));
    m_plot->xAxis->setLabel(tr("right ascension (deg)"));
    m_plot->yAxis->setLabel(tr("declination (deg)"));
    m_plot->xAxis->setRange(0.0, 360.0);
    m_plot->yAxis->setRange(-90.0, 90.0);
    m_plot->xAxis->ticker()->setTickCount(8);
    // The legend below the map, so it hides no part of the sky.
    m_plot->legend->setVisible(true);
    m_plot->legend->setFont(plotstyle::baseFont());
    plotstyle::placeLegendOutside(m_plot, Qt::BottomEdge);
    m_plot->legend->setFillOrder(QCPLegend::foColumnsFirst);
    m_plot->legend->setWrap(2);
    m_zoom = new QCustomPlot;
    m_zoom->setObjectName(QStringLiteral("departureTargetPlot"));
    m_zoom->setMinimumSize(200, 180);
    plotstyle::applyBaseStyle(m_zoom);
    plotstyle::setTitle(m_zoom, tr("Around the target"));
    m_zoom->xAxis->setLabel(tr("right ascension (deg)"));
    m_zoom->yAxis->setLabel(tr("declination (deg)"));
    m_zoom->xAxis->ticker()->setTickCount(3);
}

void DeparturePanel::connectControls()
{
    auto edited = [this](int field) {
        if (m_updating)
            return;
        readControls();
        launch();
        emit settingsEdited(m_settings, field);
    };
    connect(m_inclinationSlider, &QSlider::valueChanged, this, [this, edited](int value) {
        if (m_updating)
            return;
        m_updating = true;
        m_inclination->setValue(value / 10.0);
        m_updating = false;
        edited(InclinationField);
    });
    connect(m_inclination, &QDoubleSpinBox::valueChanged, this, [this, edited](double value) {
        if (m_updating)
            return;
        m_updating = true;
        m_inclinationSlider->setValue(static_cast<int>(std::lround(value * 10.0)));
        m_updating = false;
        edited(InclinationField);
    });
    connect(m_rla, &QDoubleSpinBox::valueChanged, this, [edited] { edited(RightAscensionField); });
    connect(m_dla, &QDoubleSpinBox::valueChanged, this, [edited] { edited(DeclinationField); });
    connect(m_j2, &QCheckBox::toggled, this, [edited] { edited(J2Field); });
    connect(m_schedule, &QComboBox::currentIndexChanged, this, [edited] { edited(ScheduleField); });
}

DeparturePanel::~DeparturePanel() = default;

void DeparturePanel::setWorkbench(const EscapeProblem& problem, const io::WorkbenchSettings& workbench)
{
    // An edit of this panel comes back with the aim already launched for it.
    const bool same = m_hasVehicle && problem == m_problem && workbench.bodyKey == m_workbench.bodyKey &&
                      workbench.target().c3() == m_workbench.target().c3() && workbench.burns == m_workbench.burns &&
                      workbench.departure == m_settings;
    m_problem = problem;
    m_workbench = workbench;
    m_settings = workbench.departure;
    m_hasVehicle = true;
    m_units = workbench.units;
    writeControls();
    if (!same)
        launch();
    else
        refresh();
}

QString DeparturePanel::targetText() const
{
    if (!m_hasVehicle)
        return tr("none yet");
    const Target target = m_workbench.target();
    const io::TargetKind other = target.c3() > 0.0 ? io::TargetKind::Vinf : io::TargetKind::Apogee;
    return tr("%1 (%2), N = %3")
        .arg(model::targetDescription(m_problem, target, io::TargetKind::C3, m_units),
             model::targetDescription(m_problem, target, other, m_units))
        .arg(m_workbench.burns);
}

void DeparturePanel::setSettings(const DepartureSettings& settings)
{
    m_settings = settings;
    writeControls();
    launch();
}

bool DeparturePanel::isBusy() const { return m_job.isRunning(); }

void DeparturePanel::readControls()
{
    m_settings.inclination = m_inclination->value() * kDegree;
    m_settings.rightAscension = m_rla->value() * kDegree;
    m_settings.declination = m_dla->value() * kDegree;
    m_settings.j2 = m_j2->isChecked();
    m_settings.schedule = static_cast<DepartureSchedule>(m_schedule->currentData().toInt());
}

void DeparturePanel::writeControls()
{
    m_updating = true;
    m_inclination->setValue(m_settings.inclination / kDegree);
    m_inclinationSlider->setValue(static_cast<int>(std::lround(m_settings.inclination / kDegree * 10.0)));
    m_rla->setValue(raDeg(m_settings.rightAscension));
    m_dla->setValue(m_settings.declination / kDegree);
    m_target->setText(targetText());
    m_j2->setChecked(m_settings.j2);
    m_schedule->setCurrentIndex(std::max(0, m_schedule->findData(static_cast<int>(m_settings.schedule))));
    m_updating = false;
}

void DeparturePanel::launch()
{
    if (!m_hasVehicle)
        return;
    if (refusesBoundTarget()) {
        // Nothing to aim: an earlier aim no longer answers this target.
        m_job.cancel();
        m_hasResult = false;
        refresh();
        emit resultsChanged();
        return;
    }
    m_job.run([problem = m_problem, bodyKey = m_workbench.bodyKey, target = m_workbench.target(), burns = m_workbench.burns,
               settings = m_settings](QPromise<model::DepartureAnswer>& promise) {
        promise.addResult(model::aimForSettings(problem, bodyKey, target, burns, settings));
    });
}

void DeparturePanel::onAnswer(const model::DepartureAnswer& answer)
{
    if (refusesBoundTarget())
        return; // aimed before the target became bound
    m_aim = answer.aim;
    m_answer = answer;
    m_error = model::reasonText(answer.error, m_units);
    m_j2Text = answer.j2Text;
    m_hasResult = true;
    refresh();
    emit resultsChanged();
}

QString DeparturePanel::statusText() const
{
    if (!m_hasVehicle)
        return tr("Waiting for a valid parking orbit and vehicle.");
    if (refusesBoundTarget())
        return tr("Aiming an asymptote needs an escape (C3 > 0): the workbench's target is bound (%1). Set the Target "
                  "control to an escape to aim a departure.")
            .arg(targetText());
    if (!m_hasResult)
        return tr("Aiming…");
    if (!m_error.isEmpty())
        return m_error;
    QStringList lines{m_j2Text + tr("; %1").arg(m_aim.scheduleKind == DepartureSchedule::Design
                                                     ? tr("the design engine's burns")
                                                     : tr("Singleton's schedule"))};
    if (!m_aim.ok() && m_aim.solutions.empty()) {
        lines << model::reasonText(m_aim.reason, m_units);
        if (m_aim.status == Status::OutOfRange)
            lines << tr("Least inclination: %1°").arg(m_aim.leastInclination / kDegree, 0, 'f', 3);
        return lines.join(QLatin1Char('\n'));
    }
    for (const AimedDeparture& s : m_aim.solutions) {
        if (!s.ok()) {
            lines << tr("%1: %2").arg(branchName(s.branch), model::reasonText(s.reason, m_units));
            continue;
        }
        lines << tr("%1: RAAN %2°, ignition u %3° (no J2: %4°, %5°; miss if J2 ignored %6°), T %7 h")
                     .arg(branchName(s.branch))
                     .arg(raDeg(s.orientation.raan), 0, 'f', 3)
                     .arg(raDeg(s.orientation.ignitionArgumentOfLatitude), 0, 'f', 3)
                     .arg(raDeg(s.noJ2.raan), 0, 'f', 3)
                     .arg(raDeg(s.noJ2.ignitionArgumentOfLatitude), 0, 'f', 3)
                     .arg(s.missIfJ2Ignored / kDegree, 0, 'f', 3)
                     .arg(s.flight.totalTime / constants::hour, 0, 'f', 2);
    }
    if (!m_aim.reason.empty())
        lines << model::reasonText(m_aim.reason, m_units);
    return lines.join(QLatin1Char('\n'));
}

QString DeparturePanel::branchesText() const
{
    if (!m_hasResult || !m_error.isEmpty() || refusesBoundTarget())
        return {};
    const QString speedUnit = QString::fromLatin1(unitName(m_units, Quantity::Speed));
    auto speed = [&](double v) { return QStringLiteral("%1 %2").arg(toDisplay(m_units, Quantity::Speed, v), 0, 'f', 2).arg(speedUnit); };
    QString html;
    for (const AimedDeparture& s : m_aim.solutions) {
        if (!s.ok())
            continue;
        html += tr("<p><b>%1</b>: gravity loss %2, Δv %3, T %4 h; after each burn:</p>")
                    .arg(branchName(s.branch), speed(s.flight.integratedLoss), speed(model::departureDeltaV(s.flight)))
                    .arg(s.flight.totalTime / constants::hour, 0, 'f', 2);
        html += tr("<table cellspacing=\"0\" cellpadding=\"2\"><tr><th>k</th><th>ignition (s)</th><th>Tb (s)</th>"
                   "<th>RAAN (°)</th><th>i (°)</th></tr>");
        for (const DepartureBurn& b : s.flight.burns)
            html += QStringLiteral("<tr><td>%1</td><td align=\"right\">%2</td><td align=\"right\">%3</td><td align=\"right\">%4</td>"
                                   "<td align=\"right\">%5</td></tr>")
                        .arg(b.index)
                        .arg(b.startTime, 0, 'f', 1)
                        .arg(b.burnTime, 0, 'f', 1)
                        .arg(raDeg(b.raan), 0, 'f', 3)
                        .arg(b.inclination / kDegree, 0, 'f', 3);
        html += QStringLiteral("</table>");
    }
    if (const std::optional<model::BranchSaving> saving = model::branchSaving(m_aim))
        html += tr("<p>The %1 branch costs less: %2 less gravity loss than the %3.</p>")
                    .arg(branchName(saving->cheaper), speed(saving->lossSaved), branchName(saving->dearer));
    return html;
}

void DeparturePanel::rebuild()
{
    m_status->setText(statusText());
    m_branches->setText(branchesText());
    m_plot->clearGraphs();
    m_plot->clearItems();
    m_zoom->clearGraphs();
    double zoomHalfWidth = 0.5; // deg of declination; widened to show the largest miss
    const QVector<double> targetRa{raDeg(m_settings.rightAscension)};
    const QVector<double> targetDec{m_settings.declination / kDegree};
    if (m_hasResult && m_error.isEmpty()) {
        for (const AimedDeparture& s : m_aim.solutions) {
            if (!s.ok())
                continue;
            const QColor color = branchColor(s.branch);
            // The parking plane, broken where RA wraps through 0/360 so no line crosses the map.
            QVector<double> ra, dec;
            double previous = std::numeric_limits<double>::quiet_NaN();
            for (const Eigen::Vector2d& p : planeTrack(m_settings.inclination, s.orientation.raan, 361)) {
                const double x = p.x() / kDegree;
                if (std::isfinite(previous) && std::abs(x - previous) > 180.0) {
                    ra << std::numeric_limits<double>::quiet_NaN();
                    dec << std::numeric_limits<double>::quiet_NaN();
                }
                ra << x;
                dec << p.y() / kDegree;
                previous = x;
            }
            QCPGraph* plane = m_plot->addGraph();
            plane->setName(tr("%1 plane, RAAN %2°").arg(branchName(s.branch)).arg(raDeg(s.orientation.raan), 0, 'f', 2));
            plane->setPen(QPen(color, 1.5));
            plane->setData(ra, dec, true);
            plane->setLineStyle(QCPGraph::lsLine);
            for (QCustomPlot* plot : {m_plot, m_zoom})
                addPoints(plot, tr("%1 achieved").arg(branchName(s.branch)), {raDeg(s.flight.rightAscension)},
                          {s.flight.declination / kDegree}, color, QCPScatterStyle::ssCircle, 20);
            if (std::isfinite(s.missIfJ2Ignored) && s.missIfJ2Ignored > 0.0) {
                const QString name =
                    tr("%1 no-J2 plan flown with J2: miss %2°").arg(branchName(s.branch)).arg(s.missIfJ2Ignored / kDegree, 0, 'f', 2);
                for (QCustomPlot* plot : {m_plot, m_zoom})
                    addPoints(plot, name, {rightAscensionOf(s.asymptoteIfJ2Ignored) / kDegree},
                              {declinationOf(s.asymptoteIfJ2Ignored) / kDegree}, color, QCPScatterStyle::ssCross, 10);
                zoomHalfWidth = std::max(zoomHalfWidth, 1.3 * s.missIfJ2Ignored / kDegree);
            }
            QVector<double> apseRa, apseDec;
            for (const DepartureBurn& b : s.flight.burns) {
                apseRa << raDeg(b.apseRightAscension);
                apseDec << b.apseDeclination / kDegree;
            }
            addPoints(m_plot, tr("%1 apse line, burns 1-%2").arg(branchName(s.branch)).arg(s.flight.burns.size()), apseRa, apseDec,
                      color, QCPScatterStyle::ssDiamond, 7);
        }
    }
    for (QCustomPlot* plot : {m_plot, m_zoom})
        addPoints(plot, tr("target asymptote"), targetRa, targetDec, QColor(20, 20, 20), QCPScatterStyle::ssStar, 16);
    // Points within 180 deg of the target's RA, so a target near RA 0 keeps its neighbours.
    for (int g = 0; g < m_zoom->graphCount(); ++g)
        for (auto it = m_zoom->graph(g)->data()->begin(); it != m_zoom->graph(g)->data()->end(); ++it)
            it->key = targetRa.front() + std::remainder(it->key - targetRa.front(), 360.0);
    // Equal angles on both axes near the target: RA spans 1/cos(DLA) times the Dec span.
    const double raHalfWidth = zoomHalfWidth / std::max(0.05, std::cos(m_settings.declination));
    m_zoom->xAxis->setRange(targetRa.front() - raHalfWidth, targetRa.front() + raHalfWidth);
    m_zoom->yAxis->setRange(targetDec.front() - zoomHalfWidth, targetDec.front() + zoomHalfWidth);
    queueReplot();
}

} // namespace perigee::widgets
