#pragma once
// The equation of motion of a constant-thrust burn in Boost.Odeint's shape, on a gravity field
// and a steering, in the plane or in space; the point-mass and zonal burns built on it; and the
// thrust centroid of such a burn. The state: position, velocity, mass fraction m/m0.
#include "perigee/astro/gravity.h"
#include "perigee/flight/steering.h"

#include <Eigen/Core>

#include <array>
#include <cmath>

namespace perigee {

// The state of a burn in D dimensions (2: the plane z = 0, 3: space): position (D),
// velocity (D), mass fraction m/m0.
template <int D>
using PoweredStateOf = std::array<double, 2 * D + 1>;
template <int D>
using VectorOf = Eigen::Matrix<double, D, 1>;

// The state vector integrated during a burn in space.
using PoweredState = PoweredStateOf<3>;

// The inverse-square field -mu r/|r|^3, in 2 or 3 dimensions.
struct PointMass {
    double mu = 1.0;
    template <class Vector>
    Vector acceleration(const Vector& r) const
    {
        const double r2 = r.squaredNorm();
        return (-mu / (r2 * std::sqrt(r2))) * r;
    }
};

// The one right-hand side of a constant-thrust burn, any consistent units:
//   r' = v, v' = g(r) + (a0/m) u(t, r, v), m' = -a0/c,
// m = m/m0, a0 = F/m0, g = gravity.acceleration(r) and u = steering.direction(t, r, v) a unit
// vector. Gravity and steering are the caller's (a field and a steering law of this package, or
// the design's pitch programmes in the plane).
template <int D, class Gravity, class Steering>
void poweredRates(const Gravity& gravity, const Steering& steering, double initialAcceleration, double exhaustVelocity,
                  const PoweredStateOf<D>& x, PoweredStateOf<D>& dxdt, double t)
{
    const VectorOf<D> r = Eigen::Map<const VectorOf<D>>(x.data());
    const VectorOf<D> v = Eigen::Map<const VectorOf<D>>(x.data() + D);
    const VectorOf<D> a = gravity.acceleration(r) + (initialAcceleration / x[2 * D]) * steering.direction(t, r, v);
    for (int i = 0; i < D; ++i) {
        dxdt[static_cast<std::size_t>(i)] = x[static_cast<std::size_t>(D + i)];
        dxdt[static_cast<std::size_t>(D + i)] = a[i];
    }
    dxdt[2 * D] = -initialAcceleration / exhaustVelocity; // d(m/m0)/dt = -(F/c)/m0
}

// Time from a constant-thrust burn's start to its thrust-acceleration centroid, s.
// a(t) = F/(m_s - mdot t) over [0, burnTime]; with tau_s = m_s/mdot and x = burnTime/tau_s,
//   t_c = burnTime (1/x + 1/ln(1 - x)) = burnTime (1/2 + x/12 + x^2/24 + 19 x^3/720 + ...).
// startAcceleration = F/m_s [m/s^2], exhaustVelocity = c [m/s] (tau_s = c/startAcceleration).
double thrustCentroidOffset(double burnTime, double startAcceleration, double exhaustVelocity);

// A constant-thrust burn in an inverse-square field steered by a steering law (poweredRates
// with PointMass{mu} and `steering`).
struct PoweredTwoBody {
    double mu = 1.0;
    double initialAcceleration = 0.0; // a0 = F/m0
    double exhaustVelocity = 1.0;     // c
    ThrustSteering steering;
    void operator()(const PoweredState& x, PoweredState& dxdt, double t) const;
};

// A constant-thrust burn in the zonal field (poweredRates with the field). The thrust direction
// of the steering law is projected onto the instantaneous orbit plane (normal r x v): J2 turns
// the plane during a burn and the thrust stays in it. With J2 = 0 the plane is fixed, the
// projection is the identity and this equals PoweredTwoBody. A pitch programme's thrust
// (PitchProgramme::direction) is in the instantaneous plane by construction, and in the plane
// z = 0 it is the design's planar thrust.
struct PoweredZonal {
    ZonalField field;
    double initialAcceleration = 0.0; // a0 = F/m0
    double exhaustVelocity = 1.0;     // c
    ThrustSteering steering;
    const PitchProgramme* pitch = nullptr; // when set, replaces `steering`
    void operator()(const PoweredState& x, PoweredState& dxdt, double t) const;
};

} // namespace perigee
