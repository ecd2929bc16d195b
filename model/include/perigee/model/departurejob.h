#pragma once

#include "perigee/base/problem.h"
#include "perigee/departure/departure.h"

#include <QString>

#include <string>

namespace perigee::model {

// What the departure panel asks (SI, radians).
struct DepartureSettings {
    double inclination = 28.5 * 3.14159265358979323846 / 180.0;
    double rightAscension = 40.0 * 3.14159265358979323846 / 180.0; // RLA
    double declination = 20.0 * 3.14159265358979323846 / 180.0;    // DLA
    double c3 = 14.06e6;                                             // m^2/s^2
    int burns = 3;
    bool j2 = true;                                                  // the body's model, when it has one
    DepartureSchedule schedule = DepartureSchedule::Singleton;      // which burns are flown

    bool operator==(const DepartureSettings&) const = default;
};

// One aimed departure as the panel shows it.
struct DepartureAnswer {
    DepartureAim aim;
    // What was aimed: the flight is flown again from these (departureSegments).
    EscapeProblem problem;
    std::string bodyKey;
    DepartureOptions options;
    Reason error;     // a broken precondition, as perigee::Error said it
    QString j2Text;   // the gravity model flown: "J2 = 0.00108262668 (source)", or why point mass
};

// aimDeparture for the settings from the problem's parking orbit, in the J2 field of the body
// `bodyKey` (findOblateness) when settings.j2 asks for it and the body has a model. Runs for
// seconds: the panel calls it on a BackgroundJob.
DepartureAnswer aimForSettings(const EscapeProblem& problem, const std::string& bodyKey, const DepartureSettings& settings);

} // namespace perigee::model
