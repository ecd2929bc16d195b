#include "perigee/widgets/coppspanel.h"

#include "perigee/base/error.h"
#include "perigee/model/reasontext.h"
#include "perigee/widgets/plotstyle.h"

#include <qcustomplot.h>

#include <QButtonGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace perigee::widgets {

namespace {
constexpr int meterSamples = 200;
constexpr int playbackIntervalMs = 30;
constexpr int barScale = 1000; // progress bars count in thousandths of the initial value

QDoubleSpinBox* spin(double lo, double hi, int decimals)
{
    auto* box = new QDoubleSpinBox;
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setKeyboardTracking(false);
    box->setMinimumWidth(90);
    return box;
}
} // namespace

CoppsPanel::CoppsPanel(QWidget* parent) : PlotBase(parent), m_timer(new QTimer(this))
{
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);
    m_body = new QWidget;
    outer->addWidget(m_body);
    auto* layout = new QHBoxLayout(m_body);
    layout->setContentsMargins(0, 0, 0, 0);

    // Left column: inputs and results.
    auto* left = new QVBoxLayout;
    layout->addLayout(left, 0);
    left->addWidget(buildInputs());
    left->addWidget(buildResults());
    left->addStretch(1);

    // Right column: the meter.
    auto* right = new QVBoxLayout;
    layout->addLayout(right, 1);
    buildMeterPlot();
    right->addWidget(m_plot, 1);
    buildPlayback(right);
    connectControls();

    // A default case so the panel never starts empty: a 600 m/s burn at 1 m/s^2.
    m_input.velocityToBeGained = Eigen::Vector3d(600.0, 0.0, 0.0);
    m_input.bVector = Eigen::Vector3d(0.0, 0.6, 0.0);
    m_input.thrustAcceleration = 1.0;
    m_input.massTimeConstant = 7845.0;
    m_job.onResult([this](model::CoppsAnswer answer) { onAnswer(std::move(answer)); });
    recompute();
    rebuild();
}

QWidget* CoppsPanel::buildInputs()
{
    auto* inputs = new QGroupBox(tr("Inputs at ignition"));
    auto* grid = new QGridLayout(inputs);
    m_manualMode = new QRadioButton(tr("&Manual"));
    m_vehicleMode = new QRadioButton(tr("From the &vehicle, burn"));
    auto* modes = new QButtonGroup(this);
    modes->addButton(m_manualMode);
    modes->addButton(m_vehicleMode);
    m_manualMode->setChecked(true);
    m_burn = new QComboBox;
    m_burn->setEnabled(false);
    grid->addWidget(m_manualMode, 0, 0, 1, 2);
    grid->addWidget(m_vehicleMode, 1, 0, 1, 2);
    grid->addWidget(m_burn, 1, 2, 1, 2);
    grid->addWidget(new QLabel(QStringLiteral("x")), 2, 1, Qt::AlignHCenter);
    grid->addWidget(new QLabel(QStringLiteral("y")), 2, 2, Qt::AlignHCenter);
    grid->addWidget(new QLabel(QStringLiteral("z")), 2, 3, Qt::AlignHCenter);
    m_vgUnit = new QLabel;
    m_bUnit = new QLabel;
    grid->addWidget(m_vgUnit, 3, 0);
    grid->addWidget(m_bUnit, 4, 0);
    for (int i = 0; i < 3; ++i) {
        m_vg[i] = spin(-1.0e6, 1.0e6, 3);
        m_b[i] = spin(-1.0e4, 1.0e4, 6);
        grid->addWidget(m_vg[i], 3, 1 + i);
        grid->addWidget(m_b[i], 4, 1 + i);
    }
    for (int i = 0; i < 3; ++i) {
        m_vg[i]->setToolTip(tr("Velocity to be gained V_g at ignition (Copps 1965): the velocity still to add, by axis"));
        m_b[i]->setToolTip(tr("b = dV_g/dt of a coasting vehicle (Copps' b vector): how V_g turns under gravity, by axis"));
    }
    m_tau = spin(0.0, 1.0e8, 2);
    m_aT = spin(0.0, 1.0e4, 6);
    m_aTUnit = new QLabel;
    m_tau->setToolTip(tr("Mass time constant \u03C4 = m/|dm/dt| at ignition: the time to burn the whole vehicle"));
    m_aT->setToolTip(tr("Thrust acceleration a_T = F/m at ignition"));
    grid->addWidget(new QLabel(tr("τ = m/|ṁ| (s)")), 5, 0);
    grid->addWidget(m_tau, 5, 1);
    grid->addWidget(m_aTUnit, 6, 0);
    grid->addWidget(m_aT, 6, 1);
    return inputs;
}

