#pragma once

#include "perigee/io/session.h"

namespace model_cases {

// The lunar-transfer preset's vehicle: Earth (mu and radius of IERS 2010 / WGS-84), a 407 km
// parking orbit, F/W 0.11, Isp 900 s, SI display, N = 4.
inline perigee::io::WorkbenchSettings lunarVehicle()
{
    perigee::io::WorkbenchSettings s = perigee::io::appendixBSettings();
    s.bodyKey = "earth";
    s.gravitationalParameter = 3.986004418e14;
    s.bodyRadius = 6378137.0;
    s.parkingAltitude = 407.0e3;
    s.thrustToWeight = 0.11;
    s.specificImpulse = 900.0;
    s.units = perigee::UnitSystem::SI;
    s.burns = 4;
    return s;
}

} // namespace model_cases
