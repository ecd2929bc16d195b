// Switching the display units changes what is shown, never the value in use: every target kind
// and every mode, SI -> thesis -> SI and back, through the units combo as a user picks it.
// The expected displays are the settings converted with the exact foot (0.3048 m) and statute
// mile (1609.344 m); an apogee target's altitude is the ellipse's, from its energy and its
// perigee at the parking radius: a = -mu / C3, r_a = 2a - r_p.
#include "gui_harness.h"

#include "perigee/widgets/parameterpanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>

#include <cmath>

using namespace perigee;
using namespace perigee::model;
using namespace perigee::widgets;
using guitest::kFoot;

namespace {
constexpr double kMile = 1609.344; // m, exact

using guitest::selectCombo;

bool sameValue(double a, double b) { return a == b || std::fabs(a - b) <= 1e-12 * std::max(std::fabs(a), std::fabs(b)); }

// Every setting but the display units, each to 1e-12 relative.
QString settingsDifference(const io::WorkbenchSettings& a, const io::WorkbenchSettings& b)
{
    QStringList d;
    auto number = [&](const char* name, double x, double y) {
        if (!sameValue(x, y))
            d << QStringLiteral("%1: %2 -> %3").arg(QLatin1String(name)).arg(x, 0, 'g', 17).arg(y, 0, 'g', 17);
    };
    number("mu", a.gravitationalParameter, b.gravitationalParameter);
    number("bodyRadius", a.bodyRadius, b.bodyRadius);
    number("parkingAltitude", a.parkingAltitude, b.parkingAltitude);
    number("parkingApogeeAltitude", a.parkingApogeeAltitude, b.parkingApogeeAltitude);
    number("thrustToWeight", a.thrustToWeight, b.thrustToWeight);
    number("specificImpulse", a.specificImpulse, b.specificImpulse);
    number("vinf", a.vinf, b.vinf);
    number("c3", a.c3, b.c3);
    number("lambda", a.lambda, b.lambda);
    number("transferTime", a.transferTime, b.transferTime);
    if (a.bodyKey != b.bodyKey || a.targetKind != b.targetKind || a.burns != b.burns || a.mode != b.mode
        || a.steering != b.steering || a.tradeoffMinBurns != b.tradeoffMinBurns || a.tradeoffMaxBurns != b.tradeoffMaxBurns
        || a.tradeoffPoints != b.tradeoffPoints || a.coppsBurn != b.coppsBurn)
        d << QStringLiteral("a discrete setting changed");
    return d.join(QStringLiteral("; "));
}

// The spin box shows `expected` to its decimals.
QString shows(const char* name, const LinkedParameter* p, double expected)
{
    const double half = 0.5 * std::pow(10.0, -p->spinBox()->decimals());
    const double shown = p->spinBox()->value();
    if (std::fabs(shown - expected) <= half * (1.0 + 1e-9) + 1e-12 * std::fabs(expected))
        return {};
    return QStringLiteral("%1 shows %2, expected %3").arg(QLatin1String(name)).arg(shown, 0, 'g', 17).arg(expected, 0, 'g', 17);
}
} // namespace

