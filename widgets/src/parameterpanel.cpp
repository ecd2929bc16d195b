#include "perigee/widgets/parameterpanel.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/base/units.h"
#include "perigee/model/burnsinfo.h"
#include "perigee/model/settingsrules.h"
#include "perigee/model/targetspan.h"
#include "perigee/model/targettext.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace perigee::widgets {

namespace {
// SI ranges of the sliders (the spin boxes accept the same range, extended to hold any
// valid loaded value).
constexpr double altitudeMin = 10.0e3, altitudeMax = 1.0e8;     // m
constexpr double thrustToWeightMin = 1.0e-3, thrustToWeightMax = 10.0;
constexpr double ispMin = 100.0, ispMax = 1.0e4;                // s
constexpr double lambdaMin = -20000.0, lambdaMax = 20000.0;     // m
constexpr double transferTimeMin = 0.5 * constants::hour, transferTimeMax = 2000.0 * constants::hour; // s
} // namespace

ParameterPanel::ParameterPanel(model::WorkbenchModel* model, QWidget* parent)
    : QWidget(parent), m_model(model), m_body(new QComboBox(this)), m_targetKind(new QComboBox(this)),
      m_altitude(new LinkedParameter(tr("Parking altitude"), true, 1, this)),
      m_parkingApogee(new LinkedParameter(tr("Parking apogee altitude"), true, 1, this)),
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
    addChoices();
    setToolTips();
    buildLayout();
    connectEdits();
    connect(m_model, &model::WorkbenchModel::settingsChanged, this, &ParameterPanel::refresh);
    connect(m_model, &model::WorkbenchModel::resultsChanged, this, &ParameterPanel::refreshResults);
    refresh();
    refreshResults();
}

void ParameterPanel::addChoices()
{
    for (const auto& body : centralBodies())
        m_body->addItem(QString::fromStdString(body.name), QString::fromStdString(body.key));
    m_targetKind->addItem(tr("Excess speed V\u221E"), static_cast<int>(io::TargetKind::Vinf));
    m_targetKind->addItem(tr("Energy C3"), static_cast<int>(io::TargetKind::C3));
    m_targetKind->addItem(tr("Apogee altitude (bound)"), static_cast<int>(io::TargetKind::Apogee));
    m_targetKind->setObjectName(QStringLiteral("targetKind"));
    m_targetKind->setToolTip(tr("How the target orbit is given: the excess speed V\u221E of an escape, its energy "
                                "C3 = V\u221E\u00B2 (negative for a bound ellipse), or a bound ellipse's apogee altitude "
                                "(perigee at the parking orbit)."));
    m_mode->addItem(tr("Time-open (\u03BB = 0)"), static_cast<int>(io::ScheduleMode::TimeOpen));
    m_mode->addItem(tr("Fixed \u03BB"), static_cast<int>(io::ScheduleMode::FixedLambda));
    m_mode->addItem(tr("Required transfer time (solve \u03BB)"), static_cast<int>(io::ScheduleMode::FixedTransferTime));
    m_units->addItem(tr("SI (m/s, km, h)"), static_cast<int>(UnitSystem::SI));
    m_units->addItem(tr("Thesis (ft/s, mi, h)"), static_cast<int>(UnitSystem::Thesis));
    m_steering->addItem(tr("Primer vector"), static_cast<int>(SteeringLaw::Primer));
    m_steering->addItem(tr("Tangent"), static_cast<int>(SteeringLaw::Tangent));
    m_steering->addItem(tr("Inertial"), static_cast<int>(SteeringLaw::Inertial));
    m_tradeoffPoints->setRange(8, 400);
    m_tradeoffPoints->setSuffix(tr(" points/curve"));
    m_burnsInfo->setWordWrap(true);
    m_burnsInfo->setObjectName(QStringLiteral("burnsInfo"));
    for (auto* p : {m_altitude, m_parkingApogee, m_thrustToWeight, m_isp, m_vinf, m_burns, m_lambda, m_transferTime})
        p->spinBox()->setObjectName(QStringLiteral("spin"));
}

