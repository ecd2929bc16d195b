#pragma once
// Where the thrust points during a burn: a steering law referred to the burn's centroid, or a
// pitch programme. Any consistent units.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <vector>

namespace perigee {

enum class SteeringLaw {
    Primer,   // along the primer vector, rotating at |lambda-dot| (2.3-7) through the centroid
    Tangent,  // along the velocity
    Inertial, // fixed in inertial space: the local horizontal at the centroid
};

const char* steeringLawName(SteeringLaw law); // "primer" | "tangent" | "inertial"
SteeringLaw steeringLawFromString(const std::string& text); // throws perigee::Error

// Thrust direction of a steering law, referred to the burn's centroid.
struct ThrustSteering {
    SteeringLaw law = SteeringLaw::Primer;
    Eigen::Vector3d horizontal{0.0, 1.0, 0.0}; // unit local horizontal at the centroid
    Eigen::Vector3d radial{1.0, 0.0, 0.0};     // unit outward radial at the centroid
    double centroidTime = 0.0;
    double primerRate = 0.0;                   // |lambda-dot| (2.3-7), 1/time
    // Primer: horizontal rotated toward -radial by primerRate (t - centroidTime) (2.3-5:
    // lambda ~ v, lambda-dot ~ g); tangent: v/|v|; inertial: horizontal.
    Eigen::Vector3d direction(double t, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) const;
};

// A burn's pitch programme (the design engine's, design.h BurnControl): the thrust at
// pitch(t) above the local horizontal, prograde, toward the outward radial;
// pitch(t) = sum_j coefficients[j] s^j, s = 2 (t - ignition)/timeScale - 1.
struct PitchProgramme {
    std::vector<double> coefficients; // rad
    double ignition = 0.0;
    double timeScale = 1.0;
    double pitchAt(double t) const
    {
        const double s = 2.0 * (t - ignition) / timeScale - 1.0;
        double p = 0.0;
        for (auto it = coefficients.rbegin(); it != coefficients.rend(); ++it)
            p = p * s + *it;
        return p;
    }

    // cos(pitch) h + sin(pitch) r^, h the prograde local horizontal n x r^ (n = r x v/|r x v|;
    // in the plane, n = +-e_z by the sense of motion), in 2 or 3 dimensions.
    template <class Vector>
    Vector direction(double t, const Vector& position, const Vector& velocity) const
    {
        const Vector radial = position.normalized();
        const double theta = pitchAt(t);
        return std::cos(theta) * horizontal(radial, position, velocity) + std::sin(theta) * radial;
    }

private:
    template <class Vector>
    static Vector horizontal(const Vector& radial, const Vector& position, const Vector& velocity)
    {
        if constexpr (Vector::RowsAtCompileTime == 2) {
            const double sense = position.x() * velocity.y() - position.y() * velocity.x() < 0.0 ? -1.0 : 1.0;
            return Vector(-sense * radial.y(), sense * radial.x());
        } else {
            return position.cross(velocity).normalized().cross(radial);
        }
    }
};

} // namespace perigee
