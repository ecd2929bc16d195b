#pragma once
// Odeint right-hand sides of a constant-thrust burn (point mass, and the zonal field), and the
// thrust centroid of such a burn. The state: position, velocity, mass fraction m/m0.
#include "perigee/astro/gravity.h"
#include "perigee/flight/steering.h"

#include <Eigen/Core>

#include <array>

namespace perigee {

// The state vector integrated during a burn: position (3), velocity (3), mass fraction m/m0.
using PoweredState = std::array<double, 7>;

// Time from a constant-thrust burn's start to its thrust-acceleration centroid, s.
// a(t) = F/(m_s - mdot t) over [0, burnTime]; with tau_s = m_s/mdot and x = burnTime/tau_s,
//   t_c = burnTime (1/x + 1/ln(1 - x)) = burnTime (1/2 + x/12 + x^2/24 + 19 x^3/720 + ...).
// startAcceleration = F/m_s [m/s^2], exhaustVelocity = c [m/s] (tau_s = c/startAcceleration).
double thrustCentroidOffset(double burnTime, double startAcceleration, double exhaustVelocity);

// Odeint right-hand side of a constant-thrust burn in an inverse-square field, in any
// consistent units: r' = v, v' = -mu r/|r|^3 + (a0/m) u, m' = -a0/c, with m = m/m0 and
// a0 = F/m0.
struct PoweredTwoBody {
    double mu = 1.0;
    double initialAcceleration = 0.0; // a0 = F/m0
    double exhaustVelocity = 1.0;     // c
    ThrustSteering steering;
    void operator()(const PoweredState& x, PoweredState& dxdt, double t) const;
};

// Odeint right-hand side of a constant-thrust burn in the zonal field (the state of
// PoweredTwoBody: position, velocity, m/m0). The thrust direction of the steering law is
// projected onto the instantaneous orbit plane (normal r x v): J2 turns the plane during a
// burn and the thrust stays in it. With J2 = 0 the plane is fixed, the projection is the
// identity and this equals PoweredTwoBody. With a pitch programme the thrust is
// cos(pitch) (n x r^) + sin(pitch) r^, n = r x v / |r x v|: in the instantaneous plane by
// construction, and in the plane z = 0 it is the design engine's planar thrust.
struct PoweredZonal {
    ZonalField field;
    double initialAcceleration = 0.0; // a0 = F/m0
    double exhaustVelocity = 1.0;     // c
    ThrustSteering steering;
    const PitchProgramme* pitch = nullptr; // when set, replaces `steering`
    void operator()(const PoweredState& x, PoweredState& dxdt, double t) const;
};

} // namespace perigee