QWidget* CoppsPanel::buildResults()
{
    auto* results = new QGroupBox(tr("Time of burn and Δv"));
    auto* form = new QFormLayout(results);
    m_estimateLabel = new QLabel;
    m_integratedLabel = new QLabel;
    m_usableLabel = new QLabel;
    m_usableLabel->setWordWrap(true);
    for (QLabel* l : {m_estimateLabel, m_integratedLabel, m_usableLabel})
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(tr("Copps estimate:"), m_estimateLabel);
    form->addRow(tr("Integrated burn:"), m_integratedLabel);
    form->addRow(tr("Data usable (V3):"), m_usableLabel);
    return results;
}

void CoppsPanel::buildMeterPlot()
{
    m_plot = new QCustomPlot;
    m_plot->setObjectName(QStringLiteral("coppsMeterPlot"));
    m_plot->setMinimumSize(320, 220);
    plotstyle::applyBaseStyle(m_plot);
    plotstyle::setTitle(m_plot, tr("Δv-remaining meter"));
    m_plot->yAxis2->setVisible(true);
    m_plot->yAxis2->setTickLabelFont(plotstyle::baseFont());
    m_plot->yAxis2->setLabelFont(plotstyle::labelFont());
    m_plot->legend->setVisible(true);
    m_cursor = new QCPItemStraightLine(m_plot);
    m_cursor->setPen(QPen(QColor(200, 0, 0), 1.2));
    m_cursor->setClipAxisRect(m_plot->axisRect());
    // The estimate sits on the truth at this scale: below the meter, its error against the
    // truth on its own axes (the same time axis), then the legend under both.
    plotstyle::placeLegendOutside(m_plot, Qt::BottomEdge);
    m_errorRect = new QCPAxisRect(m_plot);
    m_plot->plotLayout()->insertRow(2);
    m_plot->plotLayout()->addElement(2, 0, m_errorRect);
    m_plot->plotLayout()->setRowStretchFactor(1, 2.0);
    m_plot->plotLayout()->setRowStretchFactor(2, 1.0);
    m_errorRect->axis(QCPAxis::atRight)->setVisible(true);
    auto* margins = new QCPMarginGroup(m_plot);
    m_plot->axisRect()->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    m_errorRect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    for (QCPAxis* axis : m_errorRect->axes()) {
        axis->setTickLabelFont(plotstyle::baseFont());
        axis->setLabelFont(plotstyle::labelFont());
        axis->grid()->setPen(QPen(QColor(220, 220, 220), 0, Qt::DotLine));
    }
    connect(m_plot->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), m_errorRect->axis(QCPAxis::atBottom),
            qOverload<const QCPRange&>(&QCPAxis::setRange));
    m_plot->setToolTip(tr("Top: \u0394v remaining and time to go, the Copps estimate (dashed, dotted) against the "
                          "integrated truth (solid), over the burn. Bottom: estimate minus truth. The red line is the "
                          "playback time."));
}

