#include "perigee/io/session.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>
#include <QSaveFile>

#include <cmath>
#include <limits>
#include <set>

namespace perigee::io {

namespace {

constexpr const char* formatName = "perigee-session";

// Session keys. Values are SI; the unit is in the key so the file reads without a manual.
namespace key {
constexpr const char* format = "format";
constexpr const char* version = "version";
constexpr const char* body = "body";
constexpr const char* mu = "gravitationalParameter_m3_per_s2";
constexpr const char* bodyRadius = "bodyRadius_m";
constexpr const char* altitude = "parkingAltitude_m";
constexpr const char* apogeeAltitude = "parkingApogeeAltitude_m";
constexpr const char* thrustToWeight = "thrustToWeight";
constexpr const char* isp = "specificImpulse_s";
constexpr const char* vinf = "vinf_m_per_s";
constexpr const char* target = "target";
constexpr const char* c3 = "c3_m2_per_s2";
constexpr const char* burns = "burns";
constexpr const char* mode = "mode";
constexpr const char* lambda = "lambda_m";
constexpr const char* transferTime = "transferTime_s";
constexpr const char* units = "units";
constexpr const char* steering = "steering";
constexpr const char* tradeoffMin = "tradeoffMinBurns";
constexpr const char* tradeoffMax = "tradeoffMaxBurns";
constexpr const char* tradeoffPoints = "tradeoffPoints";
constexpr const char* coppsBurn = "coppsBurn";
constexpr const char* departureInclination = "departureInclination_rad";
constexpr const char* departureRla = "departureRightAscension_rad";
constexpr const char* departureDla = "departureDeclination_rad";
constexpr const char* departureJ2 = "departureJ2";
constexpr const char* departureSchedule = "departureSchedule";
} // namespace key

// Bounds of the fields that core's limits do not cover (SI).
constexpr double maxBodyRadius = 1.0e9;       // m (past the Sun's 6.96e8 m)
constexpr int maxTradeoffPoints = 2000;

struct TargetKindName {
    TargetKind kind;
    const char* name;
};
constexpr TargetKindName targetKindNames[] = {
    {TargetKind::Vinf, "vinf"}, {TargetKind::C3, "c3"}, {TargetKind::Apogee, "apogee"}};

TargetKind targetKindFromString(const std::string& text)
{
    for (const auto& t : targetKindNames)
        if (text == t.name)
            return t.kind;
    throw Error("session field 'target' = '" + text + "' is not one of vinf, c3, apogee");
}

const char* steeringName(SteeringLaw law) { return steeringLawName(law); }

class Reader {
public:
    explicit Reader(const QJsonObject& object) : m_object(object) {}

    bool has(const char* name) const { return m_object.contains(QLatin1String(name)); }

    double number(const char* name, bool required, double fallback)
    {
        const QJsonValue value = field(name, required);
        if (value.isUndefined())
            return fallback;
        if (!value.isDouble())
            throw Error(std::string("session field '") + name + "' must be a number");
        const double x = value.toDouble();
        if (!std::isfinite(x))
            throw Error(std::string("session field '") + name + "' must be a finite number");
        return x;
    }

    int integer(const char* name, bool required, int fallback)
    {
        const double x = number(name, required, fallback);
        if (x != std::floor(x) || std::fabs(x) > 1.0e6)
            throw Error(std::string("session field '") + name + "' must be a whole number");
        return static_cast<int>(x);
    }

    std::string text(const char* name, bool required, const std::string& fallback)
    {
        const QJsonValue value = field(name, required);
        if (value.isUndefined())
            return fallback;
        if (!value.isString())
            throw Error(std::string("session field '") + name + "' must be a string");
        const QString s = value.toString();
        if (s.size() > 64)
            throw Error(std::string("session field '") + name + "' is too long to be a valid value");
        return s.toStdString();
    }

    bool boolean(const char* name, bool required, bool fallback)
    {
        const QJsonValue value = field(name, required);
        if (value.isUndefined())
            return fallback;
        if (!value.isBool())
            throw Error(std::string("session field '") + name + "' must be true or false");
        return value.toBool();
    }

    QStringList unknownKeys() const
    {
        QStringList unknown;
        for (auto it = m_object.begin(); it != m_object.end(); ++it)
            if (!m_seen.count(it.key().toStdString()))
                unknown << it.key();
        return unknown;
    }

    void markSeen(const char* name) { m_seen.insert(name); }

private:
    // The field, marked as read; undefined when absent and not required.
    QJsonValue field(const char* name, bool required)
    {
        m_seen.insert(name);
        const QJsonValue value = m_object.value(QLatin1String(name));
        if (value.isUndefined() && required)
            throw Error(std::string("session field '") + name + "' is missing");
        return value;
    }

