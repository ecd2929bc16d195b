#pragma once

#include "perigee/astro/kepler.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

// Point-mass plus J2 gravity in a body's equatorial inertial frame (z along the pole, J2's
// axis; x along the ascending node of the body's equator on the ICRF equator, IAU
// convention; for Earth this is EME2000 with precession ignored). Right-hand sides in
// Boost.Odeint's shape for coasts and constant-thrust burns. SI at the API edges; the
// departure code calls them in scaled units (mu = 1, lengths in R), which is why every
// struct carries its own mu and reference radius.
namespace perigee {

// The zonal field: U = -mu/r [1 - J2 (Re/r)^2 P2(z/r)], P2(s) = (3 s^2 - 1)/2.
struct ZonalField {
    double gravitationalParameter = 0.0; // mu
    double j2 = 0.0;                     // 0: point mass
    double referenceRadius = 0.0;        // Re of the gravity model (not the mean radius)

    // -grad U:
    //   a = -mu r/r^3 [1 + (3/2) J2 (Re/r)^2 (1 - 5 z^2/r^2)] - (3 mu J2 Re^2 / r^5) z e_z
    Eigen::Vector3d acceleration(const Eigen::Vector3d& r) const;
    double potential(const Eigen::Vector3d& r) const;                       // U per unit mass
    double energy(const Eigen::Vector3d& r, const Eigen::Vector3d& v) const; // v^2/2 + U
    bool hasJ2() const { return j2 != 0.0; }
};

// A body's J2 with the reference radius of the model it comes from, and the citation.
struct Oblateness {
    std::string bodyKey;          // matches CentralBody::key
    double j2 = 0.0;
    double referenceRadius = 0.0; // m
    std::string source;
};

// nullptr when the body key (case-insensitive) has no J2 entry.
const Oblateness* findOblateness(const std::string& bodyKey);

// Throws perigee::Error unless |j2| <= limits::maxAbsJ2 and, when j2 != 0, the reference
// radius is within its limits.
void validateZonalField(const ZonalField& field);

using CoastState = std::array<double, 6>; // position, velocity

// Odeint right-hand side of a coast: r' = v, v' = a_zonal(r).
struct ZonalCoast {
    ZonalField field;
    void operator()(const CoastState& x, CoastState& dxdt, double t) const;
};

// The state dt later on a coast in the zonal field, integrated with Dormand-Prince 5(4)
// (relative and absolute tolerance `tolerance` on the state scaled by |r0| and |v0|).
// SI. Throws perigee::Error for a bad field, tolerance outside 1e-14 .. 1e-3, or dt not finite.
OrbitState propagateZonal(const ZonalField& field, const OrbitState& state, double dt, double tolerance = 1e-10);

} // namespace perigee
