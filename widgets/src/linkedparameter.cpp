#include "perigee/widgets/linkedparameter.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace perigee::widgets {

namespace {
constexpr int sliderSteps = 10000;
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

} // namespace perigee::widgets
