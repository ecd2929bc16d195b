// The flight package's shared pieces, each against a derivation stated here: the pitch
// programme's thrust direction in two and three dimensions, the outward bracket search, and the
// fixed-grid integration loop (its order, by step halving on x' = x, whose solution is e^t).
#include "perigee/flight/integrate.h"
#include "perigee/flight/roots.h"
#include "perigee/flight/steering.h"

#include <Eigen/Geometry>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include <QTest>

#include <array>
#include <cmath>
#include <limits>

using namespace perigee;

class TestFlightBlocks : public QObject {
    Q_OBJECT
private slots:
    void pitchPolynomialInNormalisedTime()
    {
        // pitch(t) = sum c_j s^j with s = 2 (t - ignition)/timeScale - 1: at t = ignition +
        // 0.75 timeScale, s = 0.5, so 0.1 + 0.2 (0.5) - 0.4 (0.25) = 0.1.
        PitchProgramme p{{0.1, 0.2, -0.4}, 10.0, 8.0};
        QVERIFY(std::fabs(p.pitchAt(16.0) - 0.1) < 1e-15);
        QVERIFY(std::fabs(p.pitchAt(10.0) - (0.1 - 0.2 - 0.4)) < 1e-15); // s = -1
    }

    void pitchDirectionInThePlaneAndInSpace()
    {
        const double theta = 0.3;
        PitchProgramme p{{theta}, 0.0, 1.0};
        // r = x, v = y (prograde about +z): the horizontal is y, so u = (sin theta, cos theta).
        const Eigen::Vector2d u2 = p.direction(0.0, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0));
        QVERIFY((u2 - Eigen::Vector2d(std::sin(theta), std::cos(theta))).norm() < 1e-15);
        // Moving the other way (v = -y) the prograde horizontal is -y.
        const Eigen::Vector2d back = p.direction(0.0, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, -1.0));
        QVERIFY((back - Eigen::Vector2d(std::sin(theta), -std::cos(theta))).norm() < 1e-15);
        const Eigen::Vector3d u3 = p.direction(0.0, Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(0.0, 1.0, 0.0));
        QVERIFY((u3 - Eigen::Vector3d(std::sin(theta), std::cos(theta), 0.0)).norm() < 1e-15);
        // Any planar state: the 3-D direction of the state embedded at z = 0 is the 2-D one.
        const Eigen::Vector2d r(0.7, -1.3), v(0.4, 0.9);
        const Eigen::Vector2d a = p.direction(0.0, r, v);
        const Eigen::Vector3d b = p.direction(0.0, Eigen::Vector3d(r.x(), r.y(), 0.0), Eigen::Vector3d(v.x(), v.y(), 0.0));
        QVERIFY((Eigen::Vector3d(a.x(), a.y(), 0.0) - b).norm() < 1e-14);
        QVERIFY(std::fabs(a.norm() - 1.0) < 1e-15);
        // The angle above the horizontal is theta: u . r^ = sin theta.
        QVERIFY(std::fabs(a.dot(r.normalized()) - std::sin(theta)) < 1e-15);
    }

    void bracketSearchGrowsOutward()
    {
        // From 0 with step 0.1 growing by 2: 0 -> 0.1 -> 0.3 -> 0.7, so the root 0.35 of an
        // increasing g is bracketed by [0.3, 0.7] after four evaluations.
        int calls = 0;
        auto up = [&](double x) { ++calls; return x - 0.35; };
        const detail::Bracket b = detail::expandBracket(up, 0.0, -1.0, 1.0, 0.1, 2.0);
        QVERIFY(b.found);
        QVERIFY(std::fabs(b.lo - 0.3) < 1e-15 && std::fabs(b.hi - 0.7) < 1e-15);
        QVERIFY(b.glo <= 0.0 && b.ghi >= 0.0);
        QCOMPARE(calls, 4);
        // Downward for a root below the start: [-0.7, -0.3].
        const detail::Bracket d = detail::expandBracket([](double x) { return x + 0.35; }, 0.0, -1.0, 1.0, 0.1, 2.0);
        QVERIFY(d.found);
        QVERIFY(std::fabs(d.lo + 0.7) < 1e-15 && std::fabs(d.hi + 0.3) < 1e-15);
        // No root inside the bounds: the search stops at the bound, not found.
        const detail::Bracket none = detail::expandBracket([](double x) { return x + 5.0; }, 0.0, -1.0, 1.0, 0.1, 2.0);
        QVERIFY(!none.found);
        QCOMPARE(none.lo, -1.0);
        // A g that is not finite stops the search.
        const detail::Bracket nan = detail::expandBracket([](double) { return std::numeric_limits<double>::quiet_NaN(); },
                                                          0.0, -1.0, 1.0, 0.1, 2.0);
        QVERIFY(!nan.found);
        // TOMS 748 on the bracket finds the root.
        int evaluations = 0;
        const double root = detail::refineRoot(up, b.lo, b.hi, b.glo, b.ghi, evaluations);
        QVERIFY(std::fabs(root - 0.35) < 1e-13);
    }

    void fixedGridIsFourthOrderWithRk4()
    {
        // x' = x from x(0) = 1 to t = 1 on n equal steps: the error of RK4 falls 16-fold per
        // halving (order 4), and the end is e to 1e-8 at n = 64.
        using State = std::array<double, 1>;
        auto error = [](long n, long* charges, long* observed) {
            boost::numeric::odeint::runge_kutta4<State> stepper;
            State x{1.0};
            const double end = detail::integrateOnGrid(
                stepper, [](const State& s, State& d, double) { d[0] = s[0]; }, x, 0.0, n,
                [n](long i) { return static_cast<double>(i) / static_cast<double>(n); },
                [observed](double, const State&) { ++*observed; }, [charges] { ++*charges; });
            return std::make_pair(end, x[0] - std::exp(1.0));
        };
        long charges = 0, observed = 0;
        const auto [end, e32] = error(32, &charges, &observed);
        QCOMPARE(end, 1.0);
        QCOMPARE(charges, 32L);
        QCOMPARE(observed, 32L);
        const auto e64 = error(64, &charges, &observed).second;
        const double ratio = e32 / e64;
        QVERIFY2(ratio > 15.0 && ratio < 17.0, qPrintable(QString::number(ratio)));
        QVERIFY(std::fabs(e64) < 1e-8);
    }
};

QTEST_MAIN(TestFlightBlocks)
#include "test_flight_blocks.moc"
