#include "perigee/widgets/parameterpanel.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/base/units.h"
#include "perigee/singleton/opening.h"
#include "perigee/widgets/targettext.h"

#include <QComboBox>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QStyle>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace perigee::widgets {

namespace {
constexpr int sliderSteps = 10000;

// SI ranges of the sliders (the spin boxes accept the same range, extended to hold any
// valid loaded value).
constexpr double altitudeMin = 10.0e3, altitudeMax = 1.0e8;     // m
constexpr double thrustToWeightMin = 1.0e-3, thrustToWeightMax = 10.0;
constexpr double ispMin = 100.0, ispMax = 1.0e4;                // s
constexpr double vinfMin = 0.0, vinfMax = 15000.0;              // m/s
constexpr double lambdaMin = -20000.0, lambdaMax = 20000.0;     // m
constexpr double transferTimeMin = 0.5 * constants::hour, transferTimeMax = 2000.0 * constants::hour; // s
} // namespace

LinkedParameter::LinkedParameter(const QString& name, bool logarithmic, int decimals, QWidget* parent)
    : QWidget(parent), m_label(new QLabel(name, this)), m_slider(new QSlider(Qt::Horizontal, this)),
      m_spin(new QDoubleSpinBox(this)), m_log(logarithmic)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 2, 0, 2);
    layout->setSpacing(1);
    layout->addWidget(m_label);
    auto* row = new QHBoxLayout;
    row->addWidget(m_slider, 1);
    row->addWidget(m_spin);
    layout->addLayout(row);
    m_slider->setRange(0, sliderSteps);
    m_slider->setPageStep(sliderSteps / 20);
    m_slider->setSingleStep(sliderSteps / 1000); // arrow keys: 1/1000 of the span
    m_spin->setDecimals(decimals);
    // Typed text commits on Enter or focus-out: a half-typed 1600 of 16000 is never a setting.
    m_spin->setKeyboardTracking(false);
    m_spin->setMinimumWidth(110);
    m_spin->setAlignment(Qt::AlignRight);
    m_label->setBuddy(m_spin);
    m_slider->installEventFilter(this);
    m_spin->installEventFilter(this);

    connect(m_slider, &QSlider::sliderPressed, this, [this] { ++m_gesture; });
    connect(m_slider, &QSlider::valueChanged, this, [this](int position) {
        if (!m_slider->isSliderDown())
            nextGestureUnlessContinued();
        const double v = fromSlider(position);
        {
            const QSignalBlocker block(m_spin);
            m_spin->setValue(v);
            // The shown decimals must not round the slider's end (e.g. the fold) out of its range.
            const double unit = std::pow(10.0, -m_spin->decimals());
            if (m_spin->value() < m_lo && m_lo <= m_hi)
                m_spin->setValue(m_spin->value() + unit);
            else if (m_spin->value() > m_hi && m_lo <= m_hi)
                m_spin->setValue(m_spin->value() - unit);
        }
        emit valueEdited(m_spin->value());
    });
    // A typed value is a gesture of its own; arrow steps in a run merge like slider steps.
    if (auto* line = m_spin->findChild<QLineEdit*>())
        connect(line, &QLineEdit::textEdited, this, [this] { m_typed = true; });
    connect(m_spin, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (m_typed) {
            ++m_gesture;
            m_typed = false;
            m_sinceStep.invalidate();
        } else {
            nextGestureUnlessContinued();
        }
        {
            const QSignalBlocker block(m_slider);
            m_slider->setValue(toSlider(v));
        }
        emit valueEdited(v);
    });
}

void LinkedParameter::nextGestureUnlessContinued()
{
    constexpr qint64 pauseMs = 700; // longer than keyboard auto-repeat's first delay
    if (!m_sinceStep.isValid() || m_sinceStep.elapsed() > pauseMs)
        ++m_gesture;
    m_sinceStep.start();
}

bool LinkedParameter::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_slider && event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        const bool shift = key->modifiers() & Qt::ShiftModifier;
        const int k = key->key();
        if (shift && (k == Qt::Key_Left || k == Qt::Key_Right || k == Qt::Key_Up || k == Qt::Key_Down)) {
            const int step = std::max(1, static_cast<int>(std::lround(m_slider->singleStep() / fineFactor)));
            m_slider->setValue(m_slider->value() + ((k == Qt::Key_Right || k == Qt::Key_Up) ? step : -step));
            return true;
        }
    } else if (watched == m_spin && event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        const int k = key->key();
        if ((key->modifiers() & Qt::ShiftModifier) && (k == Qt::Key_Up || k == Qt::Key_Down) && !m_spin->isReadOnly()) {
            const double step = m_spin->singleStep() / fineFactor;
            m_spin->setValue(m_spin->value() + (k == Qt::Key_Up ? step : -step));
            return true;
        }
    } else if (watched == m_slider && event->type() == QEvent::MouseButtonPress) {
        m_relativeDrag = false;
        m_anchorX = static_cast<QMouseEvent*>(event)->position().x();
        m_anchorFresh = true; // a Shift drag from the press counts its first pixels too
    } else if (watched == m_slider && event->type() == QEvent::MouseMove) {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (!(mouse->buttons() & Qt::LeftButton) || !m_slider->isEnabled())
            return false;
        const double scale = (mouse->modifiers() & Qt::ShiftModifier) ? 1.0 / fineFactor : 1.0;
        const bool fresh = m_anchorFresh;
        m_anchorFresh = false;
        if (!m_relativeDrag && scale == 1.0)
            return false; // QSlider's own drag: the handle under the mouse
        const double x = mouse->position().x();
        if (!m_relativeDrag || scale != m_dragScale) {
            // Shift pressed (or released) mid-drag: continue from here at the new rate.
            if (!m_slider->isSliderDown())
                m_slider->setSliderDown(true); // a drag in progress: one gesture until release
            m_relativeDrag = true;
            if (!fresh)
                m_anchorX = x;
            m_anchorPosition = m_slider->sliderPosition();
            m_dragScale = scale;
        }
        const int handle = m_slider->style()->pixelMetric(QStyle::PM_SliderLength, nullptr, m_slider);
        const double groove = std::max(1, m_slider->width() - handle);
        const double perPixel = (m_slider->maximum() - m_slider->minimum()) / groove;
        m_slider->setSliderPosition(m_anchorPosition + static_cast<int>(std::lround((x - m_anchorX) * perPixel * scale)));
        return true;
    } else if (watched == m_slider && event->type() == QEvent::MouseButtonRelease && m_relativeDrag) {
        m_relativeDrag = false;
        m_slider->setSliderDown(false);
        return false;
    }
    return QWidget::eventFilter(watched, event);
}