void CoppsPanel::buildPlayback(QVBoxLayout* column)
{
    auto* controls = new QHBoxLayout;
    m_play = new QPushButton(tr("&Play"));
    m_play->setCheckable(true);
    m_scrub = new QSlider(Qt::Horizontal);
    m_scrub->setRange(0, 0);
    m_play->setToolTip(tr("Play the burn: the meter's cursor and the bars move through it"));
    m_scrub->setToolTip(tr("Time since ignition shown by the cursor and the bars"));
    controls->addWidget(m_play);
    controls->addWidget(m_scrub, 1);
    column->addLayout(controls);
    auto* bars = new QGridLayout;
    m_estimateBar = new QProgressBar;
    m_truthBar = new QProgressBar;
    for (QProgressBar* bar : {m_estimateBar, m_truthBar}) {
        bar->setRange(0, barScale);
        bar->setTextVisible(false);
    }
    bars->addWidget(new QLabel(tr("Estimate")), 0, 0);
    bars->addWidget(m_estimateBar, 0, 1);
    bars->addWidget(new QLabel(tr("Truth")), 1, 0);
    bars->addWidget(m_truthBar, 1, 1);
    m_meterLabel = new QLabel;
    m_meterLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    bars->addWidget(m_meterLabel, 0, 2, 2, 1);
    bars->setColumnStretch(1, 1);
    column->addLayout(bars);
}

void CoppsPanel::connectControls()
{
    m_timer->setInterval(playbackIntervalMs);
    connect(m_timer, &QTimer::timeout, this, &CoppsPanel::advance);
    connect(m_play, &QPushButton::toggled, this, [this](bool on) { on ? play() : pause(); });
    connect(m_scrub, &QSlider::valueChanged, this, [this](int v) {
        if (!m_updating)
            setPlaybackIndex(v);
    });
    auto edited = [this]() {
        if (m_updating)
            return;
        readSpinBoxes();
        m_fromVehicle = false;
        m_updating = true;
        m_manualMode->setChecked(true);
        m_burn->setEnabled(false);
        m_updating = false;
        recompute();
        refresh();
        emit inputEdited();
    };
    for (QDoubleSpinBox* box : {m_vg[0], m_vg[1], m_vg[2], m_b[0], m_b[1], m_b[2], m_tau, m_aT})
        connect(box, &QDoubleSpinBox::valueChanged, this, edited);
    connect(m_vehicleMode, &QRadioButton::toggled, this, [this](bool on) {
        if (m_updating)
            return;
        m_burn->setEnabled(on && m_hasVehicle);
        if (on && m_hasVehicle) {
            setVehicleDefaults(m_problem, m_schedule, m_burnNumber);
            emit inputEdited();
        } else if (!on) {
            m_fromVehicle = false;
        }
    });
    connect(m_burn, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (m_updating || index < 0 || !m_hasVehicle)
            return;
        setVehicleDefaults(m_problem, m_schedule, index + 1);
        emit inputEdited();
    });
}

CoppsPanel::~CoppsPanel() = default;

QList<QWidget*> CoppsPanel::dimTargets() const { return {m_body}; }

void CoppsPanel::setInput(const CoppsInput& input, UnitSystem units)
{
    m_input = input;
    m_units = units;
    m_fromVehicle = false;
    recompute();
    refresh();
}

void CoppsPanel::setVehicleDefaults(const EscapeProblem& problem, const Schedule& schedule, int burnNumber)
{
    m_problem = problem;
    m_schedule = schedule;
    m_hasVehicle = !schedule.burns.empty();
    if (!m_hasVehicle)
        return;
    m_burnNumber = std::clamp(burnNumber, 1, schedule.burnCount());
    m_input = coppsInputForBurn(problem, schedule, m_burnNumber);
    m_fromVehicle = true;
    recompute();
    refresh();
}

void CoppsPanel::setSchedule(const EscapeProblem& problem, const Schedule& schedule, int burnNumber, UnitSystem units)
{
    m_units = units;
    if (m_fromVehicle || !m_hasVehicle) {
        setVehicleDefaults(problem, schedule, burnNumber);
        if (m_hasVehicle)
            return;
    }
    m_problem = problem;
    m_schedule = schedule;
    m_hasVehicle = !schedule.burns.empty();
    m_burnNumber = m_hasVehicle ? std::clamp(burnNumber, 1, schedule.burnCount()) : 1;
    refresh();
}

void CoppsPanel::clearVehicle()
{
    if (!m_fromVehicle || !m_hasVehicle)
        return;
    m_job.cancel();
    m_hasVehicle = false;
    m_schedule = {};
    m_inputError.clear();
    m_estimate = {};
    m_integrated = {};
    m_meter.clear();
    refresh();
}

