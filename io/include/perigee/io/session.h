#pragma once

#include "perigee/base/problem.h"
#include "perigee/base/target.h"
#include "perigee/base/constants.h"
#include "perigee/base/units.h"
#include "perigee/departure/departure.h"
#include "perigee/singleton/verify.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <string>

// The workbench's inputs, and their `.perigee` session files: versioned JSON, every value SI.
// Shared by the GUI (which edits them) and anything that wants to replay a session.
namespace perigee::io {

enum class ScheduleMode {
    TimeOpen,          // lambda = 0: least gravity loss, transfer time free
    FixedLambda,       // the user sets the multiplier lambda
    FixedTransferTime, // the user sets the transfer time; lambda is solved
};

const char* scheduleModeName(ScheduleMode mode); // "time-open" | "fixed-lambda" | "transfer-time"

// How the user states the target orbit's energy (the value is C3 for all but Vinf).
enum class TargetKind {
    Vinf,     // excess speed V_inf >= 0 (an escape)
    C3,       // C3 = V_inf^2, negative for a bound ellipse
    Apogee,   // a bound ellipse by its apogee altitude (stored as its C3)
};
const char* targetKindName(TargetKind kind); // "vinf" | "c3" | "apogee"

// The Departure tab's asymptote direction and parking plane (radians); its energy and N are
// the workbench's target and Burns N.
struct DepartureSettings {
    double inclination = 28.5 * constants::pi / 180.0;   // i of the parking plane, 0 .. pi
    double rightAscension = 40.0 * constants::pi / 180.0; // RLA, 0 .. 2 pi
    double declination = 20.0 * constants::pi / 180.0;    // DLA, -pi/2 .. pi/2
    bool j2 = true;                                       // the body's model, when it has one
    DepartureSchedule schedule = DepartureSchedule::Singleton; // which burns are flown

    bool operator==(const DepartureSettings&) const = default;
};

struct WorkbenchSettings {
    std::string bodyKey = "thesis-earth";   // a perigee::centralBodies() key, or "custom"
    double gravitationalParameter = 0.0;    // mu, m^3/s^2
    double bodyRadius = 0.0;                // m
    double parkingAltitude = 0.0;           // m above bodyRadius (the perigee of an elliptic parking orbit)
    // The parking orbit's apogee, m above bodyRadius; 0 (off) or at most parkingAltitude: the
    // circle. Above it, an ellipse with its perigee at parkingAltitude (EscapeProblem::parkingApogeeRadius).
    double parkingApogeeAltitude = 0.0;
    double thrustToWeight = 0.0;            // F/W
    double specificImpulse = 0.0;           // s
    TargetKind targetKind = TargetKind::Vinf;
    double vinf = 0.0;                      // required excess speed, m/s (targetKind Vinf)
    double c3 = 0.0;                        // target energy, m^2/s^2 (targetKind C3 or Apogee)
    int burns = 5;                          // N
    ScheduleMode mode = ScheduleMode::TimeOpen;
    double lambda = 0.0;                    // m, used in FixedLambda mode
    double transferTime = 0.0;              // s, used in FixedTransferTime mode
    UnitSystem units = UnitSystem::Thesis;  // display units only
    SteeringLaw steering = SteeringLaw::Primer;
    int tradeoffMinBurns = 1;               // N range of the tradeoff plot (default: every N that reaches V_inf)
    int tradeoffMaxBurns = limits::defaultMaxBurns;
    int tradeoffPoints = 80;                // points per curve of the fine (background) family
    int coppsBurn = 1;                      // burn the Copps panel looks at, 1-based
    DepartureSettings departure;            // the Departure tab's aim

    double parkingRadius() const { return bodyRadius + parkingAltitude; }
    bool ellipticParking() const { return parkingApogeeAltitude > parkingAltitude; }
    // The highest parking apogee altitude the problem takes (exclusive): the body's sphere of
    // influence, or limits::maxParkingApogeeRadius without one, as an altitude.
    double maxParkingApogeeAltitude() const;
    EscapeProblem problem() const;
    // The target the solvers get: V_inf, or C3 for the C3 and apogee kinds.
    // The target as core takes it: an apogee target carries its apogee radius (2a - R, a = -mu/C3),
    // which a finite-burn flight cuts its last burn off on, as `--apogee-altitude` does.
    Target target() const;
    bool operator==(const WorkbenchSettings&) const = default;
};

// Singleton's Appendix B case with the Figure 4.8 request: V_inf = 5000 ft/s, N = 5, time-open.
WorkbenchSettings appendixBSettings();

// Throws perigee::Error naming the first field out of its valid range (SI in the message).
void validate(const WorkbenchSettings& settings);

// Version 2 added the target kind ("target", "c3_m2_per_s2"); a version 1 file is a V_inf target.
// Version 3 added the elliptic parking orbit ("parkingApogeeAltitude_m"); without it, the circle.
// Version 4 added the departure ("departure*" fields); without them, the DepartureSettings defaults.
inline constexpr int sessionFormatVersion = 4;
inline constexpr qint64 maxSessionFileBytes = 1 << 20; // anything larger is not a session

struct SessionLoad {
    bool ok = false;
    QString error;            // why nothing was loaded, when !ok
    QStringList warnings;     // loaded, but: newer version, unknown fields ignored, ...
    int version = 0;          // format version the file declares
    WorkbenchSettings settings;
};

QByteArray sessionToJson(const WorkbenchSettings& settings);
// Parses and validates every field; on any error returns !ok and leaves `settings` default.
SessionLoad sessionFromJson(const QByteArray& json);
SessionLoad loadSession(const QString& path);
// Writes through QSaveFile: the old file survives any failure. Returns false with *error set.
bool saveSession(const QString& path, const WorkbenchSettings& settings, QString* error);

} // namespace perigee::io