void LinkedParameter::setRange(double minimum, double maximum, double typedMinimum, double typedMaximum)
{
    const double spinMin = std::isfinite(typedMinimum) ? std::min(typedMinimum, minimum) : minimum;
    const double spinMax = std::isfinite(typedMaximum) ? std::max(typedMaximum, maximum) : maximum;
    if (m_lo == minimum && m_hi == maximum && m_spin->minimum() == spinMin && m_spin->maximum() == spinMax)
        return; // unchanged: leave the text (and a typing user's cursor) alone
    const QSignalBlocker a(m_spin);
    const QSignalBlocker b(m_slider);
    const double current = m_spin->value();
    m_lo = minimum;
    m_hi = maximum;
    m_spin->setRange(spinMin, spinMax);
    const double span = maximum - minimum;
    // Arrow keys and the slider's single step move 1/1000 of the slider's span (a fine step;
    // Page Up/Down move 1/20).
    m_spin->setSingleStep(m_log ? std::pow(10.0, std::floor(std::log10(std::max(minimum, 1e-12))))
                                : (m_spin->decimals() == 0 ? 1.0 : span / 1000.0));
    m_spin->setValue(current);
    updateSliderRange();
    m_slider->setValue(toSlider(m_spin->value()));
}

void LinkedParameter::updateSliderRange()
{
    const QSignalBlocker b(m_slider);
    if (m_integer) {
        const int count = std::max(1, static_cast<int>(std::lround(m_hi - m_lo)));
        m_slider->setRange(0, count);
        m_slider->setSingleStep(1);
        m_slider->setPageStep(std::max(1, count / 10));
    } else {
        m_slider->setRange(0, sliderSteps);
        m_slider->setSingleStep(sliderSteps / 1000);
        m_slider->setPageStep(sliderSteps / 20);
    }
}

void LinkedParameter::setLogarithmic(bool logarithmic)
{
    if (m_log == logarithmic)
        return;
    m_log = logarithmic;
    const QSignalBlocker b(m_slider);
    m_slider->setValue(toSlider(m_spin->value()));
}

void LinkedParameter::setFinePoints(std::vector<double> points)
{
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points == m_fine)
        return;
    m_fine = std::move(points);
    const QSignalBlocker b(m_slider);
    m_slider->setValue(toSlider(m_spin->value()));
}

void LinkedParameter::setIntegerSteps(bool integer)
{
    if (m_integer == integer)
        return;
    m_integer = integer;
    updateSliderRange();
    const QSignalBlocker b(m_slider);
    m_slider->setValue(toSlider(m_spin->value()));
}

void LinkedParameter::setSuffix(const QString& unit)
{
    const QString suffix = unit.isEmpty() ? QString() : QLatin1Char(' ') + unit;
    if (m_spin->suffix() != suffix) // setSuffix rewrites the text, as setRange does
        m_spin->setSuffix(suffix);
}

void LinkedParameter::setLabel(const QString& text) { m_label->setText(text); }

void LinkedParameter::setDecimals(int decimals)
{
    if (m_spin->decimals() == decimals)
        return;
    const QSignalBlocker a(m_spin);
    const QSignalBlocker b(m_slider);
    m_spin->setDecimals(decimals);
}

void LinkedParameter::setValue(double value)
{
    const QSignalBlocker a(m_spin);
    const QSignalBlocker b(m_slider);
    if (value < m_spin->minimum())
        m_spin->setMinimum(value);
    if (value > m_spin->maximum())
        m_spin->setMaximum(value);
    if (value < m_lo || value > m_hi) {
        m_lo = std::min(m_lo, value);
        m_hi = std::max(m_hi, value);
        updateSliderRange();
    }
    // Leave the text alone while it already says this value: rewriting it would move the
    // cursor under a user who is typing.
    const double step = std::pow(10.0, -m_spin->decimals());
    if (std::fabs(m_spin->value() - value) > 0.5 * step)
        m_spin->setValue(value);
    m_slider->setValue(toSlider(value));
}

double LinkedParameter::value() const { return m_spin->value(); }

