#pragma once

#include "perigee/base/problem.h"
#include "perigee/base/units.h"
#include "perigee/departure/departure.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <vector>

// Reports of an aimed departure (perigee-cli depart): JSON, CSV and table text, rendered from
// one list of solution columns and one list of burn columns. Angles are degrees; C3 is
// Quantity::C3 (km^2/s^2 | ft^2/s^2); times s or h as the key says.
namespace perigee::io {

// What was asked, for the report's header (SI, radians).
struct DepartureRequest {
    AsymptoteTarget target;
    double inclination = 0.0;
    int burns = 0;
    SteeringLaw steering = SteeringLaw::Primer;
    double j2 = 0.0;               // 0: point mass
    double j2ReferenceRadius = 0.0;// m
    QString j2Source;              // the model, or "custom" / "off"
    // Departure windows, when asked (--raan-at-epoch, --arg-latitude-at-epoch, --window-h).
    bool windowsAsked = false;
    LoiterState epoch;
    double windowLength = 0.0;     // s
    std::vector<DepartureWindow> windows;
};

// Keys: units (with c3), unit_system, problem, target{c3, rla_deg, dla_deg}, inclination_deg,
// n_burns, steering, j2{value, reference_radius, source}, status, reason,
// least_inclination_deg, schedule_status (null without a schedule), in_plane_sweep_deg, vinf, solutions[]: branch, status, reason,
// raan_deg, ignition_arg_latitude_deg, no_j2{raan_deg, ignition_arg_latitude_deg},
// j2_bias{raan_deg, ignition_arg_latitude_deg}, miss_if_j2_ignored_deg,
// achieved{rla_deg, dla_deg, c3}, total_time_h, integrated_loss, burns[]: k, start_time_s,
// burn_time_s, apse_ra_deg, apse_dec_deg, raan_deg, inclination_deg; windows[] when asked:
// branch, start_h, loiter_revolutions, raan_deg, raan_error_deg.
// The keys of departureJson besides io::commonJsonKeys(), in io::jsonKeys's notation
// ("a, b{c}, d[e]"), built from the same column lists the writer uses.
QString departureJsonKeys();
QJsonObject departureJson(const EscapeProblem& problem, const DepartureRequest& request, const DepartureAim& aim,
                          UnitSystem units);
// '#' lines: the request, the status, one line per solution with its keys (no_j2_raan_deg,
// achieved_c3_<u>, ...) and one per window ("# window: branch=...,start_h=..."); then one
// row per burn of each solution: branch plus the burn keys.
QByteArray departureCsvText(const EscapeProblem& problem, const DepartureRequest& request, const DepartureAim& aim,
                            UnitSystem units);
QString departureTable(const EscapeProblem& problem, const DepartureRequest& request, const DepartureAim& aim,
                       UnitSystem units);

} // namespace perigee::io