class TestUnitsRoundTrip : public QObject {
    Q_OBJECT
private slots:
    void everySettingSurvives_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<int>("kind");
        QTest::addColumn<double>("target"); // V_inf m/s, C3 m^2/s^2, or apogee altitude m
        QTest::addColumn<int>("mode");
        const int vinf = static_cast<int>(io::TargetKind::Vinf), c3 = static_cast<int>(io::TargetKind::C3),
                  apogee = static_cast<int>(io::TargetKind::Apogee);
        const QString presets = QStringLiteral(PERIGEE_TEST_DATA "/../../resources/presets/");
        const QString mars = presets + QStringLiteral("mars-departure.perigee");
        const QString lunar = presets + QStringLiteral("lunar-transfer.perigee");
        const QString thesis = presets + QStringLiteral("appendix-b.perigee");
        for (int mode : {static_cast<int>(ScheduleMode::TimeOpen), static_cast<int>(ScheduleMode::FixedLambda),
                         static_cast<int>(ScheduleMode::FixedTransferTime)}) {
            const QByteArray m = QByteArray::number(mode);
            // Cases: the Mars preset's C3 and a bound C3 of -26.698 km^2/s^2.
            QTest::newRow("mars preset c3 " + m) << mars << c3 << 14.06e6 << mode;
            QTest::newRow("mars c3 awkward " + m) << mars << c3 << 14.0601234567e6 << mode;
            QTest::newRow("bound c3 " + m) << lunar << c3 << -26.698e6 << mode;
            QTest::newRow("lunar preset c3 " + m) << lunar << c3 << -1.671e6 << mode;
            QTest::newRow("vinf " + m) << thesis << vinf << 1524.123456789 << mode;
            QTest::newRow("apogee " + m) << lunar << apogee << 463600.0e3 << mode;
        }
    }

    void everySettingSurvives()
    {
        QFETCH(QString, preset);
        QFETCH(int, kind);
        QFETCH(double, target);
        QFETCH(int, mode);
        auto w = guitest::makeWindow();
        const QString opened = w->openPreset(preset, QStringLiteral("case"));
        QVERIFY2(opened.isEmpty(), qPrintable(opened));
        io::WorkbenchSettings s = w->model()->settings();
        s.units = UnitSystem::SI;
        s.targetKind = static_cast<io::TargetKind>(kind);
        s.mode = static_cast<ScheduleMode>(mode);
        s.parkingAltitude = 407123.456;
        s.parkingApogeeAltitude = 1234567.891; // an ellipse (below every case's bound target)
        s.thrustToWeight = 0.1234567;
        s.specificImpulse = 901.2345678;
        s.lambda = -1234.56789;
        s.transferTime = 27.0123456 * 3600.0;
        double apogeeAltitude = 0.0;
        switch (s.targetKind) {
        case io::TargetKind::Vinf:
            s.vinf = target;
            s.c3 = target * target;
            break;
        case io::TargetKind::C3:
            s.c3 = target;
            s.vinf = target > 0.0 ? std::sqrt(target) : 0.0;
            break;
        case io::TargetKind::Apogee: {
            const double rp = s.bodyRadius + s.parkingAltitude, ra = s.bodyRadius + target;
            s.c3 = -2.0 * s.gravitationalParameter / (rp + ra); // -mu/a, a = (rp + ra)/2
            s.vinf = 0.0;
            apogeeAltitude = target;
            break;
        }
        }
        w->applySettings(s, 0, QStringLiteral("case"));
        const io::WorkbenchSettings original = w->model()->settings();
        QVERIFY2(settingsDifference(s, original).isEmpty(), qPrintable(settingsDifference(s, original)));

        ParameterPanel* panel = w->parameterPanel();
        QComboBox* units = panel->unitsCombo();
        for (UnitSystem u : {UnitSystem::Thesis, UnitSystem::SI, UnitSystem::Thesis, UnitSystem::SI}) {
            selectCombo(units, units->findData(static_cast<int>(u)));
            const io::WorkbenchSettings now = w->model()->settings();
            QCOMPARE(now.units, u);
            const QString diff = settingsDifference(original, now);
            QVERIFY2(diff.isEmpty(), qPrintable(diff));

            const bool si = u == UnitSystem::SI;
            const double length = si ? 1000.0 : kMile;               // km | mi
            const double speed = si ? 1.0 : kFoot;                   // m/s | ft/s
            const double energy = si ? 1.0e6 : kFoot * kFoot;        // km^2/s^2 | ft^2/s^2
            const double lambdaUnit = si ? 1.0 : kFoot;              // m | ft
            QStringList wrong;
            wrong << shows("altitude", panel->altitude(), original.parkingAltitude / length)
                  << shows("parking apogee", panel->parkingApogee(), original.parkingApogeeAltitude / length)
                  << shows("F/W", panel->thrustToWeight(), original.thrustToWeight)
                  << shows("Isp", panel->specificImpulse(), original.specificImpulse);
            switch (original.targetKind) {
            case io::TargetKind::Vinf: wrong << shows("V_inf", panel->vinf(), original.vinf / speed); break;
            case io::TargetKind::C3: wrong << shows("C3", panel->vinf(), original.c3 / energy); break;
            case io::TargetKind::Apogee: wrong << shows("apogee", panel->vinf(), apogeeAltitude / length); break;
            }
            if (original.mode == ScheduleMode::FixedLambda)
                wrong << shows("lambda", panel->lambda(), original.lambda / lambdaUnit);
            if (original.mode == ScheduleMode::FixedTransferTime)
                wrong << shows("T_s", panel->transferTime(), original.transferTime / 3600.0);
            wrong.removeAll(QString());
            QVERIFY2(wrong.isEmpty(), qPrintable(wrong.join(QStringLiteral("; "))));
        }
    }
};

QTEST_MAIN(TestUnitsRoundTrip)
#include "test_units_round_trip.moc"