void CoppsPanel::recompute()
{
    m_inputError.clear();
    try {
        m_input.validate();
    } catch (const Error& e) {
        m_job.cancel();
        onAnswer({e.message(), {}, {}, {}});
        return;
    }
    m_job.run([input = m_input](QPromise<model::CoppsAnswer>& promise) { promise.addResult(model::computeCopps(input, meterSamples)); });
}

void CoppsPanel::onAnswer(model::CoppsAnswer answer)
{
    m_inputError = model::reasonText(answer.error, m_units);
    m_estimate = answer.estimate;
    m_integrated = answer.integrated;
    m_meter = std::move(answer.meter);
    m_playback = m_meter.empty() ? 0 : std::min(m_playback, static_cast<int>(m_meter.size()) - 1);
    refresh();
}

void CoppsPanel::writeSpinBoxes()
{
    const UnitSystem u = m_units;
    m_updating = true;
    for (int i = 0; i < 3; ++i) {
        m_vg[i]->setValue(toDisplay(u, Quantity::Speed, m_input.velocityToBeGained[i]));
        m_b[i]->setValue(toDisplay(u, Quantity::Acceleration, m_input.bVector[i]));
    }
    m_tau->setValue(m_input.massTimeConstant);
    m_aT->setValue(toDisplay(u, Quantity::Acceleration, m_input.thrustAcceleration));
    m_manualMode->setChecked(!m_fromVehicle);
    m_vehicleMode->setChecked(m_fromVehicle);
    m_vehicleMode->setEnabled(m_hasVehicle);
    m_burn->clear();
    for (int k = 1; k <= m_schedule.burnCount(); ++k)
        m_burn->addItem(tr("%1 of %2").arg(k).arg(m_schedule.burnCount()));
    m_burn->setCurrentIndex(m_hasVehicle ? m_burnNumber - 1 : -1);
    m_burn->setEnabled(m_fromVehicle && m_hasVehicle);
    m_updating = false;
}

void CoppsPanel::readSpinBoxes()
{
    const UnitSystem u = m_units;
    for (int i = 0; i < 3; ++i) {
        m_input.velocityToBeGained[i] = fromDisplay(u, Quantity::Speed, m_vg[i]->value());
        m_input.bVector[i] = fromDisplay(u, Quantity::Acceleration, m_b[i]->value());
    }
    m_input.massTimeConstant = m_tau->value();
    m_input.thrustAcceleration = fromDisplay(u, Quantity::Acceleration, m_aT->value());
}

QString CoppsPanel::estimateText() const { return m_estimateLabel->text(); }
QString CoppsPanel::integratedText() const { return m_integratedLabel->text(); }
QString CoppsPanel::usableText() const { return m_usableLabel->text(); }
QString CoppsPanel::meterText() const { return m_meterLabel->text(); }

void CoppsPanel::rebuild()
{
    showInputsAndResults();
    drawMeter();
    m_updating = true;
    m_scrub->setRange(0, std::max(0, static_cast<int>(m_meter.size()) - 1));
    m_scrub->setValue(m_playback);
    m_scrub->setEnabled(!m_meter.empty());
    m_play->setEnabled(!m_meter.empty());
    m_updating = false;
    updateMeterReadout();
}

void CoppsPanel::showInputsAndResults()
{
    const UnitSystem u = m_units;
    const QString speedUnit = QString::fromUtf8(unitName(u, Quantity::Speed));
    const QString accelUnit = QString::fromUtf8(unitName(u, Quantity::Acceleration));
    m_vgUnit->setText(tr("V_g (%1)").arg(speedUnit));
    m_bUnit->setText(tr("b (%1)").arg(accelUnit));
    m_aTUnit->setText(tr("a_T (%1)").arg(accelUnit));
    writeSpinBoxes();

    using plotstyle::number;
    using plotstyle::quantity;
    if (!m_inputError.isEmpty()) {
        m_estimateLabel->setText(QStringLiteral("–"));
        m_integratedLabel->setText(QStringLiteral("–"));
        m_usableLabel->setText(tr("Invalid input: %1").arg(m_inputError));
    } else {
        m_estimateLabel->setText(m_estimate.usable ? tr("%1 s, Δv %2").arg(number(m_estimate.burnTime, 3), quantity(m_estimate.deltaV, u, Quantity::Speed, 2))
                                                   : QStringLiteral("–"));
        m_integratedLabel->setText(m_integrated.completed
                                       ? tr("%1 s, Δv %2").arg(number(m_integrated.burnTime, 3), quantity(m_integrated.deltaV, u, Quantity::Speed, 2))
                                       : tr("no burn: %1").arg(model::reasonText(m_integrated.reason, u)));
        m_usableLabel->setText(m_estimate.usable ? tr("yes") : tr("no: %1").arg(model::reasonText(m_estimate.reason, u)));
    }
    m_usableLabel->setStyleSheet(m_inputError.isEmpty() && m_estimate.usable ? QString() : QStringLiteral("color: #8a1c12;"));
}