namespace {
// The pieces of a fine scale: the range's ends and the fine points strictly inside it.
std::vector<double> fineBreaks(double lo, double hi, const std::vector<double>& fine)
{
    std::vector<double> breaks{lo};
    for (double p : fine)
        if (p > lo && p < hi)
            breaks.push_back(p);
    breaks.push_back(hi);
    return breaks;
}
} // namespace

int LinkedParameter::toSlider(double value) const
{
    const double lo = m_lo;
    const double hi = m_hi;
    if (!(hi > lo))
        return 0;
    const int steps = m_slider->maximum();
    if (m_integer)
        return std::clamp(static_cast<int>(std::lround(value - lo)), 0, steps);
    double t = 0.0;
    if (m_log && lo > 0.0) {
        t = std::log(std::max(value, lo) / lo) / std::log(hi / lo);
    } else if (!m_fine.empty()) {
        // Inverse of fromSlider's half cosine within the piece holding the value.
        const std::vector<double> b = fineBreaks(lo, hi, m_fine);
        const auto pieces = static_cast<int>(b.size()) - 1;
        const double v = std::clamp(value, lo, hi);
        int j = 0;
        while (j + 1 < pieces && v > b[static_cast<std::size_t>(j + 1)])
            ++j;
        const double a = b[static_cast<std::size_t>(j)], c = b[static_cast<std::size_t>(j + 1)];
        const double s = std::clamp((v - a) / (c - a), 0.0, 1.0);
        t = (j + std::acos(1.0 - 2.0 * s) / std::numbers::pi) / pieces;
    } else {
        t = (value - lo) / (hi - lo);
    }
    return static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * steps));
}

double LinkedParameter::fromSlider(int position) const
{
    const double lo = m_lo;
    const double hi = m_hi;
    if (m_integer)
        return std::min(hi, lo + position);
    const double t = static_cast<double>(position) / std::max(1, m_slider->maximum());
    if (m_log && lo > 0.0)
        return lo * std::pow(hi / lo, t);
    if (!m_fine.empty() && hi > lo) {
        // Each piece gets an equal share of the travel, mapped by (1 - cos(pi u)) / 2: the value
        // moves least per pixel at the piece's ends (the fine points), most in its middle.
        const std::vector<double> b = fineBreaks(lo, hi, m_fine);
        const auto pieces = static_cast<int>(b.size()) - 1;
        const int j = std::clamp(static_cast<int>(std::floor(t * pieces)), 0, pieces - 1);
        const double u = t * pieces - j;
        const double a = b[static_cast<std::size_t>(j)], c = b[static_cast<std::size_t>(j + 1)];
        if (u <= 0.0)
            return a;
        if (u >= 1.0)
            return c;
        return a + 0.5 * (1.0 - std::cos(std::numbers::pi * u)) * (c - a);
    }
    return lo + t * (hi - lo);
}

