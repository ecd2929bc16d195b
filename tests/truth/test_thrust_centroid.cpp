// The thrust-acceleration centroid of a constant-thrust burn (Singleton A-16): the closed form
// of thrustCentroidOffset against Gauss-Kronrod quadrature of a(t) = F/(m_s - mdot t).
#include "perigee/base/error.h"
#include "perigee/flight/dynamics.h"
#include "perigee/singleton/verify.h"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <QtTest>

#include <cmath>

using namespace perigee;

class TestThrustCentroid : public QObject {
    Q_OBJECT
private slots:
    void againstQuadrature_data()
    {
        QTest::addColumn<double>("fraction"); // burnTime / tau_s: the share of the mass burnt
        for (double x : {1e-7, 1e-4, 9.99e-4, 1.001e-3, 0.02, 0.0748, 0.3, 0.7, 0.95})
            QTest::newRow(QByteArray::number(x).constData()) << x;
    }
    void againstQuadrature()
    {
        QFETCH(double, fraction);
        const double c = 7845.32;        // m/s (800 s Isp)
        const double a = 0.980665;       // m/s^2 at ignition
        const double massTime = c / a;   // tau_s = m_s/mdot
        const double burnTime = fraction * massTime;
        auto accel = [&](double t) { return a / (1.0 - t / massTime); };
        using boost::math::quadrature::gauss_kronrod;
        const double impulse = gauss_kronrod<double, 61>::integrate(accel, 0.0, burnTime, 15, 1e-14);
        const double moment = gauss_kronrod<double, 61>::integrate([&](double t) { return t * accel(t); }, 0.0,
                                                                   burnTime, 15, 1e-14);
        const double expected = moment / impulse;
        const double got = thrustCentroidOffset(burnTime, a, c);
        QVERIFY2(std::abs(got - expected) < 1e-12 * burnTime,
                 qPrintable(QString("%1 vs %2").arg(got, 0, 'g', 17).arg(expected, 0, 'g', 17)));
        // Rising acceleration: the centroid is after the middle of the burn.
        QVERIFY(got > 0.5 * burnTime);
    }

    // Short-burn limit: t_c -> Tb/2 + Tb^2/(12 tau_s).
    void shortBurnLimit()
    {
        const double tau = 8000.0;
        const double tb = 1e-3;
        QVERIFY(std::abs(thrustCentroidOffset(tb, 1.0, tau) - (0.5 * tb + tb * tb / (12.0 * tau))) < 1e-18);
    }

    void badInput()
    {
        QVERIFY_THROWS_EXCEPTION(perigee::Error, thrustCentroidOffset(0.0, 1.0, 1000.0));
        QVERIFY_THROWS_EXCEPTION(perigee::Error, thrustCentroidOffset(1000.0, 1.0, 1000.0)); // spends the whole mass
        QVERIFY_THROWS_EXCEPTION(perigee::Error, thrustCentroidOffset(10.0, -1.0, 1000.0));
    }
};

QTEST_APPLESS_MAIN(TestThrustCentroid)
#include "test_thrust_centroid.moc"
