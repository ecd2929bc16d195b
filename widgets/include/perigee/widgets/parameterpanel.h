#pragma once

#include "perigee/model/workbenchmodel.h"
#include "perigee/widgets/linkedparameter.h"

#include <QWidget>

#include <functional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QSpinBox;

namespace perigee::widgets {

// The parameter dock's contents. Reads the model, and reports each edit as the settings it
// wants (the main window pushes them on its undo stack); it never writes the model itself.
class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    // Merge ids for QUndoCommand::id(): consecutive edits of one field merge into one step.
    // The undo merge id of an edit is field + gestureStride * gesture, so that only edits of
    // one field within one gesture merge.
    static constexpr int gestureStride = 64;
    enum Field {
        BodyField = 1, AltitudeField, ThrustToWeightField, IspField, VinfField, BurnsField, ModeField,
        LambdaField, TransferTimeField, UnitsField, SteeringField, TradeoffPointsField, TradeoffRangeField,
        TargetKindField, ParkingApogeeField,
    };

    explicit ParameterPanel(model::WorkbenchModel* model, QWidget* parent = nullptr);

    // The target: V∞, C3 or apogee altitude, as targetKindCombo() says.
    LinkedParameter* vinf() const { return m_vinf; }
    QComboBox* targetKindCombo() const { return m_targetKind; }
    LinkedParameter* burns() const { return m_burns; }
    LinkedParameter* lambda() const { return m_lambda; }
    LinkedParameter* transferTime() const { return m_transferTime; }
    LinkedParameter* thrustToWeight() const { return m_thrustToWeight; }
    LinkedParameter* specificImpulse() const { return m_isp; }
    LinkedParameter* altitude() const { return m_altitude; }
    // The parking orbit's apogee altitude: at the parking altitude (its minimum), the circle.
    LinkedParameter* parkingApogee() const { return m_parkingApogee; }
    QComboBox* bodyCombo() const { return m_body; }
    QComboBox* modeCombo() const { return m_mode; }
    QComboBox* unitsCombo() const { return m_units; }
    QComboBox* steeringCombo() const { return m_steering; }
    QLabel* burnsInfo() const { return m_burnsInfo; }
    // The N range the tradeoff plot may draw (it draws those that reach V_inf).
    QSpinBox* tradeoffMinBurns() const { return m_tradeoffMin; }
    QSpinBox* tradeoffMaxBurns() const { return m_tradeoffMax; }

signals:
    void edited(const perigee::io::WorkbenchSettings& settings, int field);

private:
    void refresh();          // settings -> widgets, under signal blockers
    void refreshResults();   // offered N, solved lambda
    void refreshTarget();
    QString c3Meaning(const io::WorkbenchSettings& s) const;    // the target control for the kind, its range from the N reach
    void refreshLambdaRange(); // the lambda slider over the current N's lambda domain
    void refreshParkingApogee(); // from the parking altitude to the sphere of influence
    void addChoices();
    void setToolTips();
    void buildLayout();
    void connectEdits();
    // Emits edited(next, field) unless `next` equals the model's settings.
    void propose(int field, const io::WorkbenchSettings& next);
    void edit(int field, const std::function<void(io::WorkbenchSettings&)>& change);

    model::WorkbenchModel* m_model;
    QComboBox* m_body;
    QComboBox* m_targetKind;
    LinkedParameter* m_altitude;
    LinkedParameter* m_parkingApogee;
    LinkedParameter* m_thrustToWeight;
    LinkedParameter* m_isp;
    LinkedParameter* m_vinf;
    LinkedParameter* m_burns;
    QLabel* m_burnsInfo;
    QComboBox* m_mode;
    LinkedParameter* m_lambda;
    LinkedParameter* m_transferTime;
    QComboBox* m_units;
    QComboBox* m_steering;
    QSpinBox* m_tradeoffPoints;
    QSpinBox* m_tradeoffMin;
    QSpinBox* m_tradeoffMax;
};

} // namespace perigee::widgets