ParameterPanel::ParameterPanel(WorkbenchModel* model, QWidget* parent)
    : QWidget(parent), m_model(model), m_body(new QComboBox(this)), m_targetKind(new QComboBox(this)),
      m_altitude(new LinkedParameter(tr("Parking altitude"), true, 1, this)),
      m_thrustToWeight(new LinkedParameter(tr("Thrust-to-weight F/W"), true, 4, this)),
      m_isp(new LinkedParameter(tr("Specific impulse Isp"), true, 1, this)),
      m_vinf(new LinkedParameter(tr("Excess speed V\u221E"), false, 1, this)),
      m_burns(new LinkedParameter(tr("Burns N"), false, 0, this)), m_burnsInfo(new QLabel(this)),
      m_mode(new QComboBox(this)), m_lambda(new LinkedParameter(tr("Multiplier \u03BB"), false, 0, this)),
      m_transferTime(new LinkedParameter(tr("Required transfer time T_s"), true, 2, this)),
      m_units(new QComboBox(this)), m_steering(new QComboBox(this)), m_tradeoffPoints(new QSpinBox(this)),
      m_tradeoffMin(new QSpinBox(this)), m_tradeoffMax(new QSpinBox(this))
{
    setObjectName(QStringLiteral("parameterPanel"));
    for (const auto& body : centralBodies())
        m_body->addItem(QString::fromStdString(body.name), QString::fromStdString(body.key));
    m_targetKind->addItem(tr("Excess speed V\u221E"), static_cast<int>(io::TargetKind::Vinf));
    m_targetKind->addItem(tr("Energy C3"), static_cast<int>(io::TargetKind::C3));
    m_targetKind->addItem(tr("Apogee altitude (bound)"), static_cast<int>(io::TargetKind::Apogee));
    m_targetKind->setObjectName(QStringLiteral("targetKind"));
    m_targetKind->setToolTip(tr("How the target orbit is given: the excess speed V\u221E of an escape, its energy "
                                "C3 = V\u221E\u00B2 (negative for a bound ellipse), or a bound ellipse's apogee altitude "
                                "(perigee at the parking orbit)."));
    m_mode->addItem(tr("Time-open (\u03BB = 0)"), static_cast<int>(ScheduleMode::TimeOpen));
    m_mode->addItem(tr("Fixed \u03BB"), static_cast<int>(ScheduleMode::FixedLambda));
    m_mode->addItem(tr("Required transfer time (solve \u03BB)"), static_cast<int>(ScheduleMode::FixedTransferTime));
    m_units->addItem(tr("SI (m/s, km, h)"), static_cast<int>(UnitSystem::SI));
    m_units->addItem(tr("Thesis (ft/s, mi, h)"), static_cast<int>(UnitSystem::Thesis));
    m_steering->addItem(tr("Primer vector"), static_cast<int>(SteeringLaw::Primer));
    m_steering->addItem(tr("Tangent"), static_cast<int>(SteeringLaw::Tangent));
    m_steering->addItem(tr("Inertial"), static_cast<int>(SteeringLaw::Inertial));
    m_tradeoffPoints->setRange(8, 400);
    m_tradeoffPoints->setSuffix(tr(" points/curve"));
    m_burnsInfo->setWordWrap(true);
    m_burnsInfo->setObjectName(QStringLiteral("burnsInfo"));
    for (auto* p : {m_altitude, m_thrustToWeight, m_isp, m_vinf, m_burns, m_lambda, m_transferTime})
        p->spinBox()->setObjectName(QStringLiteral("spin"));
    const auto tip = [this](LinkedParameter* p, const QString& text) {
        const QString fine = tr("Arrow keys step 1/1000 of the slider, Page Up/Down 1/20; hold Shift to drag or step "
                                "%1× finer. Typed values apply on Enter.").arg(LinkedParameter::fineFactor);
        for (QWidget* w : {static_cast<QWidget*>(p->slider()), static_cast<QWidget*>(p->spinBox()), static_cast<QWidget*>(p->label())}) {
            w->setToolTip(text + QStringLiteral("\n") + fine);
            w->setWhatsThis(text + QStringLiteral("\n") + fine);
        }
    };
    tip(m_altitude, tr("Height of the circular parking orbit above the body's surface"));
    tip(m_thrustToWeight, tr("Initial thrust over the initial weight m0 g0 (g0 = standard gravity)"));
    tip(m_isp, tr("Specific impulse: the exhaust speed over g0"));
    tip(m_vinf, tr("The target orbit: the excess speed V\u221E of an escape, its energy C3, or a bound ellipse's apogee. "
                   "The slider spans what the offered N reach with every burn short; type any valid value."));
    tip(m_burns, tr("Number of perigee burns N: the slider spans the N offered (one position each); type any N "
                    "from 1 to %1.").arg(WorkbenchModel::maxOfferedBurns));
    tip(m_lambda, tr("\u03BB: the multiplier of the transfer-time constraint. 0 is the time-open (least-loss) schedule; "
                     "negative \u03BB shortens the coasts at the cost of gravity loss.\n"
                     "In fixed-\u03BB mode the slider spans the \u03BB at which this N reaches the target: from the fold "
                     "(the least \u03BB; below it no N-burn schedule exists) at its left end to its right end, finest near "
                     "both ends and near \u03BB = 0."));
    tip(m_transferTime, tr("T_s: the total coast time required; \u03BB is solved to meet it"));
    m_burnsInfo->setToolTip(tr("Tb_max = \u221A(R\u00B3/\u03BC) is the short-burn limit (3.1-11) of Robbins' loss formula"));
    m_body->setToolTip(tr("Central body: opens on a feasible case for it"));
    m_mode->setToolTip(tr("Time-open (\u03BB = 0), a fixed \u03BB, or a required transfer time T_s with \u03BB solved"));
    m_units->setToolTip(tr("Display units of every label, banner, table and export"));
    m_steering->setToolTip(tr("Steering law of the integrated (verification) trajectory shown in the orbit view"));
    m_tradeoffPoints->setToolTip(tr("Points per curve of the tradeoff family traced in the background"));

    auto* layout = new QVBoxLayout(this);
    auto* vehicle = new QGroupBox(tr("Body, orbit and engine"), this);
    auto* vl = new QVBoxLayout(vehicle);
    auto* bodyRow = new QFormLayout;
    bodyRow->addRow(tr("Central &body"), m_body);
    vl->addLayout(bodyRow);
    vl->addWidget(m_altitude);
    vl->addWidget(m_thrustToWeight);
    vl->addWidget(m_isp);
    layout->addWidget(vehicle);

    auto* request = new QGroupBox(tr("Target and burns"), this);
    auto* rl = new QVBoxLayout(request);
    auto* targetRow = new QFormLayout;
    targetRow->addRow(tr("T&arget"), m_targetKind);
    rl->addLayout(targetRow);
    rl->addWidget(m_vinf);
    rl->addWidget(m_burns);
    rl->addWidget(m_burnsInfo);
    auto* modeRow = new QFormLayout;
    modeRow->addRow(tr("&Mode"), m_mode);
    rl->addLayout(modeRow);
    rl->addWidget(m_lambda);
    rl->addWidget(m_transferTime);
    layout->addWidget(request);

    auto* display = new QGroupBox(tr("Display"), this);
    auto* dl = new QFormLayout(display);
    dl->addRow(tr("&Units"), m_units);
    dl->addRow(tr("&Steering (verification)"), m_steering);
    dl->addRow(tr("&Tradeoff resolution"), m_tradeoffPoints);
    for (QSpinBox* spin : {m_tradeoffMin, m_tradeoffMax}) {
        spin->setRange(1, WorkbenchModel::maxOfferedBurns);
        spin->setKeyboardTracking(false);
        spin->setToolTip(tr("The tradeoff plot draws a curve for every N in this range whose family reaches V\u221E "
                            "(and always the current N). Narrow it to compare a few N."));
    }
    m_tradeoffMin->setObjectName(QStringLiteral("tradeoffMinBurns"));
    m_tradeoffMax->setObjectName(QStringLiteral("tradeoffMaxBurns"));
    auto* rangeRow = new QHBoxLayout;
    rangeRow->addWidget(m_tradeoffMin);
    rangeRow->addWidget(new QLabel(tr("to"), this));
    rangeRow->addWidget(m_tradeoffMax);
    dl->addRow(tr("Tradeoff N from"), rangeRow);
    layout->addWidget(display);
    layout->addStretch(1);

    m_thrustToWeight->setRange(thrustToWeightMin, thrustToWeightMax);
    m_isp->setRange(ispMin, ispMax);
    m_isp->setSuffix(QStringLiteral("s"));
    m_burns->setRange(1, WorkbenchModel::maxOfferedBurns);
    m_burns->setIntegerSteps(true);

    connect(m_body, &QComboBox::activated, this, [this](int index) {
        const std::string key = m_body->itemData(index).toString().toStdString();
        const CentralBody* body = findBody(key);
        if (!body)
            return;
        edit(BodyField, [body](WorkbenchSettings& s) {
            s.bodyKey = body->key;
            s.gravitationalParameter = body->gravitationalParameter;
            s.bodyRadius = body->radius;
            s.parkingAltitude = body->defaultAltitude;
            // Open on a feasible case for the body: Singleton's own for his Earth, otherwise
            // the engine kept and the opening V_inf and N of core's openingCase, time-open.
            if (body->key == io::appendixBSettings().bodyKey) {
                const WorkbenchSettings b = io::appendixBSettings();
                s.targetKind = b.targetKind;
                s.vinf = b.vinf;
                s.c3 = b.c3;
                s.burns = b.burns;
                s.mode = ScheduleMode::TimeOpen;
                return;
            }
            try {
                if (const auto opening = openingCase(s.problem(), WorkbenchModel::maxOfferedBurns)) {
                    s.targetKind = io::TargetKind::Vinf;
                    s.vinf = opening->vinf;
                    s.c3 = Target::fromVinf(s.vinf).c3();
                    s.burns = opening->burns;
                    s.mode = ScheduleMode::TimeOpen;
                }
            } catch (const Error&) {
                // An engine the problem refuses: the banner says why.
            }
        });
    });
    auto mergeId = [](int field, const LinkedParameter* p) { return field + gestureStride * p->gesture(); };
    connect(m_altitude, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(AltitudeField, m_altitude),
             [v](WorkbenchSettings& s) { s.parkingAltitude = fromDisplay(s.units, Quantity::Distance, v); });
    });
    connect(m_thrustToWeight, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(ThrustToWeightField, m_thrustToWeight), [v](WorkbenchSettings& s) { s.thrustToWeight = v; });
    });
    connect(m_isp, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(IspField, m_isp), [v](WorkbenchSettings& s) { s.specificImpulse = v; });
    });
    connect(m_vinf, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(VinfField, m_vinf), [v](WorkbenchSettings& s) {
            switch (s.targetKind) {
            case io::TargetKind::Vinf:
                s.vinf = fromDisplay(s.units, Quantity::Speed, v);
                s.c3 = Target::fromVinf(s.vinf).c3();
                break;
            case io::TargetKind::C3:
                s.c3 = fromDisplay(s.units, Quantity::C3, v);
                s.vinf = Target::fromC3(s.c3).vinf().value_or(0.0);
                break;
            case io::TargetKind::Apogee:
                s.c3 = Target::fromApogeeRadius(s.problem(), s.bodyRadius + fromDisplay(s.units, Quantity::Distance, v)).c3();
                s.vinf = 0.0;
                break;
            }
        });
    });
    connect(m_targetKind, &QComboBox::activated, this, [this](int index) {
        const auto kind = static_cast<io::TargetKind>(m_targetKind->itemData(index).toInt());
        edit(TargetKindField, [kind](WorkbenchSettings& s) {
            // The same target in the new terms where it has them; an escape asked for as an
            // apogee becomes the ellipse reaching ten parking radii.
            const Target current = s.target();
            s.targetKind = kind;
            if (kind == io::TargetKind::Vinf) {
                s.vinf = current.vinf().value_or(0.0);
                s.c3 = Target::fromVinf(s.vinf).c3();
            } else if (kind == io::TargetKind::Apogee && !current.isBound()) {
                s.c3 = Target::fromApogeeRadius(s.problem(), 10.0 * s.parkingRadius()).c3();
                s.vinf = 0.0;
            } else {
                s.c3 = current.c3();
            }
        });
    });
    connect(m_burns, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(BurnsField, m_burns), [v](WorkbenchSettings& s) { s.burns = static_cast<int>(std::lround(v)); });
    });
    connect(m_lambda, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(LambdaField, m_lambda), [v](WorkbenchSettings& s) { s.lambda = fromDisplay(s.units, Quantity::Lambda, v); });
    });
    connect(m_transferTime, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(TransferTimeField, m_transferTime),
             [v](WorkbenchSettings& s) { s.transferTime = fromDisplay(s.units, Quantity::Hours, v); });
    });
    connect(m_mode, &QComboBox::activated, this, [this](int index) {
        const auto mode = static_cast<ScheduleMode>(m_mode->itemData(index).toInt());
        edit(ModeField, [mode, this](WorkbenchSettings& s) {
            // A mode switch keeps the schedule on screen where it can: fixed lambda starts at the
            // current lambda (0 from time-open, the solved one from T_s mode), and T_s mode
            // requires the current schedule's transfer time.
            const WorkbenchResults& r = m_model->results();
            if (mode == ScheduleMode::FixedLambda && s.mode == ScheduleMode::TimeOpen)
                s.lambda = 0.0;
            if (mode == ScheduleMode::FixedLambda && s.mode == ScheduleMode::FixedTransferTime && r.scheduleOk)
                s.lambda = r.solvedLambda;
            if (mode == ScheduleMode::FixedTransferTime && s.mode != mode && r.scheduleOk && r.schedule.schedule
                && r.schedule.schedule->transferTime > 0.0)
                s.transferTime = r.schedule.schedule->transferTime;
            s.mode = mode;
        });
    });
    connect(m_units, &QComboBox::activated, this, [this](int index) {
        const auto units = static_cast<UnitSystem>(m_units->itemData(index).toInt());
        edit(UnitsField, [units](WorkbenchSettings& s) { s.units = units; });
    });
    connect(m_steering, &QComboBox::activated, this, [this](int index) {
        const auto law = static_cast<SteeringLaw>(m_steering->itemData(index).toInt());
        edit(SteeringField, [law](WorkbenchSettings& s) { s.steering = law; });
    });
    connect(m_tradeoffPoints, &QSpinBox::valueChanged, this,
            [this](int v) { edit(TradeoffPointsField, [v](WorkbenchSettings& s) { s.tradeoffPoints = v; }); });

    connect(m_tradeoffMin, &QSpinBox::valueChanged, this, [this](int v) {
        edit(TradeoffRangeField, [v](WorkbenchSettings& s) {
            s.tradeoffMinBurns = v;
            s.tradeoffMaxBurns = std::max(s.tradeoffMaxBurns, v);
        });
    });
    connect(m_tradeoffMax, &QSpinBox::valueChanged, this, [this](int v) {
        edit(TradeoffRangeField, [v](WorkbenchSettings& s) {
            s.tradeoffMaxBurns = v;
            s.tradeoffMinBurns = std::min(s.tradeoffMinBurns, v);
        });
    });

    connect(m_model, &WorkbenchModel::settingsChanged, this, &ParameterPanel::refresh);
    connect(m_model, &WorkbenchModel::resultsChanged, this, &ParameterPanel::refreshResults);
    refresh();
    refreshResults();
}

