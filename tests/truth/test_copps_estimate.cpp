// Copps (1965) time-to-go and delta-v: the estimate against the "actual" burn (eq. 4
// integrated with a constant-thrust engine), the degenerate cases by their derived limits,
// the unusable case, and bad input.
#include "perigee/base/error.h"
#include "perigee/copps/copps.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>

using namespace perigee;
using Eigen::Vector3d;

Q_DECLARE_METATYPE(perigee::CoppsInput)

namespace {
// Eq. (24) exactly as printed, with the roots of (9) (Copps eqs. 2, 3, 9): for generic data only.
double printedEquation24(const CoppsInput& in)
{
    const Vector3d& vg = in.velocityToBeGained;
    const Vector3d& b = in.bVector;
    const double kp = b.dot(vg) / vg.dot(vg);                         // (2)
    const double kpp2 = b.dot(b) / vg.dot(vg) - kp * kp;              // (3)
    const double s = kp - 1.0 / in.massTimeConstant;
    const double l1 = 0.5 * s + 0.5 * std::sqrt(s * s + 2.0 * kpp2);
    const double l2 = 0.5 * s - 0.5 * std::sqrt(s * s + 2.0 * kpp2);
    const double omega = kpp2 * vg.norm() / (2.0 * in.thrustAcceleration); // (21)
    return std::log(l2 * (l1 + omega) / (l1 * (l2 + omega))) / (l1 - l2);
}

// The estimate's error budget against eq. (4) with a rocket, derived from what Copps drops:
// (i) the binomial expansion (5) drops a(1 - x/2 - sqrt(1-x)) <= a x^2/(8(1-x)),
//     x = K''^2 v_g^2/a^2 <= x0 = (K'' v_g0/a_T0)^2, which integrates to at most
//     K''^4 v_g0^4 T/(8 a_T0^3 (1 - x0));
// (ii) the thrust profile. With u = int a dt the delivered delta-v, the rocket has
//     a(u) = a0 e^{u/c} and Copps's a0 e^{t/tau} has a(u) = a0 (1 + u/c) (c = a0 tau), so
//     delta-v = v_g0 + int (K' v_g/a + K''^2 v_g^2/(2a^2)) du differs between them by at
//     most that integral's bound (|K'| v_g0/a0 + K''^2 v_g0^2/(2 a0^2)) dv times
//     (e^U/(1+U))^2 - 1, U = dv/c.
// Twice their sum (the bounds are on leading terms), plus the integration tolerance.
double deltaVTolerance(const CoppsInput& in, double burnTime, double deltaV)
{
    const double v0 = in.velocityToBeGained.norm();
    const double a0 = in.thrustAcceleration;
    const double kp = in.bVector.dot(in.velocityToBeGained) / (v0 * v0);
    const double kpp2 = in.bVector.cross(in.velocityToBeGained).squaredNorm() / std::pow(v0, 4);
    const double x0 = kpp2 * v0 * v0 / (a0 * a0);
    const double binomial = kpp2 * kpp2 * std::pow(v0, 4) * burnTime / (8.0 * std::pow(a0, 3) * (1.0 - x0));
    const double u = deltaV / (a0 * in.massTimeConstant);
    const double profile = (std::abs(kp) * v0 / a0 + kpp2 * v0 * v0 / (2.0 * a0 * a0)) * deltaV *
                           (std::pow(std::exp(u) / (1.0 + u), 2) - 1.0);
    return 2.0 * (binomial + profile) + 1e-9 * v0;
}
} // namespace

