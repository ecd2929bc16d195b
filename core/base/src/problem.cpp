#include "perigee/base/problem.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace perigee {

void EscapeProblem::validate() const
{
    requireInRange("gravitational parameter", gravitationalParameter, limits::minGravitationalParameter,
                   limits::maxGravitationalParameter, "m^3/s^2");
    requireInRange("parking radius", parkingRadius, limits::minParkingRadius, limits::maxParkingRadius, "m");
    requireInRange("thrust-to-weight F/W", thrustToWeight, limits::minThrustToWeight, limits::maxThrustToWeight);
    requireInRange("specific impulse", specificImpulse, limits::minSpecificImpulse, limits::maxSpecificImpulse, "s");
}

double EscapeProblem::exhaustVelocity() const { return specificImpulse * constants::standardGravity; }
double EscapeProblem::initialAcceleration() const { return thrustToWeight * constants::standardGravity; }
double EscapeProblem::circularSpeed() const { return std::sqrt(gravitationalParameter / parkingRadius); }
double EscapeProblem::escapeSpeed() const { return std::sqrt(2.0) * circularSpeed(); }
double EscapeProblem::maxBurnTime() const
{
    return std::sqrt(parkingRadius * parkingRadius * parkingRadius / gravitationalParameter);
}
double EscapeProblem::circularPeriod() const { return 2.0 * constants::pi * maxBurnTime(); }

const std::vector<CentralBody>& centralBodies()
{
    // Gravitational parameters: JPL planetary ephemeris DE440 (Park et al. 2021, AJ 161:105),
    // table of GM values; Earth's is the IERS Conventions (2010) TCG-compatible 3.986004418e14.
    // Radii: IAU WG on Cartographic Coordinates and Rotational Elements 2015 (Archinal et al.
    // 2018), equatorial; Earth's is WGS-84.
    static const std::vector<CentralBody> bodies = {
        {"thesis-earth", "Earth (Singleton Appendix B)", constants::appendixB::gravitationalParameter,
         constants::appendixB::bodyRadius, 100.0 * constants::statuteMile,
         "Singleton (1971) Appendix B: mu = 1.4076e16 ft^3/s^2, R = 4063.2 mi for a 100 mi orbit"},
        {"earth", "Earth", 3.986004418e14, 6378137.0, 300.0e3, "IERS Conventions (2010); WGS-84 radius"},
        {"moon", "Moon", 4.902800118e12, 1737.4e3, 100.0e3, "DE440 GM; IAU 2015 mean radius"},
        {"mars", "Mars", 4.2828375816e13, 3396.19e3, 300.0e3, "DE440 GM (system); IAU 2015 radius"},
        {"venus", "Venus", 3.24858592e14, 6051.8e3, 300.0e3, "DE440 GM; IAU 2015 radius"},
        {"jupiter", "Jupiter", 1.267127641e17, 71492.0e3, 1.0e6, "DE440 GM (system); IAU 2015 radius"},
    };
    return bodies;
}

const CentralBody* findBody(const std::string& key)
{
    std::string lower(key);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    for (const auto& body : centralBodies())
        if (body.key == lower)
            return &body;
    return nullptr;
}

EscapeProblem appendixBProblem()
{
    return {constants::appendixB::gravitationalParameter, constants::appendixB::parkingRadius,
            constants::appendixB::thrustToWeight, constants::appendixB::specificImpulse};
}

} // namespace perigee