    const QJsonObject& m_object;
    std::set<std::string> m_seen;
};

DepartureSchedule departureScheduleFromString(const std::string& text)
{
    for (DepartureSchedule d : {DepartureSchedule::Singleton, DepartureSchedule::Design})
        if (text == departureScheduleName(d))
            return d;
    throw Error("session field 'departureSchedule' = '" + text + "' is not a departure schedule: use singleton or design");
}

void writeDeparture(QJsonObject& o, const DepartureSettings& d)
{
    o[key::departureInclination] = d.inclination;
    o[key::departureRla] = d.rightAscension;
    o[key::departureDla] = d.declination;
    o[key::departureJ2] = d.j2;
    o[key::departureSchedule] = departureScheduleName(d.schedule);
}

DepartureSettings readDeparture(Reader& r, DepartureSettings d)
{
    d.inclination = r.number(key::departureInclination, false, d.inclination);
    d.rightAscension = r.number(key::departureRla, false, d.rightAscension);
    d.declination = r.number(key::departureDla, false, d.declination);
    d.j2 = r.boolean(key::departureJ2, false, d.j2);
    d.schedule = departureScheduleFromString(r.text(key::departureSchedule, false, departureScheduleName(d.schedule)));
    return d;
}

ScheduleMode modeFromString(const std::string& text)
{
    for (ScheduleMode m : {ScheduleMode::TimeOpen, ScheduleMode::FixedLambda, ScheduleMode::FixedTransferTime})
        if (text == scheduleModeName(m))
            return m;
    throw Error("session field 'mode' = '" + text + "' is not a mode: use time-open, fixed-lambda or transfer-time");
}

SteeringLaw steeringFromString(const std::string& text)
{
    try {
        return steeringLawFromString(text); // core's names, case-insensitive as on the CLI
    } catch (const Error&) {
        throw Error("session field 'steering' = '" + text + "' is not a steering law: use primer, tangent or inertial");
    }
}

} // namespace

const char* scheduleModeName(ScheduleMode mode)
{
    switch (mode) {
    case ScheduleMode::TimeOpen: return "time-open";
    case ScheduleMode::FixedLambda: return "fixed-lambda";
    case ScheduleMode::FixedTransferTime: return "transfer-time";
    }
    return "time-open";
}

const char* targetKindName(TargetKind kind)
{
    for (const auto& t : targetKindNames)
        if (t.kind == kind)
            return t.name;
    return "vinf";
}

Target WorkbenchSettings::target() const
{
    if (targetKind == TargetKind::Vinf)
        return Target::fromVinf(vinf);
    const Target energy = Target::fromC3(c3);
    if (targetKind != TargetKind::Apogee || !(c3 < 0.0) || !(gravitationalParameter > 0.0))
        return energy;
    // Out of range (an edit not yet validated), it stays an energy target and validate() says why.
    try {
        return Target::fromApogeeRadius(problem(), -2.0 * gravitationalParameter / c3 - parkingRadius());
    } catch (const Error&) {
        return energy;
    }
}

EscapeProblem WorkbenchSettings::problem() const
{
    EscapeProblem p{gravitationalParameter, parkingRadius(), thrustToWeight, specificImpulse};
    p.bodyRadius = bodyRadius;
    // The body's sphere and default apogee cap, as the CLI's --body gives them, while the
    // settings are that body's (a session may carry a custom mu under a body's key).
    if (const CentralBody* body = findBody(bodyKey); body && body->gravitationalParameter == gravitationalParameter) {
        p.sphereOfInfluence = body->sphereOfInfluence;
        p.defaultMaxApogeeAltitude = body->defaultMaxApogeeAltitude;
    }
    // As the CLI's --parking-apogee: an altitude above the body's radius.
    if (ellipticParking())
        p.parkingApogeeRadius = bodyRadius + parkingApogeeAltitude;
    return p;
}

double WorkbenchSettings::maxParkingApogeeAltitude() const
{
    const double sphere = problem().sphereOfInfluence;
    return (sphere > 0.0 ? sphere : limits::maxParkingApogeeRadius) - bodyRadius;
}

WorkbenchSettings appendixBSettings()
{
    WorkbenchSettings s;
    s.bodyKey = "thesis-earth";
    s.gravitationalParameter = constants::appendixB::gravitationalParameter;
    s.bodyRadius = constants::appendixB::bodyRadius;
    s.parkingAltitude = constants::appendixB::parkingRadius - constants::appendixB::bodyRadius;
    s.thrustToWeight = constants::appendixB::thrustToWeight;
    s.specificImpulse = constants::appendixB::specificImpulse;
    s.vinf = 5000.0 * constants::foot; // Figure 4.8 / Table 4.2
    s.c3 = s.vinf * s.vinf;
    s.burns = 5;
    s.mode = ScheduleMode::TimeOpen;
    s.lambda = -5000.0 * constants::foot; // Figure 4.8's first time-fixed curve
    s.transferTime = 20.0 * constants::hour;
    s.units = UnitSystem::Thesis;
    return s;
}

void validate(const WorkbenchSettings& s)
{
    if (s.bodyKey != "custom" && !findBody(s.bodyKey))
        throw Error("body = '" + s.bodyKey + "' is not a known body preset (or 'custom')");
    requireAbove("body radius", s.bodyRadius, 0.0, maxBodyRadius, Quantity::Distance);
    requireInRange("parking altitude", s.parkingAltitude, 0.0, limits::maxParkingRadius - s.bodyRadius, Quantity::Distance);
    // 0 is off; otherwise from the perigee (the circle) to below the sphere of influence.
    if (s.parkingApogeeAltitude != 0.0) {
        const double top = s.maxParkingApogeeAltitude();
        requireInRange("parking apogee altitude", s.parkingApogeeAltitude, s.parkingAltitude, std::nextafter(top, 0.0),
                       Quantity::Distance);
    }
    s.problem().validate();
    requireInRange(Symbol::Vinf, s.vinf, 0.0, limits::maxVinfOverEscapeSpeed * s.problem().escapeSpeed(), Quantity::Speed);
    if (s.targetKind != TargetKind::Vinf)
        validateTarget(s.problem(), s.target());
    if (s.targetKind == TargetKind::Apogee && !s.target().isBound())
        throw Error("apogee target: C3 = " + std::to_string(s.c3) + " m^2/s^2 is not a bound ellipse (C3 < 0)");
    requireInRange("N (burns)", s.burns, 1, limits::maxBurns);
    requireInRange(Symbol::Lambda, s.lambda, -limits::maxLambdaMagnitude, limits::maxLambdaMagnitude, Quantity::Lambda);
    requireAbove("transfer time", s.transferTime, 0.0, limits::maxTransferTime, Quantity::Time);
    requireInRange("tradeoff minimum N", s.tradeoffMinBurns, 1, limits::maxBurns);
    requireInRange("tradeoff maximum N", s.tradeoffMaxBurns, s.tradeoffMinBurns, limits::maxBurns);
    requireInRange("tradeoff points per curve", s.tradeoffPoints, 4, maxTradeoffPoints);
    requireInRange("Copps burn", s.coppsBurn, 1, limits::maxBurns);
    requireInRange("departure inclination i", s.departure.inclination, 0.0, constants::pi, Quantity::Angle);
    requireInRange("departure RLA", s.departure.rightAscension, 0.0, 2.0 * constants::pi, Quantity::Angle);
    requireInRange("departure DLA", s.departure.declination, -0.5 * constants::pi, 0.5 * constants::pi, Quantity::Angle);
}

QByteArray sessionToJson(const WorkbenchSettings& s)
{
    QJsonObject o;
    o[key::format] = formatName;
    o[key::version] = sessionFormatVersion;
    o[key::body] = QString::fromStdString(s.bodyKey);
    o[key::mu] = s.gravitationalParameter;
    o[key::bodyRadius] = s.bodyRadius;
    o[key::altitude] = s.parkingAltitude;
    o[key::apogeeAltitude] = s.parkingApogeeAltitude;
    o[key::thrustToWeight] = s.thrustToWeight;
    o[key::isp] = s.specificImpulse;
    o[key::target] = targetKindName(s.targetKind);
    o[key::vinf] = s.vinf;
    o[key::c3] = s.c3;
    o[key::burns] = s.burns;
    o[key::mode] = scheduleModeName(s.mode);
    o[key::lambda] = s.lambda;
    o[key::transferTime] = s.transferTime;
    o[key::units] = unitSystemName(s.units);
    o[key::steering] = steeringName(s.steering);
    o[key::tradeoffMin] = s.tradeoffMinBurns;
    o[key::tradeoffMax] = s.tradeoffMaxBurns;
    o[key::tradeoffPoints] = s.tradeoffPoints;
    o[key::coppsBurn] = s.coppsBurn;
    writeDeparture(o, s.departure);
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

SessionLoad sessionFromJson(const QByteArray& json)
{
    SessionLoad out;
    if (json.size() > maxSessionFileBytes) {
        out.error = QStringLiteral("the file is %1 bytes, larger than any session (%2 bytes at most)")
                        .arg(json.size()).arg(maxSessionFileBytes);
        return out;
    }
    QJsonParseError parseError{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        out.error = QStringLiteral("not valid JSON (%1 at byte %2): the file is truncated or not a session")
                        .arg(parseError.errorString()).arg(parseError.offset);
        return out;
    }
    if (!doc.isObject()) {
        out.error = QStringLiteral("not a Perigee session: the JSON is not an object");
        return out;
    }
    const QJsonObject o = doc.object();
    try {
        Reader r(o);
        if (r.text(key::format, true, "") != formatName)
            throw Error(std::string("not a Perigee session: field 'format' is not '") + formatName + "'");
        out.version = r.integer(key::version, true, 0);
        if (out.version < 1)
            throw Error("session field 'version' = " + std::to_string(out.version) + " is not a valid format version");

        WorkbenchSettings s = appendixBSettings();
        s.bodyKey = r.text(key::body, true, s.bodyKey);
        s.gravitationalParameter = r.number(key::mu, true, 0.0);
        s.bodyRadius = r.number(key::bodyRadius, true, 0.0);
        s.parkingAltitude = r.number(key::altitude, true, 0.0);
        s.parkingApogeeAltitude = r.number(key::apogeeAltitude, false, 0.0); // absent: the circle
        s.thrustToWeight = r.number(key::thrustToWeight, true, 0.0);
        s.specificImpulse = r.number(key::isp, true, 0.0);
        s.vinf = r.number(key::vinf, true, 0.0);
        // Version 1 knew V_inf targets only: it upgrades to targetKind Vinf with C3 = V_inf^2.
        s.targetKind = TargetKind::Vinf;
        s.c3 = s.vinf * s.vinf;
        if (out.version >= 2) {
            s.targetKind = targetKindFromString(r.text(key::target, false, targetKindName(TargetKind::Vinf)));
            s.c3 = r.number(key::c3, s.targetKind != TargetKind::Vinf, s.c3);
        }
        s.burns = r.integer(key::burns, true, 0);
        s.mode = modeFromString(r.text(key::mode, true, ""));
        s.lambda = r.number(key::lambda, false, s.lambda);
        s.transferTime = r.number(key::transferTime, false, s.transferTime);
        try {
            s.units = unitSystemFromString(r.text(key::units, false, unitSystemName(s.units)));
        } catch (const Error& e) {
            throw Error(std::string("session field 'units': ") + e.what());
        }
        s.steering = steeringFromString(r.text(key::steering, false, steeringName(s.steering)));
        s.tradeoffMinBurns = r.integer(key::tradeoffMin, false, s.tradeoffMinBurns);
        s.tradeoffMaxBurns = r.integer(key::tradeoffMax, false, s.tradeoffMaxBurns);
        s.tradeoffPoints = r.integer(key::tradeoffPoints, false, s.tradeoffPoints);
        s.coppsBurn = r.integer(key::coppsBurn, false, s.coppsBurn);
        s.departure = readDeparture(r, s.departure);
        validate(s);

        if (out.version > sessionFormatVersion)
            out.warnings << QStringLiteral("this session was written by a newer Perigee (format version %1; this one "
                                           "reads version %2): opened the fields this version understands")
                                .arg(out.version).arg(sessionFormatVersion);
        const QStringList unknown = r.unknownKeys();
        if (!unknown.isEmpty())
            out.warnings << QStringLiteral("ignored fields this version does not know: %1").arg(unknown.join(QStringLiteral(", ")));
        out.settings = s;
        out.ok = true;
    } catch (const Error& e) {
        out.error = QString::fromStdString(e.what());
        out.warnings.clear();
    }
    return out;
}

SessionLoad loadSession(const QString& path)
{
    QFile file(path);
    if (!file.exists()) {
        SessionLoad out;
        out.error = QStringLiteral("%1 does not exist").arg(path);
        return out;
    }
    if (!file.open(QIODevice::ReadOnly)) {
        SessionLoad out;
        out.error = QStringLiteral("cannot read %1: %2").arg(path, file.errorString());
        return out;
    }
    // Read one byte past the limit, so an oversized file is recognised without reading it all.
    SessionLoad out = sessionFromJson(file.read(maxSessionFileBytes + 1));
    if (!out.ok)
        out.error = QStringLiteral("%1: %2").arg(path, out.error);
    return out;
}

bool saveSession(const QString& path, const WorkbenchSettings& settings, QString* error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    const QByteArray bytes = sessionToJson(settings);
    if (file.write(bytes) != bytes.size() || !file.commit()) {
        if (error)
            *error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

} // namespace perigee::io