void CoppsPanel::drawMeter()
{
    const UnitSystem u = m_units;
    m_plot->clearPlottables();
    const double speed = unitFactor(u, Quantity::Speed);
    // The time axis is labelled once, under the error axes that share it.
    m_plot->xAxis->setLabel(QString());
    m_plot->yAxis->setLabel(plotstyle::axisLabel(tr("Δv to go"), u, Quantity::Speed));
    m_plot->yAxis2->setLabel(plotstyle::axisLabel(tr("t_go"), u, Quantity::Time));
    QVector<double> t, dvTrue, dvEst, tgoTrue, tgoEst;
    for (const MeterSample& s : m_meter) {
        t.append(s.time);
        dvTrue.append(s.trueDeltaV / speed);
        dvEst.append(s.estimatedDeltaV / speed);
        tgoTrue.append(s.trueTimeToGo);
        tgoEst.append(s.estimatedTimeToGo);
    }
    auto add = [&](QCPAxis* y, const QVector<double>& values, const QPen& pen, const QString& name) {
        QCPGraph* g = m_plot->addGraph(y->axisRect()->axis(QCPAxis::atBottom), y);
        g->setPen(pen);
        g->setName(name);
        g->setData(t, values, true);
        return g;
    };
    add(m_plot->yAxis, dvTrue, QPen(plotstyle::seriesColor(0), 2.4), tr("Δv to go, truth"));
    add(m_plot->yAxis, dvEst, QPen(plotstyle::seriesColor(1), 1.6, Qt::DashLine), tr("Δv to go, estimate"));
    add(m_plot->yAxis2, tgoTrue, QPen(plotstyle::seriesColor(4), 1.4), tr("t_go, truth"));
    add(m_plot->yAxis2, tgoEst, QPen(plotstyle::seriesColor(2), 1.2, Qt::DotLine), tr("t_go, estimate"));
    QCPAxis* errorX = m_errorRect->axis(QCPAxis::atBottom);
    QCPAxis* errorDv = m_errorRect->axis(QCPAxis::atLeft);
    QCPAxis* errorTime = m_errorRect->axis(QCPAxis::atRight);
    errorX->setLabel(plotstyle::axisLabel(tr("Time since ignition"), u, Quantity::Time));
    errorDv->setLabel(plotstyle::axisLabel(tr("\u0394v error"), u, Quantity::Speed));
    errorTime->setLabel(plotstyle::axisLabel(tr("t_go error"), u, Quantity::Time));
    for (QCPAxis* axis : {m_plot->yAxis, m_plot->yAxis2, errorDv, errorTime})
        axis->ticker()->setTickCount(3);
    QVector<double> dvError, tgoError;
    for (int i = 0; i < t.size(); ++i) {
        dvError.append(dvEst[i] - dvTrue[i]);
        tgoError.append(tgoEst[i] - tgoTrue[i]);
    }
    m_dvError = add(errorDv, dvError, QPen(plotstyle::seriesColor(1), 1.6), tr("\u0394v error (est. \u2212 truth)"));
    m_timeError = add(errorTime, tgoError, QPen(plotstyle::seriesColor(2), 1.4, Qt::DashDotLine),
                      tr("t_go error"));
    auto symmetric = [](QCPAxis* axis, const QVector<double>& values) {
        double top = 0.0;
        for (double v : values)
            if (std::isfinite(v))
                top = std::max(top, std::abs(v));
        axis->setRange(-1.1 * (top > 0 ? top : 1.0), 1.1 * (top > 0 ? top : 1.0));
    };
    symmetric(errorDv, dvError);
    symmetric(errorTime, tgoError);
    if (m_meter.empty()) {
        // Nothing to show: the same empty frame whatever was shown before.
        m_plot->xAxis->setRange(0.0, 1.0);
        m_plot->yAxis->setRange(0.0, 1.0);
        m_plot->yAxis2->setRange(0.0, 1.0);
    } else {
        m_plot->xAxis->setRange(0.0, std::max(m_meter.back().time, 1e-9));
        double top = 0.0, topTime = 0.0;
        for (int i = 0; i < t.size(); ++i) {
            top = std::max({top, dvTrue[i], dvEst[i]});
            topTime = std::max({topTime, tgoTrue[i], tgoEst[i]});
        }
        m_plot->yAxis->setRange(0.0, top > 0 ? top * 1.08 : 1.0);
        m_plot->yAxis2->setRange(0.0, topTime > 0 ? topTime * 1.08 : 1.0);
    }
    m_plot->legend->setVisible(!m_meter.empty());
    m_errorRect->setVisible(!m_meter.empty());
    m_plot->legend->setWrap(3);
    m_plot->legend->setFillOrder(QCPLegend::foColumnsFirst, true);
}

