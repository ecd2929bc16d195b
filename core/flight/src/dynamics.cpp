#include "perigee/flight/dynamics.h"

#include "perigee/base/error.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <string>

namespace perigee {

using Eigen::Vector3d;

void PoweredTwoBody::operator()(const PoweredState& x, PoweredState& dxdt, double t) const
{
    const Vector3d r(x[0], x[1], x[2]);
    const Vector3d v(x[3], x[4], x[5]);
    const double r2 = r.squaredNorm();
    const double gravity = -mu / (r2 * std::sqrt(r2));
    const Vector3d u = steering.direction(t, r, v);
    const double thrust = initialAcceleration / x[6]; // F/m = (F/m0)/(m/m0)
    dxdt[0] = v.x();
    dxdt[1] = v.y();
    dxdt[2] = v.z();
    dxdt[3] = gravity * r.x() + thrust * u.x();
    dxdt[4] = gravity * r.y() + thrust * u.y();
    dxdt[5] = gravity * r.z() + thrust * u.z();
    dxdt[6] = -initialAcceleration / exhaustVelocity; // d(m/m0)/dt = -(F/c)/m0
}
double thrustCentroidOffset(double burnTime, double startAcceleration, double exhaustVelocity)
{
    requireAbove("burnTime", burnTime, 0.0, std::numeric_limits<double>::max(), "s");
    requireAbove("startAcceleration", startAcceleration, 0.0, std::numeric_limits<double>::max(), "m/s^2");
    requireAbove("exhaustVelocity", exhaustVelocity, 0.0, std::numeric_limits<double>::max(), "m/s");
    // A-16 for a(t) = F/(m_s - mdot t): int t a dt = (c/mdot)(m_s ln(m_s/m_e) - (m_s - m_e)),
    // int a dt = c ln(m_s/m_e); their ratio is tau_s - c Tb/dV with tau_s = m_s/mdot = c/a_s.
    const double massTime = exhaustVelocity / startAcceleration; // tau_s, s
    const double x = burnTime / massTime;
    if (!(x < 1.0))
        throw Error("burnTime is out of range: a burn of that length would spend the whole mass (it must be < c/a = " +
                    std::to_string(massTime) + " s)");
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
    const Vector3d r(x[0], x[1], x[2]);
    const Vector3d v(x[3], x[4], x[5]);
    Vector3d u;
    if (pitch) {
        const Vector3d radial = r.normalized();
        const double theta = pitch->pitchAt(t);
        u = std::cos(theta) * r.cross(v).normalized().cross(radial) + std::sin(theta) * radial;
    } else {
        u = steering.direction(t, r, v);
    }
    if (field.hasJ2() && !pitch) {
        const Vector3d normal = r.cross(v).normalized();
        u = (u - u.dot(normal) * normal).normalized();
    }
    const Vector3d a = field.acceleration(r) + (initialAcceleration / x[6]) * u;
    dxdt[0] = v.x();
    dxdt[1] = v.y();
    dxdt[2] = v.z();
    dxdt[3] = a.x();
    dxdt[4] = a.y();
    dxdt[5] = a.z();
    dxdt[6] = -initialAcceleration / exhaustVelocity;
}
} // namespace perigee