class TestCoppsEstimate : public QObject {
    Q_OBJECT
private slots:
    void againstIntegration_data()
    {
        QTest::addColumn<Vector3d>("vg");
        QTest::addColumn<Vector3d>("b");
        QTest::addColumn<double>("tau");
        QTest::addColumn<double>("at");
        // Flight-204-sized burns (~190 m/s in ~23 s, tau ~ 380 s as the memo's numbers imply)
        // and larger ones; b from a near-circular orbit is ~ omega^2 |V_g| t_go, up to g.
        QTest::newRow("along") << Vector3d(193, 0, 0) << Vector3d(0.3, 0, 0) << 390.0 << 8.0;
        QTest::newRow("against") << Vector3d(193, 0, 0) << Vector3d(-0.3, 0, 0) << 390.0 << 8.0;
        QTest::newRow("oblique 3-D") << Vector3d(150, 100, 20) << Vector3d(-0.2, 0.5, 0.1) << 390.0 << 8.0;
        QTest::newRow("oblique weak engine") << Vector3d(150, 100, 20) << Vector3d(0.4, -0.9, 0.3) << 300.0 << 3.0;
        QTest::newRow("long burn") << Vector3d(1000, 300, 0) << Vector3d(0.5, -2.0, 0) << 500.0 << 5.0;
        QTest::newRow("across") << Vector3d(0, 0, 400) << Vector3d(1.5, 0, 0) << 400.0 << 4.0;
    }
    void againstIntegration()
    {
        QFETCH(Vector3d, vg);
        QFETCH(Vector3d, b);
        QFETCH(double, tau);
        QFETCH(double, at);
        const CoppsInput in{vg, b, tau, at};
        const CoppsEstimate e = estimateTimeToGo(in);
        const CoppsIntegrated t = integrateCoppsBurn(in);
        QVERIFY(e.usable && t.completed);
        const double tol = deltaVTolerance(in, t.burnTime, t.deltaV);
        qInfo("T %.5f / %.5f s, dv %.5f / %.5f m/s, |ddv| %.2e <= %.2e", e.burnTime, t.burnTime, e.deltaV, t.deltaV,
              std::abs(e.deltaV - t.deltaV), tol);
        QVERIFY(std::abs(e.deltaV - t.deltaV) <= tol);
        // The time of burn is longer by the profile effect the memo describes: the same
        // delta-v takes tau ln(1 + dv/c) with a0 e^{t/tau} and tau (1 - e^{-dv/c}) with a
        // rocket; what remains is the delta-v error over at least a0.
        const double c = at * tau;
        const double profile = tau * std::log1p(t.deltaV / c) + tau * std::expm1(-t.deltaV / c);
        QVERIFY(e.burnTime > t.burnTime);
        QVERIFY(std::abs(e.burnTime - t.burnTime - profile) <= tol / at);
        // The general formula is eq. (24) as printed (which is 0/0 when b is parallel to V_g).
        if (b.cross(vg).norm() > 1e-3 * b.norm() * vg.norm())
            QVERIFY(std::abs(e.burnTime / printedEquation24(in) - 1.0) < 1e-11);
    }

    // b = 0: v_g' = -a_T. Copps: T = tau ln(1 + v/c) (a0 e^{t/tau} integrated), dv = v exactly;
    // rocket: T = tau (1 - e^{-v/c}), dv = v.
    void zeroB()
    {
        const CoppsInput in{{0, 300, 400}, {0, 0, 0}, 350.0, 6.0};
        const double v = 500.0;
        const double c = 6.0 * 350.0;
        const CoppsEstimate e = estimateTimeToGo(in);
        QVERIFY(e.usable);
        QVERIFY(std::abs(e.burnTime - 350.0 * std::log1p(v / c)) < 1e-12 * e.burnTime);
        QVERIFY(std::abs(e.deltaV - v) < 1e-10);
        const CoppsIntegrated t = integrateCoppsBurn(in);
        QVERIFY(t.completed);
        QVERIFY(std::abs(t.burnTime + 350.0 * std::expm1(-v / c)) < 1e-8);
        QVERIFY(std::abs(t.deltaV - v) < 1e-7);
    }

    // b parallel to V_g (K'' = 0, the removable 0/0 of eq. 24): v_g' = K' v_g - a0 e^{t/tau}
    // integrates to v_g e^{-K't} = v0 - a0 (1 - e^{-s t})/s, s = K' - 1/tau, so
    // T = -ln(1 - s v0/a0)/s, and T = v0/a0 when s = 0.
    void parallelB_data()
    {
        QTest::addColumn<double>("kPrime");
        QTest::newRow("K' > 1/tau") << 0.01;
        QTest::newRow("K' = 1/tau") << 1.0 / 400.0;
        QTest::newRow("0 < K' < 1/tau") << 0.001;
        QTest::newRow("K' < 0") << -0.004;
    }
    void parallelB()
    {
        QFETCH(double, kPrime);
        const Vector3d vg(120, -160, 0); // |V_g| = 200
        const double tau = 400.0;
        const double a0 = 5.0;
        const CoppsEstimate e = estimateTimeToGo({vg, kPrime * vg, tau, a0});
        QVERIFY(e.usable);
        QCOMPARE(e.kSecond, 0.0);
        const double s = kPrime - 1.0 / tau;
        const double expected = std::abs(s) < 1e-15 ? 200.0 / a0 : -std::log1p(-s * 200.0 / a0) / s;
        QVERIFY(std::isfinite(e.burnTime));
        QVERIFY(std::abs(e.burnTime - expected) < 1e-12 * expected);
        // Continuity: tilting b off V_g by eps, T(eps) - T(0) is O(eps^2) (T depends on K''^2).
        const Vector3d across(0, 0, 1);
        const double d1 = estimateTimeToGo({vg, kPrime * vg + 1e-4 * across, tau, a0}).burnTime - e.burnTime;
        const double d2 = estimateTimeToGo({vg, kPrime * vg + 1e-5 * across, tau, a0}).burnTime - e.burnTime;
        QVERIFY(std::abs(d1) < 1e-3 * expected);
        QVERIFY(std::abs(d1 / d2 - 100.0) < 1.0);
        // The printed form at small K'' tends to the same limit (cancellation aside).
        QVERIFY(std::abs(printedEquation24({vg, kPrime * vg + 1e-3 * across, tau, a0}) - expected) < 1e-3 * expected);
    }

