#include "perigee/flight/steering.h"

#include "perigee/base/error.h"

#include <algorithm>
#include <cctype>
#include <Eigen/Geometry>

#include <cmath>

namespace perigee {

using Eigen::Vector3d;

const char* steeringLawName(SteeringLaw law)
{
    switch (law) {
    case SteeringLaw::Primer: return "primer";
    case SteeringLaw::Tangent: return "tangent";
    case SteeringLaw::Inertial: return "inertial";
    }
    return "primer";
}

SteeringLaw steeringLawFromString(const std::string& text)
{
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (lower == "primer")
        return SteeringLaw::Primer;
    if (lower == "tangent")
        return SteeringLaw::Tangent;
    if (lower == "inertial")
        return SteeringLaw::Inertial;
    throw Error("steering = '" + text + "' is not a steering law: use primer, tangent or inertial");
}
Vector3d ThrustSteering::direction(double t, const Vector3d& /*position*/, const Vector3d& velocity) const
{
    switch (law) {
    case SteeringLaw::Primer: {
        // Singleton (2.3-5): lambda ~ v and lambda-dot ~ g at the impulse, so the primer turns
        // from the horizontal toward the centre at |lambda-dot| (2.3-7).
        const double angle = primerRate * (t - centroidTime);
        return std::cos(angle) * horizontal - std::sin(angle) * radial;
    }
    case SteeringLaw::Tangent: return velocity.normalized();
    case SteeringLaw::Inertial: return horizontal;
    }
    return horizontal;
}
} // namespace perigee