void CoppsPanel::updateMeterReadout()
{
    if (m_meter.empty()) {
        m_cursor->setVisible(false);
        m_estimateBar->setValue(0);
        m_truthBar->setValue(0);
        m_meterLabel->setText(QStringLiteral("–"));
        return;
    }
    const MeterSample& s = m_meter[static_cast<std::size_t>(m_playback)];
    const MeterSample& first = m_meter.front();
    const double full = std::max({first.trueDeltaV, first.estimatedDeltaV, 1e-12});
    m_cursor->setVisible(true);
    m_cursor->point1->setCoords(s.time, 0.0);
    m_cursor->point2->setCoords(s.time, 1.0);
    m_estimateBar->setValue(static_cast<int>(std::lround(barScale * std::clamp(s.estimatedDeltaV / full, 0.0, 1.0))));
    m_truthBar->setValue(static_cast<int>(std::lround(barScale * std::clamp(s.trueDeltaV / full, 0.0, 1.0))));
    const UnitSystem u = m_units;
    m_meterLabel->setText(tr("t = %1 s\nΔv to go: %2 (truth %3)\ntime to go: %4 s (truth %5 s)")
                              .arg(plotstyle::number(s.time, 2),
                                   plotstyle::quantity(s.estimatedDeltaV, u, Quantity::Speed, 2),
                                   plotstyle::quantity(s.trueDeltaV, u, Quantity::Speed, 2),
                                   plotstyle::number(s.estimatedTimeToGo, 2), plotstyle::number(s.trueTimeToGo, 2)));
}

void CoppsPanel::play()
{
    if (m_meter.empty())
        return;
    if (m_playback >= static_cast<int>(m_meter.size()) - 1)
        setPlaybackIndex(0);
    m_timer->start();
    m_updating = true;
    m_play->setChecked(true);
    m_play->setText(tr("&Pause"));
    m_updating = false;
}

void CoppsPanel::pause()
{
    m_timer->stop();
    m_updating = true;
    m_play->setChecked(false);
    m_play->setText(tr("&Play"));
    m_updating = false;
}

bool CoppsPanel::isPlaying() const { return m_timer->isActive(); }

void CoppsPanel::advance()
{
    if (m_playback >= static_cast<int>(m_meter.size()) - 1) {
        pause();
        return;
    }
    setPlaybackIndex(m_playback + 1);
}

void CoppsPanel::setPlaybackIndex(int sample)
{
    if (m_meter.empty())
        return;
    m_playback = std::clamp(sample, 0, static_cast<int>(m_meter.size()) - 1);
    m_updating = true;
    m_scrub->setValue(m_playback);
    m_updating = false;
    updateMeterReadout();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace perigee::widgets