void ParameterPanel::setToolTips()
{
    const auto tip = [this](LinkedParameter* p, const QString& text) {
        const QString fine = tr("Arrow keys step 1/1000 of the slider, Page Up/Down 1/20; hold Shift to drag or step "
                                "%1× finer. Typed values apply on Enter.").arg(LinkedParameter::fineFactor);
        for (QWidget* w : {static_cast<QWidget*>(p->slider()), static_cast<QWidget*>(p->spinBox()), static_cast<QWidget*>(p->label())}) {
            w->setToolTip(text + QStringLiteral("\n") + fine);
            w->setWhatsThis(text + QStringLiteral("\n") + fine);
        }
    };
    tip(m_altitude, tr("Height of the parking orbit above the body's surface: of the circle, or of the ellipse's perigee"));
    tip(m_parkingApogee, tr("Apogee altitude of an elliptic parking orbit whose perigee is at the parking altitude, where "
                            "every burn is centred. At its minimum (the parking altitude) the orbit is circular. Up to, not "
                            "including, the body's sphere of influence."));
    tip(m_thrustToWeight, tr("Initial thrust over the initial weight m0 g0 (g0 = standard gravity)"));
    tip(m_isp, tr("Specific impulse: the exhaust speed over g0"));
    tip(m_vinf, tr("The target orbit: the excess speed V\u221E of an escape, its energy C3, or a bound ellipse's apogee. "
                   "The slider spans what the offered N reach with every burn short; type any valid value."));
    tip(m_burns, tr("Number of perigee burns N: the slider spans the N offered (one position each); type any N "
                    "from 1 to %1.").arg(model::WorkbenchModel::maxOfferedBurns));
    tip(m_lambda, tr("\u03BB: the multiplier of the transfer-time constraint. 0 is the time-open (least-loss) schedule; "
                     "positive \u03BB shortens the coasts and negative \u03BB lengthens them, each at a cost in gravity loss.\n"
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
}

void ParameterPanel::buildLayout()
{
    auto* layout = new QVBoxLayout(this);
    auto* vehicle = new QGroupBox(tr("Body, orbit and engine"), this);
    auto* vl = new QVBoxLayout(vehicle);
    auto* bodyRow = new QFormLayout;
    bodyRow->addRow(tr("Central &body"), m_body);
    vl->addLayout(bodyRow);
    vl->addWidget(m_altitude);
    vl->addWidget(m_parkingApogee);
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
        spin->setRange(1, model::WorkbenchModel::maxOfferedBurns);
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
    m_burns->setRange(1, model::WorkbenchModel::maxOfferedBurns);
    m_burns->setIntegerSteps(true);
}

void ParameterPanel::connectEdits()
{
    connect(m_body, &QComboBox::activated, this, [this](int index) {
        if (const CentralBody* body = findBody(m_body->itemData(index).toString().toStdString()))
            propose(BodyField, model::withBody(m_model->settings(), *body));
    });
    auto mergeId = [](int field, const LinkedParameter* p) { return field + gestureStride * p->gesture(); };
    connect(m_altitude, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(AltitudeField, m_altitude),
             [v](io::WorkbenchSettings& s) { s.parkingAltitude = fromDisplay(s.units, Quantity::Distance, v); });
    });
    connect(m_parkingApogee, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        // The control's minimum is the parking altitude rounded to its decimals: there and
        // below, the circle.
        const bool circular = v <= m_parkingApogee->spinBox()->minimum();
        edit(mergeId(ParkingApogeeField, m_parkingApogee), [v, circular](io::WorkbenchSettings& s) {
            s.parkingApogeeAltitude = circular ? 0.0 : fromDisplay(s.units, Quantity::Distance, v);
        });
    });
    connect(m_thrustToWeight, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(ThrustToWeightField, m_thrustToWeight), [v](io::WorkbenchSettings& s) { s.thrustToWeight = v; });
    });
    connect(m_isp, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(IspField, m_isp), [v](io::WorkbenchSettings& s) { s.specificImpulse = v; });
    });
    connect(m_vinf, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        propose(mergeId(VinfField, m_vinf), model::withTargetValue(m_model->settings(), v));
    });
    connect(m_targetKind, &QComboBox::activated, this, [this](int index) {
        const auto kind = static_cast<io::TargetKind>(m_targetKind->itemData(index).toInt());
        propose(TargetKindField, model::withTargetKind(m_model->settings(), kind));
    });
    connect(m_burns, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(BurnsField, m_burns), [v](io::WorkbenchSettings& s) { s.burns = static_cast<int>(std::lround(v)); });
    });
    connect(m_lambda, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(LambdaField, m_lambda), [v](io::WorkbenchSettings& s) { s.lambda = fromDisplay(s.units, Quantity::Lambda, v); });
    });
    connect(m_transferTime, &LinkedParameter::valueEdited, this, [this, mergeId](double v) {
        edit(mergeId(TransferTimeField, m_transferTime),
             [v](io::WorkbenchSettings& s) { s.transferTime = fromDisplay(s.units, Quantity::Hours, v); });
    });
    connect(m_mode, &QComboBox::activated, this, [this](int index) {
        const auto mode = static_cast<io::ScheduleMode>(m_mode->itemData(index).toInt());
        propose(ModeField, model::withMode(m_model->settings(), mode, m_model->results()));
    });
    connect(m_units, &QComboBox::activated, this, [this](int index) {
        const auto units = static_cast<UnitSystem>(m_units->itemData(index).toInt());
        edit(UnitsField, [units](io::WorkbenchSettings& s) { s.units = units; });
    });
    connect(m_steering, &QComboBox::activated, this, [this](int index) {
        const auto law = static_cast<SteeringLaw>(m_steering->itemData(index).toInt());
        edit(SteeringField, [law](io::WorkbenchSettings& s) { s.steering = law; });
    });
    connect(m_tradeoffPoints, &QSpinBox::valueChanged, this,
            [this](int v) { edit(TradeoffPointsField, [v](io::WorkbenchSettings& s) { s.tradeoffPoints = v; }); });
    connect(m_tradeoffMin, &QSpinBox::valueChanged, this,
            [this](int v) { propose(TradeoffRangeField, model::withTradeoffMinBurns(m_model->settings(), v)); });
    connect(m_tradeoffMax, &QSpinBox::valueChanged, this,
            [this](int v) { propose(TradeoffRangeField, model::withTradeoffMaxBurns(m_model->settings(), v)); });
}