    // No burn exists: the thrust cannot cancel b across V_g (a_T < K'' v_g), or b grows v_g
    // faster than the thrust removes it (K' = 0.02, s v0/a0 ~ 2 > 1). The memo's V3.
    void unusable()
    {
        const CoppsEstimate weak = estimateTimeToGo({{100, 0, 0}, {0, 30, 0}, 400.0, 10.0});
        QVERIFY(!weak.usable);
        QVERIFY(weak.reason.text().find("K''") != std::string::npos);
        QCOMPARE(weak.burnTime, 0.0);
        QVERIFY(!integrateCoppsBurn({{100, 0, 0}, {0, 30, 0}, 400.0, 10.0}).completed);
        const CoppsInput runaway{{100, 0, 0}, {2.0, 0, 0}, 1e9, 1.0};
        const CoppsEstimate e = estimateTimeToGo(runaway);
        QVERIFY(!e.usable);
        QVERIFY(e.reason.text().find("log") != std::string::npos);
        const CoppsIntegrated t = integrateCoppsBurn(runaway);
        QVERIFY(!t.completed);
        QVERIFY(!t.reason.empty());
    }

    void badInput_data()
    {
        QTest::addColumn<CoppsInput>("input");
        QTest::addColumn<QString>("names");
        QTest::newRow("a_T = 0") << CoppsInput{{1, 0, 0}, {0, 0, 0}, 100.0, 0.0} << "a_T";
        QTest::newRow("a_T < 0") << CoppsInput{{1, 0, 0}, {0, 0, 0}, 100.0, -1.0} << "a_T";
        QTest::newRow("tau = 0") << CoppsInput{{1, 0, 0}, {0, 0, 0}, 0.0, 1.0} << "tau";
        QTest::newRow("V_g = 0") << CoppsInput{{0, 0, 0}, {0, 0, 0}, 100.0, 1.0} << "V_g";
        QTest::newRow("b NaN") << CoppsInput{{1, 0, 0}, {0, NAN, 0}, 100.0, 1.0} << "b vector";
        // Finite but outside the ranges where eq. (24)'s intermediates stay finite (found by
        // the fuzzers: fuzz/regressions/verify/copps-*).
        QTest::newRow("tau = DBL_MIN") << CoppsInput{{0, 0, 4375}, {0, 0, 0}, 2.2250738585072014e-308, 1.0} << "tau";
        QTest::newRow("|b| = 4e169") << CoppsInput{{0, 0, 900}, {0, 3.96e169, 0}, 10.0, 1e-4} << "|b|";
        QTest::newRow("a_T denormal") << CoppsInput{{0, 0, 5000}, {0, 0, 0}, 100.0, 6.8e-312} << "a_T";
    }
    void badInput()
    {
        QFETCH(CoppsInput, input);
        QFETCH(QString, names);
        try {
            estimateTimeToGo(input);
            QFAIL("no exception");
        } catch (const Error& e) {
            QVERIFY2(QString::fromStdString(e.what()).contains(names), e.what());
        }
        QVERIFY_THROWS_EXCEPTION(perigee::Error, integrateCoppsBurn(input));
        QVERIFY_THROWS_EXCEPTION(perigee::Error, deltaVRemainingMeter(input));
    }
};

QTEST_APPLESS_MAIN(TestCoppsEstimate)
#include "test_copps_estimate.moc"