void ParameterPanel::edit(int field, const std::function<void(WorkbenchSettings&)>& change)
{
    WorkbenchSettings next = m_model->settings();
    change(next);
    if (!(next == m_model->settings()))
        emit edited(next, field);
}

void ParameterPanel::refresh()
{
    const WorkbenchSettings& s = m_model->settings();
    const UnitSystem u = s.units;
    auto unit = [u](Quantity q) { return QString::fromLatin1(unitName(u, q)); };

    {
        const QSignalBlocker b(m_body);
        int index = m_body->findData(QString::fromStdString(s.bodyKey));
        if (index < 0) {
            m_body->addItem(tr("Custom (from session)"), QString::fromStdString(s.bodyKey));
            index = m_body->count() - 1;
        }
        m_body->setCurrentIndex(index);
    }
    m_altitude->setRange(toDisplay(u, Quantity::Distance, altitudeMin), toDisplay(u, Quantity::Distance, altitudeMax));
    m_altitude->setSuffix(unit(Quantity::Distance));
    m_altitude->setValue(toDisplay(u, Quantity::Distance, s.parkingAltitude));
    m_thrustToWeight->setValue(s.thrustToWeight);
    m_isp->setValue(s.specificImpulse);
    {
        const QSignalBlocker k(m_targetKind);
        m_targetKind->setCurrentIndex(m_targetKind->findData(static_cast<int>(s.targetKind)));
    }
    refreshTarget();
    m_burns->setValue(s.burns);
    refreshLambdaRange();
    m_lambda->setSuffix(unit(Quantity::Lambda));
    m_transferTime->setRange(toDisplay(u, Quantity::Hours, transferTimeMin), toDisplay(u, Quantity::Hours, transferTimeMax));
    m_transferTime->setSuffix(unit(Quantity::Hours));
    m_transferTime->setValue(toDisplay(u, Quantity::Hours, s.transferTime));
    {
        const QSignalBlocker a(m_mode);
        m_mode->setCurrentIndex(m_mode->findData(static_cast<int>(s.mode)));
        const QSignalBlocker b(m_units);
        m_units->setCurrentIndex(m_units->findData(static_cast<int>(s.units)));
        const QSignalBlocker c(m_steering);
        m_steering->setCurrentIndex(m_steering->findData(static_cast<int>(s.steering)));
        const QSignalBlocker d(m_tradeoffPoints);
        m_tradeoffPoints->setValue(s.tradeoffPoints);
        const QSignalBlocker e(m_tradeoffMin);
        const QSignalBlocker f(m_tradeoffMax);
        m_tradeoffMin->setMaximum(std::max(WorkbenchModel::maxOfferedBurns, s.tradeoffMinBurns));
        m_tradeoffMax->setMaximum(std::max(WorkbenchModel::maxOfferedBurns, s.tradeoffMaxBurns));
        m_tradeoffMin->setValue(s.tradeoffMinBurns);
        m_tradeoffMax->setValue(s.tradeoffMaxBurns);
    }
    const bool solved = s.mode == ScheduleMode::FixedTransferTime;
    m_lambda->setEnabled(s.mode != ScheduleMode::TimeOpen);
    m_lambda->slider()->setEnabled(!solved && s.mode == ScheduleMode::FixedLambda);
    m_lambda->spinBox()->setReadOnly(solved);
    m_lambda->setLabel(solved ? tr("Multiplier \u03BB (solved for T_s)") : tr("Multiplier \u03BB"));
    m_transferTime->setEnabled(solved);
    if (s.mode == ScheduleMode::FixedLambda)
        m_lambda->setValue(toDisplay(u, Quantity::Lambda, s.lambda));
    else if (s.mode == ScheduleMode::TimeOpen)
        m_lambda->setValue(0.0);
}