void ParameterPanel::edit(int field, const std::function<void(io::WorkbenchSettings&)>& change)
{
    io::WorkbenchSettings next = m_model->settings();
    change(next);
    propose(field, next);
}

void ParameterPanel::propose(int field, const io::WorkbenchSettings& next)
{
    if (next != m_model->settings())
        emit edited(next, field);
}

void ParameterPanel::refresh()
{
    const io::WorkbenchSettings& s = m_model->settings();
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
    refreshParkingApogee();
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
        m_tradeoffMin->setMaximum(std::max(model::WorkbenchModel::maxOfferedBurns, s.tradeoffMinBurns));
        m_tradeoffMax->setMaximum(std::max(model::WorkbenchModel::maxOfferedBurns, s.tradeoffMaxBurns));
        m_tradeoffMin->setValue(s.tradeoffMinBurns);
        m_tradeoffMax->setValue(s.tradeoffMaxBurns);
    }
    const bool solved = s.mode == io::ScheduleMode::FixedTransferTime;
    m_lambda->setEnabled(s.mode != io::ScheduleMode::TimeOpen);
    m_lambda->slider()->setEnabled(!solved && s.mode == io::ScheduleMode::FixedLambda);
    m_lambda->spinBox()->setReadOnly(solved);
    m_lambda->setLabel(solved ? tr("Multiplier \u03BB (solved for T_s)") : tr("Multiplier \u03BB"));
    m_transferTime->setEnabled(solved);
    if (s.mode == io::ScheduleMode::FixedLambda)
        m_lambda->setValue(toDisplay(u, Quantity::Lambda, s.lambda));
    else if (s.mode == io::ScheduleMode::TimeOpen)
        m_lambda->setValue(0.0);
}

