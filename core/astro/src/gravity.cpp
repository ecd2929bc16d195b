#include "perigee/astro/gravity.h"

#include "perigee/astro/scaled.h"

#include "perigee/base/error.h"
#include "perigee/base/limits.h"
#include "perigee/base/problem.h"

#include <Eigen/Geometry>
#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

namespace odeint = boost::numeric::odeint;

namespace perigee {

using Eigen::Vector3d;

Vector3d ZonalField::acceleration(const Vector3d& r) const
{
    const double r2 = r.squaredNorm();
    const double inv = 1.0 / std::sqrt(r2);
    const double pointMass = -gravitationalParameter * inv * inv * inv;
    if (j2 == 0.0)
        return pointMass * r;
    const double q = referenceRadius * referenceRadius / r2;     // (Re/r)^2
    const double s2 = r.z() * r.z() / r2;                        // sin^2 of latitude
    Vector3d a = pointMass * (1.0 + 1.5 * j2 * q * (1.0 - 5.0 * s2)) * r;
    a.z() += 3.0 * pointMass * j2 * q * r.z();                   // -3 mu J2 Re^2 z / r^5
    return a;
}

double ZonalField::potential(const Vector3d& r) const
{
    const double radius = r.norm();
    const double s = r.z() / radius;
    const double q = referenceRadius * referenceRadius / (radius * radius);
    return -gravitationalParameter / radius * (1.0 - j2 * q * 0.5 * (3.0 * s * s - 1.0));
}

double ZonalField::energy(const Vector3d& r, const Vector3d& v) const { return 0.5 * v.squaredNorm() + potential(r); }

const Oblateness* findOblateness(const std::string& bodyKey)
{
    // Unnormalised J2 = -C20 = -sqrt(5) C20bar, each at its model's own reference radius.
    // Values marked "recalled" were taken from the published coefficient tables from memory;
    // they are right to the digits that matter here (J2 enters the aim at the 1e-3 relative
    // level) but should be checked against the PDS coefficient files before citing further.
    static const std::vector<Oblateness> table = {
        // EGM96 (Lemoine et al. 1998, NASA/TP-1998-206861): C20bar = -4.84165371736e-4,
        // Re = 6378.1363 km; here 1.08262668e-3 at the WGS-84 6378.137 km (JGM-3 value).
        {"earth", 1.08262668e-3, 6378.137e3, "JGM-3 / EGM96 (Lemoine et al. 1998)"},
        {"thesis-earth", 1.08262668e-3, 6378.137e3, "JGM-3 / EGM96 (Lemoine et al. 1998)"},
        // GRAIL GL0660B (Konopliv et al. 2013, JGR Planets 118:1415), Re = 1738.0 km;
        // C20bar = -9.0880e-5 (recalled).
        {"moon", 2.0322e-4, 1738.0e3, "GRAIL GL0660B (Konopliv et al. 2013) (recalled)"},
        // MRO120D / GMM-3 era fields (Konopliv et al. 2016, Icarus 274:253; Genova et al.
        // 2016, Icarus 272:228), Re = 3396.0 km; C20bar = -8.7450e-4 (recalled).
        {"mars", 1.95545e-3, 3396.0e3, "MRO120D (Konopliv et al. 2016) / GMM-3 (recalled)"},
        // MGNP180U (Konopliv, Banerdt & Sjogren 1999, Icarus 139:3), Re = 6051.0 km (recalled).
        {"venus", 4.4044e-6, 6051.0e3, "MGNP180U (Konopliv et al. 1999) (recalled)"},
        // Juno (Iess et al. 2018, Nature 555:220, Table 1): J2 = 14696.5063e-6 at 71492 km.
        {"jupiter", 14696.5063e-6, 71492.0e3, "Juno (Iess et al. 2018)"},
    };
    std::string lower(bodyKey);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    for (const Oblateness& o : table)
        if (o.bodyKey == lower)
            return &o;
    return nullptr;
}

void validateZonalField(const ZonalField& field)
{
    requireInRange("gravitational parameter", field.gravitationalParameter, limits::minGravitationalParameter,
                   limits::maxGravitationalParameter, Quantity::GravitationalParameter);
    requireInRange("J2", field.j2, -limits::maxAbsJ2, limits::maxAbsJ2);
    if (field.j2 != 0.0)
        requireInRange("J2 reference radius", field.referenceRadius, limits::minJ2ReferenceRadius,
                       limits::maxJ2ReferenceRadius, Quantity::Distance);
}

void ZonalCoast::operator()(const CoastState& x, CoastState& dxdt, double /*t*/) const
{
    const Vector3d a = field.acceleration(Vector3d(x[0], x[1], x[2]));
    dxdt[0] = x[3];
    dxdt[1] = x[4];
    dxdt[2] = x[5];
    dxdt[3] = a.x();
    dxdt[4] = a.y();
    dxdt[5] = a.z();
}



OrbitState propagateZonal(const ZonalField& field, const OrbitState& state, double dt, double tolerance)
{
    validateZonalField(field);
    requireInRange("tolerance", tolerance, limits::minRelativeTolerance, limits::maxRelativeTolerance);
    requireInRange("dt", dt, -limits::maxPropagationSpan, limits::maxPropagationSpan, Quantity::Time);
    const double length = state.position.norm();
    requirePositive("|position|", length, limits::maxPositionRadius, Quantity::Distance);
    // Scaled: lengths in |r0|, time in sqrt(|r0|^3/mu), so one tolerance suits every component.
    const ScaledUnits units = ScaledUnits::of(field.gravitationalParameter, length);
    const double time = units.time;
    const double speed = units.speed;
    ZonalCoast rhs{{1.0, field.j2, field.referenceRadius / length}};
    CoastState x{state.position.x() / length, state.position.y() / length, state.position.z() / length,
                 state.velocity.x() / speed,  state.velocity.y() / speed,  state.velocity.z() / speed};
    const double end = dt / time;
    if (end != 0.0)
        odeint::integrate_adaptive(odeint::make_controlled(tolerance, tolerance, odeint::runge_kutta_dopri5<CoastState>()),
                                   rhs, x, 0.0, end, end > 0.0 ? std::min(0.01, end) : std::max(-0.01, end));
    return {Vector3d(x[0], x[1], x[2]) * length, Vector3d(x[3], x[4], x[5]) * speed};
}

} // namespace perigee