void ParameterPanel::refreshLambdaRange()
{
    // Fixed-lambda mode: the slider spans the lambda at which the current N reaches the target
    // (core's lambdaDomain), fine at the fold, at 0 (time-open) and at the far end; the spin box
    // takes any lambda of the static range. Otherwise, and while no domain is known, that range.
    const WorkbenchSettings& s = m_model->settings();
    const WorkbenchResults& r = m_model->results();
    const UnitSystem u = s.units;
    const double typedLo = toDisplay(u, Quantity::Lambda, lambdaMin), typedHi = toDisplay(u, Quantity::Lambda, lambdaMax);
    const bool current = r.settings.burns == s.burns && r.settings.mode == s.mode && r.settings.c3 == s.c3
        && r.settings.targetKind == s.targetKind;
    if (current && r.lambdaDomain && r.lambdaDomain->exists && r.lambdaDomain->maxLambda > r.lambdaDomain->minLambda) {
        const double lo = std::max(lambdaMin, r.lambdaDomain->minLambda);
        const double hi = std::min(lambdaMax, r.lambdaDomain->maxLambda);
        m_lambda->setRange(toDisplay(u, Quantity::Lambda, lo), toDisplay(u, Quantity::Lambda, hi), typedLo, typedHi);
        m_lambda->setFinePoints({0.0});
    } else {
        m_lambda->setRange(typedLo, typedHi);
        m_lambda->setFinePoints({0.0});
    }
}