void ParameterPanel::refreshLambdaRange()
{
    // Fixed-lambda mode: the slider spans the lambda at which the current N reaches the target
    // (core's lambdaDomain), fine at the fold, at 0 (time-open) and at the far end; the spin box
    // takes any lambda of the static range. Otherwise, and while no domain is known, that range.
    const io::WorkbenchSettings& s = m_model->settings();
    const model::WorkbenchResults& r = m_model->results();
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

void ParameterPanel::refreshParkingApogee()
{
    // The slider spans the parking altitude (the circle, shown as such) to the sphere of
    // influence, or a thousand parking radii when that is lower (a custom mu); typing reaches
    // just below the sphere. An apogee under the perigee (invalid, the banner says why) widens
    // the range in setValue, and shows as the number it is.
    const io::WorkbenchSettings& s = m_model->settings();
    const UnitSystem u = s.units;
    auto shown = [u](double si) { return toDisplay(u, Quantity::Distance, si); };
    const double top = std::max(s.parkingAltitude, std::nextafter(s.maxParkingApogeeAltitude(), 0.0));
    const double sliderTop = std::clamp(1000.0 * s.parkingRadius() - s.bodyRadius, s.parkingAltitude, top);
    m_parkingApogee->setRange(shown(s.parkingAltitude), shown(sliderTop), shown(s.parkingAltitude), shown(top));
    m_parkingApogee->setSuffix(QString::fromLatin1(unitName(u, Quantity::Distance)));
    const bool below = s.parkingApogeeAltitude != 0.0 && s.parkingApogeeAltitude < s.parkingAltitude;
    m_parkingApogee->spinBox()->setSpecialValueText(below ? QString() : tr("circular"));
    m_parkingApogee->setValue(shown(s.parkingApogeeAltitude != 0.0 ? s.parkingApogeeAltitude : s.parkingAltitude));
}

// What a C3 target means, in the user's units: "V∞ = 12302 ft/s", "apogee 405696 km" or
// "parabolic"; "< 0: bound ellipse" while the value is out of range.
QString ParameterPanel::c3Meaning(const io::WorkbenchSettings& s) const
{
    const Target target = s.target();
    if (!m_model->results().inputsValid)
        return tr("< 0: bound ellipse");
    if (target.c3() == 0.0)
        return tr("parabolic");
    return model::targetDescription(s.problem(), target, target.isBound() ? io::TargetKind::Apogee : io::TargetKind::Vinf, s.units);
}

void ParameterPanel::refreshTarget()
{
    const io::WorkbenchSettings& s = m_model->settings();
    const UnitSystem u = s.units;
    const model::TargetSpan span = model::targetSpan(m_model->results().ranges, s);
    switch (s.targetKind) {
    case io::TargetKind::Vinf:
        m_vinf->setLogarithmic(false);
        m_vinf->setLabel(tr("Excess speed V\u221E"));
        m_vinf->setDecimals(1);
        m_vinf->setFinePoints({});
        break;
    case io::TargetKind::C3:
        m_vinf->setLogarithmic(false);
        // C3 in ft²/s² runs to nine digits: the label gives the orbit it means beside it.
        m_vinf->setLabel(tr("Energy C3 (%1)").arg(c3Meaning(s)));
        m_vinf->setDecimals(u == UnitSystem::SI ? 3 : 0);
        break;
    case io::TargetKind::Apogee:
        m_vinf->setFinePoints({});
        m_vinf->setLogarithmic(true);
        m_vinf->setLabel(tr("Apogee altitude (bound target)"));
        m_vinf->setDecimals(0);
        break;
    }
    auto shown = [u, &span](double si) { return std::isnan(si) ? si : toDisplay(u, span.quantity, si); };
    m_vinf->setRange(shown(span.sliderMin), shown(span.sliderMax), shown(span.typedMin), shown(span.typedMax));
    m_vinf->setSuffix(span.quantity == Quantity::C3 ? model::c3UnitText(u) : QString::fromLatin1(unitName(u, span.quantity)));
    // Fine at the parabola, C3 = 0, where bound targets turn into escapes (and the lunar and
    // planetary targets sit either side); the V_inf slider stays linear.
    if (s.targetKind == io::TargetKind::C3)
        m_vinf->setFinePoints({0.0});
    m_vinf->setValue(shown(span.value));
}

void ParameterPanel::refreshResults()
{
    refreshTarget();
    refreshLambdaRange();
    if (m_model->settings().mode == io::ScheduleMode::FixedLambda)
        m_lambda->setValue(toDisplay(m_model->settings().units, Quantity::Lambda, m_model->settings().lambda));
    const model::WorkbenchResults& r = m_model->results();
    const io::WorkbenchSettings& s = m_model->settings();
    if (s.mode == io::ScheduleMode::FixedTransferTime) {
        if (r.scheduleOk)
            m_lambda->setValue(toDisplay(s.units, Quantity::Lambda, r.solvedLambda));
        m_lambda->spinBox()->setSpecialValueText(QString());
    }
    const model::BurnsOffer offer = model::burnsOffer(r, s);
    m_burns->setRange(offer.minBurns, offer.maxBurns, offer.typedMinBurns, offer.typedMaxBurns);
    m_burns->setValue(s.burns);
    m_burnsInfo->setText(offer.text);
    m_burnsInfo->setStyleSheet(offer.warning ? QStringLiteral("color: #b00020;") : QString());
}

} // namespace perigee::widgets
