#include "perigee/flight/dynamics.h"

#include "perigee/base/error.h"
#include "perigee/base/limits.h"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace perigee {

using Eigen::Vector3d;

namespace {

// A steering law's thrust projected onto the instantaneous orbit plane when J2 turns it, or a
// pitch programme's.
struct InPlane {
    const ThrustSteering& steering;
    const PitchProgramme* pitch;
    bool projected;

    Vector3d direction(double t, const Vector3d& r, const Vector3d& v) const
    {
        if (pitch)
            return pitch->direction(t, r, v);
        Vector3d u = steering.direction(t, r, v);
        if (projected) {
            const Vector3d normal = r.cross(v).normalized();
            u = (u - u.dot(normal) * normal).normalized();
        }
        return u;
    }
};

} // namespace

void PoweredTwoBody::operator()(const PoweredState& x, PoweredState& dxdt, double t) const
{
    poweredRates<3>(PointMass{mu}, steering, initialAcceleration, exhaustVelocity, x, dxdt, t);
}

double thrustCentroidOffset(double burnTime, double startAcceleration, double exhaustVelocity)
{
    requirePositive("burnTime", burnTime, limits::maxFinite, Quantity::Time);
    requirePositive("startAcceleration", startAcceleration, limits::maxFinite, Quantity::Acceleration);
    requirePositive("exhaustVelocity", exhaustVelocity, limits::maxFinite, Quantity::Speed);
    // A-16 for a(t) = F/(m_s - mdot t): int t a dt = (c/mdot)(m_s ln(m_s/m_e) - (m_s - m_e)),
    // int a dt = c ln(m_s/m_e); their ratio is tau_s - c Tb/dV with tau_s = m_s/mdot = c/a_s.
    const double massTime = exhaustVelocity / startAcceleration; // tau_s, s
    const double x = burnTime / massTime;
    if (!(x < 1.0))
        throw Error("burnTime is out of range: a burn of that length would spend the whole mass (it must be < c/a = " +
                    Reason(decimals(massTime, Quantity::Time, 3)) + ")");
    // 1/x + 1/ln(1-x) loses ~eps/x to cancellation; below x = 1e-3 the Gregory series
    // (coefficients of 1/ln(1-x)) truncated after x^4 is exact to ~x^5 < 1e-15.
    double ratio = 0.0;
    if (x < 1e-3)
        ratio = 0.5 + x * (1.0 / 12.0 + x * (1.0 / 24.0 + x * (19.0 / 720.0 + x * 3.0 / 160.0)));
    else
        ratio = 1.0 / x + 1.0 / std::log1p(-x);
    return burnTime * ratio;
}
void PoweredZonal::operator()(const PoweredState& x, PoweredState& dxdt, double t) const
{
    poweredRates<3>(field, InPlane{steering, pitch, field.hasJ2() && !pitch}, initialAcceleration, exhaustVelocity, x, dxdt, t);
}
} // namespace perigee
