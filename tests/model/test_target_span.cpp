// What the target control spans, without widgets. Expected values are derived here: the target
// energy lies in (-mu/R, 200 mu/R] (above the parking circle's own energy, up to
// V_inf = 10 VE with VE^2 = 2 mu/R); an ellipse with perigee at R and energy C3 has a = -mu/C3
// and apogee radius 2a - R; the slider spans what the offered N reach with every burn short.
#include "model_cases.h"

#include "perigee/model/targetspan.h"

#include <QtTest>

#include <cmath>

using namespace perigee;
using namespace perigee::model;
using io::TargetKind;
using io::WorkbenchSettings;

class TestTargetSpan : public QObject {
    Q_OBJECT
private slots:
    void vinfUpToTenEscapeSpeeds()
    {
        WorkbenchSettings s = model_cases::lunarVehicle();
        s.targetKind = TargetKind::Vinf;
        s.vinf = 3750.0;
        const TargetSpan span = targetSpan({}, s); // no N reaches: the slider's own span
        const double escape = std::sqrt(2.0 * s.gravitationalParameter / s.parkingRadius());
        QCOMPARE(span.quantity, Quantity::Speed);
        QCOMPARE(span.sliderMin, 0.0);
        QCOMPARE(span.sliderMax, 15000.0);
        QCOMPARE(span.typedMin, 0.0);
        QVERIFY(std::abs(span.typedMax - 10.0 * escape) <= 1e-9 * escape);
        QCOMPARE(span.value, 3750.0);
    }

    void c3UpToTheShortBurnReach()
    {
        WorkbenchSettings s = model_cases::lunarVehicle();
        s.targetKind = TargetKind::C3;
        s.c3 = 1.0e6;
        FamilyRange reachesFar;
        reachesFar.exists = true;
        reachesFar.maxC3 = 50.0e6;
        reachesFar.maxC3ShortBurn = 20.0e6;
        FamilyRange unreached; // exists false: ignored however far its numbers go
        unreached.maxC3 = 90.0e6;
        unreached.maxC3ShortBurn = 90.0e6;
        const TargetSpan span = targetSpan({reachesFar, unreached}, s);
        const double muOverR = s.gravitationalParameter / s.parkingRadius();
        QCOMPARE(span.quantity, Quantity::C3);
        QVERIFY(std::abs(span.sliderMin - 0.999 * -muOverR) <= 1e-9 * muOverR); // just inside -mu/R
        QCOMPARE(span.sliderMax, 20.0e6);                                     // short burns' reach
        QVERIFY(std::abs(span.typedMax - 200.0 * muOverR) <= 1e-9 * muOverR);
        QCOMPARE(span.value, 1.0e6);
        // A current value beyond the reach widens the slider to hold it.
        s.c3 = 30.0e6;
        QCOMPARE(targetSpan({reachesFar}, s).sliderMax, 30.0e6);
    }

    void apogeeAltitudeOfTheEllipse()
    {
        WorkbenchSettings s = model_cases::lunarVehicle();
        s.targetKind = TargetKind::Apogee;
        s.c3 = -1.671e6;
        const double a = s.gravitationalParameter / 1.671e6;
        const double altitude = 2.0 * a - s.parkingRadius() - s.bodyRadius;
        const TargetSpan span = targetSpan({}, s);
        QCOMPARE(span.quantity, Quantity::Distance);
        QVERIFY(std::abs(span.value - altitude) <= 1e-9 * altitude);
        QCOMPARE(span.sliderMin, s.parkingAltitude + 1.0e3);     // 1 km above the parking orbit
        QCOMPARE(span.sliderMax, 1.0e3 * s.parkingRadius());     // a thousand parking radii
        QVERIFY(std::isnan(span.typedMin) && std::isnan(span.typedMax));
    }
};

QTEST_GUILESS_MAIN(TestTargetSpan)
#include "test_target_span.moc"
