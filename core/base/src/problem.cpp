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
                   limits::maxGravitationalParameter, Quantity::GravitationalParameter);
    requireInRange("parking radius", parkingRadius, limits::minParkingRadius, limits::maxParkingRadius, Quantity::Distance);
    requireInRange("thrust-to-weight F/W", thrustToWeight, limits::minThrustToWeight, limits::maxThrustToWeight);
    requireInRange("specific impulse", specificImpulse, limits::minSpecificImpulse, limits::maxSpecificImpulse, Quantity::Time);
    if (parkingApogeeRadius != 0.0) {
        const double hi = sphereOfInfluence > 0.0 ? sphereOfInfluence : limits::maxParkingApogeeRadius;
        // An altitude, as the user gives it; strictly below the sphere of influence.
        requireInRange(Setting::ParkingApogee, parkingApogeeRadius - bodyRadius, parkingRadius - bodyRadius,
                       std::nextafter(hi - bodyRadius, 0.0), Quantity::Distance);
    }
}

double EscapeProblem::exhaustVelocity() const { return specificImpulse * constants::standardGravity; }
double EscapeProblem::initialAcceleration() const { return thrustToWeight * constants::standardGravity; }
double EscapeProblem::circularSpeed() const { return std::sqrt(gravitationalParameter / parkingRadius); }
double EscapeProblem::escapeSpeed() const { return std::sqrt(2.0) * circularSpeed(); }
double EscapeProblem::maxBurnTime() const
{
    return std::sqrt(parkingRadius * parkingRadius * parkingRadius / gravitationalParameter);
}
double EscapeProblem::parkingPerigeeSpeed() const
{
    if (!ellipticParking())
        return circularSpeed();
    return std::sqrt(2.0 * gravitationalParameter * parkingApogeeRadius / (parkingRadius * (parkingRadius + parkingApogeeRadius)));
}
double EscapeProblem::parkingC3() const
{
    if (!ellipticParking())
        return -gravitationalParameter / parkingRadius;
    return -2.0 * gravitationalParameter / (parkingRadius + parkingApogeeRadius);
}
double EscapeProblem::circularPeriod() const { return 2.0 * constants::pi * maxBurnTime(); }

const std::vector<CentralBody>& centralBodies()
{
    // Gravitational parameters: JPL planetary ephemeris DE440 (Park et al. 2021, AJ 161:105),
    // table of GM values; Earth's is the IERS Conventions (2010) TCG-compatible 3.986004418e14.
    // Radii: IAU WG on Cartographic Coordinates and Rotational Elements 2015 (Archinal et al.
    // 2018), equatorial; Earth's is WGS-84.
    // Spheres of influence: semi-major axes from Standish & Williams, "Keplerian Elements for
    // Approximate Positions of the Major Planets" (JPL SSD, 1800-2050 table), the Moon's
    // mean distance 384 400 km (IERS Conventions 2010); GM of the Sun 1.32712440041e20 (DE440).
    constexpr double sun = 1.32712440041e20;
    constexpr double earthGm = 3.986004418e14;
    constexpr double au = 1.495978707e11;
    auto sphere = [](double distance, double gm, double primaryGm) { return distance * std::pow(gm / primaryGm, 0.4); };
    auto body = [&](std::string key, std::string name, double gm, double radius, double altitude, std::string source,
                    double distance, double primaryGm, std::string sphereSource, double capAltitude = -1.0) {
        const double soi = sphere(distance, gm, primaryGm);
        return CentralBody{std::move(key), std::move(name), gm, radius, altitude, std::move(source), soi,
                           capAltitude >= 0.0 ? capAltitude : defaultApogeeCapFraction * soi - radius, std::move(sphereSource)};
    };
    const std::string earthSphere = "Earth-Sun, a = 1.00000261 au (Standish & Williams)";
    static const std::vector<CentralBody> bodies = {
        body("thesis-earth", "Earth (Singleton Appendix B)", constants::appendixB::gravitationalParameter,
             constants::appendixB::bodyRadius, 100.0 * constants::statuteMile,
             "Singleton (1971) Appendix B: mu = 1.4076e16 ft^3/s^2, R = 4063.2 mi for a 100 mi orbit",
             1.00000261 * au, sun, earthSphere, 200.0e6),
        body("earth", "Earth", earthGm, 6378137.0, 300.0e3, "IERS Conventions (2010); WGS-84 radius", 1.00000261 * au, sun,
             earthSphere, 200.0e6),
        body("moon", "Moon", 4.902800118e12, 1737.4e3, 100.0e3, "DE440 GM; IAU 2015 mean radius", 384.4e6, earthGm,
             "Moon-Earth, a = 384 400 km"),
        body("mars", "Mars", 4.2828375816e13, 3396.19e3, 300.0e3, "DE440 GM (system); IAU 2015 radius", 1.52371034 * au, sun,
             "Mars-Sun, a = 1.52371034 au (Standish & Williams)"),
        body("venus", "Venus", 3.24858592e14, 6051.8e3, 300.0e3, "DE440 GM; IAU 2015 radius", 0.72333566 * au, sun,
             "Venus-Sun, a = 0.72333566 au (Standish & Williams)"),
        body("jupiter", "Jupiter", 1.267127641e17, 71492.0e3, 1.0e6, "DE440 GM (system); IAU 2015 radius", 5.20288700 * au, sun,
             "Jupiter-Sun, a = 5.20288700 au (Standish & Williams)"),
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
