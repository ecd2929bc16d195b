#pragma once

#include <QElapsedTimer>
#include <QWidget>

#include <limits>
#include <vector>

class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace perigee::widgets {

// A slider bound to a spin box. Values are in display units; the slider maps [minimum,
// maximum] linearly, logarithmically when the range spans decades, or finely around chosen
// values (setFinePoints), or one position per integer (setIntegerSteps). Edits from either widget
// update the other under a QSignalBlocker and emit valueEdited() once; setValue() emits
// nothing, so model -> widget updates never feed back. The slider is live while dragged; the
// spin box commits typed text on Enter or focus-out only (its arrows step at once).
// gesture() numbers the user's gestures: one slider drag (press to release), one run of
// keyboard steps without a pause, one committed spin-box value. Undo merges within a gesture.
// Fine steps: Shift+drag moves the handle 10x slower than the mouse, Shift+arrow keys step the
// slider by a tenth of an arrow step, Shift+Up/Down step the spin box by a tenth of its step.
class LinkedParameter : public QWidget {
    Q_OBJECT
public:
    LinkedParameter(const QString& name, bool logarithmic, int decimals, QWidget* parent = nullptr);

    // The slider's range, display units; typing may go on to [typedMinimum, typedMaximum]
    // (NaN: the slider's range).
    void setRange(double minimum, double maximum, double typedMinimum = std::numeric_limits<double>::quiet_NaN(),
                  double typedMaximum = std::numeric_limits<double>::quiet_NaN());
    void setLogarithmic(bool logarithmic);
    // Values (inside the range) where the slider is finest: the travel is shared equally by the
    // pieces between the range's ends and these points, each mapped by a half cosine, so one
    // pixel moves the value least at both ends of each piece. Empty: linear (or logarithmic).
    void setFinePoints(std::vector<double> points);
    // One slider position per integer of the range (the handle then sits where the spin box says).
    void setIntegerSteps(bool integer);
    // The value at a slider position, and the position of a value (display units).
    double valueAtPosition(int position) const { return fromSlider(position); }
    int positionOfValue(double value) const { return toSlider(value); }
    double sliderMinimum() const { return m_lo; }
    double sliderMaximum() const { return m_hi; }
    static constexpr double fineFactor = 10.0; // Shift: this many times finer
    void setSuffix(const QString& unit);
    // The spin box's decimals. Emits nothing: QDoubleSpinBox::setDecimals rounds the shown
    // value and signals it, which would turn a unit switch into an edit of the rounded value.
    void setDecimals(int decimals);
    void setValue(double value);                   // display units, emits nothing
    double value() const;
    void setLabel(const QString& text);

    QSlider* slider() const { return m_slider; }
    QDoubleSpinBox* spinBox() const { return m_spin; }
    QLabel* label() const { return m_label; }
    int gesture() const { return m_gesture; }

signals:
    void valueEdited(double value);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    int toSlider(double value) const;
    double fromSlider(int position) const;
    void updateSliderRange();

    void nextGestureUnlessContinued();

    QLabel* m_label;
    QSlider* m_slider;
    QDoubleSpinBox* m_spin;
    bool m_log;
    double m_lo = 0.0; // the slider's range
    double m_hi = 0.0;
    int m_gesture = 0;
    bool m_typed = false;
    QElapsedTimer m_sinceStep; // keyboard steps closer than this continue a gesture
    std::vector<double> m_fine;
    bool m_integer = false;
    // A drag the filter moves itself (Shift held at some point): the handle follows the
    // mouse's motion scaled by 1 or 1/fineFactor from this anchor.
    bool m_relativeDrag = false;
    double m_anchorX = 0.0;
    int m_anchorPosition = 0;
    double m_dragScale = 1.0;
    bool m_anchorFresh = false; // no move since the press: the anchor is the press
};

} // namespace perigee::widgets