void ParameterPanel::refreshTarget()
{
    const WorkbenchSettings& s = m_model->settings();
    const UnitSystem u = s.units;
    const EscapeProblem p = s.problem();
    auto unit = [u](Quantity q) { return QString::fromLatin1(unitName(u, q)); };
    // The slider spans what the offered N reach (at least to the current value): the target
    // slider's span (docs/workbench.md).
    // The largest C3 any offered N reaches with every burn short (any burns when none does).
    double reachC3 = -HUGE_VAL, shortC3 = -HUGE_VAL;
    for (const auto& fr : m_model->results().ranges)
        if (fr.exists || fr.reachesBound) {
            reachC3 = std::max(reachC3, fr.maxC3);
            if (fr.maxC3ShortBurn)
                shortC3 = std::max(shortC3, *fr.maxC3ShortBurn);
        }
    if (shortC3 > -HUGE_VAL)
        reachC3 = shortC3;
    switch (s.targetKind) {
    case io::TargetKind::Vinf: {
        const double top = reachC3 > 0.0 ? std::min(vinfMax, Target::fromC3(reachC3).vinf().value_or(vinfMax)) : vinfMax;
        m_vinf->setLogarithmic(false);
        m_vinf->setLabel(tr("Excess speed V\u221E"));
        m_vinf->setDecimals(1);
        m_vinf->setRange(toDisplay(u, Quantity::Speed, vinfMin), toDisplay(u, Quantity::Speed, std::max(top, s.vinf)), 0.0,
                         toDisplay(u, Quantity::Speed, limits::maxVinfOverEscapeSpeed * p.escapeSpeed()));
        m_vinf->setSuffix(unit(Quantity::Speed));
        m_vinf->setFinePoints({});
        m_vinf->setValue(toDisplay(u, Quantity::Speed, s.vinf));
        break;
    }
    case io::TargetKind::C3: {
        double lo = 0.0, hi = 0.0;
        try {
            lo = 0.999 * minTargetC3(p);
            hi = reachC3 > -HUGE_VAL ? std::min(reachC3, maxTargetC3(p)) : maxTargetC3(p);
        } catch (const Error&) {
        }
        m_vinf->setLogarithmic(false);
        m_vinf->setLabel(tr("Energy C3 (< 0: bound ellipse)"));
        m_vinf->setDecimals(u == UnitSystem::SI ? 3 : 0);
        double typedHi = hi;
        try {
            typedHi = maxTargetC3(p);
        } catch (const Error&) {
        }
        m_vinf->setRange(toDisplay(u, Quantity::C3, std::min(lo, s.c3)), toDisplay(u, Quantity::C3, std::max(hi, s.c3)),
                         toDisplay(u, Quantity::C3, std::min(lo, s.c3)), toDisplay(u, Quantity::C3, typedHi));
        m_vinf->setSuffix(c3UnitText(u));
        // Fine at the parabola, C3 = 0, where bound targets turn into escapes (and the lunar
        // and planetary targets sit either side); the V_inf slider stays linear.
        m_vinf->setFinePoints({0.0});
        m_vinf->setValue(toDisplay(u, Quantity::C3, s.c3));
        break;
    }
    case io::TargetKind::Apogee: {
        double altitude = s.parkingAltitude;
        if (const auto orbit = finalOrbit(p, s.target()))
            altitude = orbit->apogeeRadius - s.bodyRadius;
        const double lo = s.parkingAltitude + 1.0e3;
        const double hi = std::max(1.0e3 * s.parkingRadius(), altitude);
        m_vinf->setFinePoints({});
        m_vinf->setLogarithmic(true);
        m_vinf->setLabel(tr("Apogee altitude (bound target)"));
        m_vinf->setDecimals(0);
        m_vinf->setRange(toDisplay(u, Quantity::Distance, std::min(lo, altitude)), toDisplay(u, Quantity::Distance, hi));
        m_vinf->setSuffix(unit(Quantity::Distance));
        m_vinf->setValue(toDisplay(u, Quantity::Distance, altitude));
        break;
    }
    }
}

