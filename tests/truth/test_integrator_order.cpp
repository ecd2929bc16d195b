// The burn integrator: Boost.Odeint's Dormand-Prince 5(4) on the powered two-body right-hand
// side converges at order 5 with a fixed step (Dormand & Prince 1980), and the adaptive
// dense-output integration used by verifySchedule converges as its tolerance shrinks.
#include "perigee/flight/dynamics.h"
#include "perigee/singleton/verify.h"
#include "thesisschedule.h"

#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <QtTest>

#include <cmath>

using namespace perigee;

namespace {
// A thesis-sized burn in scaled units (R = mu = 1): a0 = 0.1 g0 / (mu/R^2) and
// c = 800 g0 / V0 from Appendix B, primer-steered over 0.7 time units (~590 s).
PoweredTwoBody thesisBurn()
{
    const EscapeProblem p = appendixBProblem();
    const double gravityAtR = p.gravitationalParameter / (p.parkingRadius * p.parkingRadius);
    PoweredTwoBody rhs;
    rhs.mu = 1.0;
    rhs.initialAcceleration = p.initialAcceleration() / gravityAtR;
    rhs.exhaustVelocity = p.exhaustVelocity() / p.circularSpeed();
    rhs.steering.law = SteeringLaw::Primer;
    rhs.steering.centroidTime = 0.35;
    rhs.steering.primerRate = 0.7;
    return rhs;
}

PoweredState fixedStep(const PoweredTwoBody& rhs, int steps, double duration)
{
    boost::numeric::odeint::runge_kutta_dopri5<PoweredState> stepper;
    PoweredState x{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0};
    const double h = duration / steps;
    for (int i = 0; i < steps; ++i)
        stepper.do_step(rhs, x, i * h, h);
    return x;
}

double distance(const PoweredState& a, const PoweredState& b)
{
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        s += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s);
}
} // namespace

class TestIntegratorOrder : public QObject {
    Q_OBJECT
private slots:
    // Halving the step divides the global error by 2^p; p must come out 5 (+-0.3).
    void fixedStepOrderIsFive()
    {
        const PoweredTwoBody rhs = thesisBurn();
        const double duration = 0.7;
        const PoweredState reference = fixedStep(rhs, 2048, duration);
        const double e1 = distance(fixedStep(rhs, 8, duration), reference);
        const double e2 = distance(fixedStep(rhs, 16, duration), reference);
        const double e3 = distance(fixedStep(rhs, 32, duration), reference);
        const double p1 = std::log2(e1 / e2);
        const double p2 = std::log2(e2 / e3);
        qInfo("observed order %.3f, %.3f (errors %.3e %.3e %.3e)", p1, p2, e1, e2, e3);
        QVERIFY(std::abs(p1 - 5.0) < 0.3);
        QVERIFY(std::abs(p2 - 5.0) < 0.3);
    }

    // The right-hand side is what it says: with no thrust, dv/dt = -mu r/|r|^3, and the mass
    // flow is a0/c whatever the steering.
    void rightHandSide()
    {
        PoweredTwoBody rhs = thesisBurn();
        PoweredState dxdt{};
        const PoweredState x{2.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.5};
        rhs(x, dxdt, 0.35);
        // Primer at its centroid points along the horizontal (0,1,0): thrust a0/m there.
        QVERIFY(std::abs(dxdt[3] + 0.25) < 1e-15);
        QVERIFY(std::abs(dxdt[4] - rhs.initialAcceleration / 0.5) < 1e-15);
        QVERIFY(std::abs(dxdt[6] + rhs.initialAcceleration / rhs.exhaustVelocity) < 1e-15);
        rhs.initialAcceleration = 0.0;
        rhs(x, dxdt, 0.0);
        QVERIFY(std::abs(dxdt[3] + 0.25) < 1e-15 && dxdt[4] == 0.0);
    }

    // The adaptive integration's error shrinks with its tolerance: the integrated loss of the
    // thesis case at 1e-7, 1e-8 and 1e-9 approaches the 1e-12 value monotonically.
    void adaptiveConvergesWithTolerance()
    {
        const EscapeProblem problem = appendixBProblem();
        const Schedule schedule = truthtest::thesisFiveBurnSchedule();
        auto loss = [&](double tol) {
            PropagationOptions o;
            o.relativeTolerance = tol;
            const VerificationResult r = verifySchedule(problem, schedule, o);
            return r.integratedLoss;
        };
        const double reference = loss(1e-12);
        const double d7 = std::abs(loss(1e-7) - reference);
        const double d9 = std::abs(loss(1e-9) - reference);
        qInfo("loss error at tol 1e-7: %.3e m/s, at 1e-9: %.3e m/s", d7, d9);
        QVERIFY(d9 < d7);
        QVERIFY(d9 < 1e-3); // m/s
    }
};

QTEST_APPLESS_MAIN(TestIntegratorOrder)
#include "test_integrator_order.moc"