void ParameterPanel::refreshResults()
{
    refreshTarget();
    refreshLambdaRange();
    if (m_model->settings().mode == ScheduleMode::FixedLambda)
        m_lambda->setValue(toDisplay(m_model->settings().units, Quantity::Lambda, m_model->settings().lambda));
    const WorkbenchResults& r = m_model->results();
    const WorkbenchSettings& s = m_model->settings();
    const UnitSystem u = s.units;
    if (s.mode == ScheduleMode::FixedTransferTime) {
        if (r.scheduleOk)
            m_lambda->setValue(toDisplay(s.units, Quantity::Lambda, r.solvedLambda));
        m_lambda->spinBox()->setSpecialValueText(QString());
    }
    // N offers the values with a schedule (and the current one, so it is never clamped); in
    // required-T_s mode, only those that also meet T_s with every burn short.
    const bool timed = s.mode == ScheduleMode::FixedTransferTime;
    if (timed && r.best && !r.transferTimeBurns.empty()) {
        const int lo = std::min(r.transferTimeBurns.front(), s.burns);
        const int hi = std::max(r.transferTimeBurns.back(), s.burns);
        m_burns->setRange(lo, hi, 1, WorkbenchModel::maxOfferedBurns);
        m_burns->setValue(s.burns);
        const double hours = toDisplay(u, Quantity::Hours, s.transferTime);
        QString text = tr("T_s = %1 h is met with every burn short by N = %2 to %3")
                           .arg(QString::number(hours, 'g', 4)).arg(r.transferTimeBurns.front()).arg(r.transferTimeBurns.back());
        if (r.best->ok())
            text += tr("; least loss: N = %1 (\u0394V* = %2 %3).").arg(r.best->burns)
                        .arg(QString::number(toDisplay(u, Quantity::Speed, r.best->best.schedule->gravityLoss), 'f', 2),
                             QString::fromLatin1(unitName(u, Quantity::Speed)));
        m_burnsInfo->setText(text);
        m_burnsInfo->setStyleSheet(QString());
    } else if (timed && r.best) {
        m_burns->setRange(std::min(1, s.burns), std::max(WorkbenchModel::maxOfferedBurns, s.burns));
        m_burns->setValue(s.burns);
        m_burnsInfo->setText(tr("No N from %1 to %2 meets T_s = %3 h with every burn short.")
                                 .arg(r.targetBurns.front()).arg(r.targetBurns.back())
                                 .arg(QString::number(toDisplay(u, Quantity::Hours, s.transferTime), 'g', 4)));
        m_burnsInfo->setStyleSheet(QStringLiteral("color: #b00020;"));
    } else if (!r.availableBurns.empty()) {
        const int lo = std::min(r.availableBurns.front(), s.burns);
        const int hi = std::max(r.availableBurns.back(), s.burns);
        m_burns->setRange(lo, hi, 1, WorkbenchModel::maxOfferedBurns);
        m_burns->setValue(s.burns);
        // Of those, the N whose schedule at this V_inf also keeps every burn short (3.1-11).
        int shortLo = 0, shortHi = 0;
        for (int n : r.availableBurns) {
            const FamilyRange& fr = r.ranges[static_cast<std::size_t>(n - 1)];
            if (fr.minVinfShortBurn && fr.maxVinfShortBurn && s.vinf >= *fr.minVinfShortBurn && s.vinf <= *fr.maxVinfShortBurn) {
                shortLo = shortLo ? shortLo : n;
                shortHi = n;
            }
        }
        QString text = tr("Schedules exist for N = %1 to %2").arg(r.availableBurns.front()).arg(r.availableBurns.back());
        text += shortLo ? tr("; every burn is short (< Tb_max) for N = %1 to %2.").arg(shortLo).arg(shortHi)
                        : tr("; none keeps every burn below Tb_max.");
        m_burnsInfo->setText(text);
        m_burnsInfo->setStyleSheet(QString());
    } else {
        m_burns->setRange(std::min(1, s.burns), std::max(WorkbenchModel::maxOfferedBurns, s.burns));
        m_burns->setValue(s.burns);
        m_burnsInfo->setText(r.inputsValid ? tr("No N has a schedule: %1.").arg(r.burnsReason) : r.inputError);
        m_burnsInfo->setStyleSheet(QStringLiteral("color: #b00020;"));
    }
}

} // namespace perigee::widgets
