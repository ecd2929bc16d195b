#include "perigee/io/report.h"

#include "format.h"

#include "perigee/constants.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonValue>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace perigee::io {

namespace {

using namespace format;

// Converters from SI into the display units of `units`.
struct Display {
    UnitSystem system;
    double speed(double si) const { return toDisplay(system, Quantity::Speed, si); }
    double distance(double si) const { return toDisplay(system, Quantity::Distance, si); }
    double lambda(double si) const { return toDisplay(system, Quantity::Lambda, si); }
    double mu(double si) const { return toDisplay(system, Quantity::GravitationalParameter, si); }
    double accel(double si) const { return toDisplay(system, Quantity::Acceleration, si); }
    double hours(double si) const { return toDisplay(system, Quantity::Hours, si); }
    double c3(double si) const { return toDisplay(system, Quantity::C3, si); }
    QString c3Unit() const { return QString::fromLatin1(unitName(system, Quantity::C3)); }
    QString speedUnit() const { return QString::fromLatin1(unitName(system, Quantity::Speed)); }
    QString distanceUnit() const { return QString::fromLatin1(unitName(system, Quantity::Distance)); }
    QString lambdaUnit() const { return QString::fromLatin1(unitName(system, Quantity::Lambda)); }
    QString muUnit() const { return QString::fromLatin1(unitName(system, Quantity::GravitationalParameter)); }
    QString accelUnit() const { return QString::fromLatin1(unitName(system, Quantity::Acceleration)); }
};


// The target's keys: vinf (null when bound) and its C3 twin, and the final ellipse when bound.
void addTargetJson(QJsonObject& object, const EscapeProblem& problem, double c3, const Display& d)
{
    const Target target = Target::fromC3(c3);
    object[QStringLiteral("vinf")] = target.isBound() ? QJsonValue() : jnum(d.speed(*target.vinf()));
    object[QStringLiteral("c3")] = jnum(d.c3(c3));
    if (const auto orbit = finalOrbit(problem, target)) {
        QJsonObject o;
        o[QStringLiteral("sma")] = jnum(d.distance(orbit->semiMajorAxis));
        o[QStringLiteral("apogee_radius")] = jnum(d.distance(orbit->apogeeRadius));
        o[QStringLiteral("apogee_altitude")] =
            problem.bodyRadius > 0.0 ? jnum(d.distance(orbit->apogeeRadius - problem.bodyRadius)) : QJsonValue();
        o[QStringLiteral("period_h")] = jnum(d.hours(orbit->period));
        object[QStringLiteral("final_orbit")] = o;
    }
}

// "V_inf = 5000.0 ft/s" or "C3 = -1.671 km^2/s^2 (apogee 469985 km)" for headlines.
QString targetHeadline(const EscapeProblem& problem, double c3, const Display& d)
{
    const Target target = Target::fromC3(c3);
    if (!target.isBound())
        return QStringLiteral("V_inf = %1 %2").arg(fixed(d.speed(*target.vinf()), 1), d.speedUnit());
    QString text = QStringLiteral("C3 = %1 %2").arg(sig(d.c3(c3), 6), d.c3Unit());
    if (const auto orbit = finalOrbit(problem, target)) {
        const bool altitude = problem.bodyRadius > 0.0;
        text += QStringLiteral(" (apogee %1 %2 %3)")
                    .arg(altitude ? QStringLiteral("altitude") : QStringLiteral("radius"),
                         fixed(d.distance(orbit->apogeeRadius - (altitude ? problem.bodyRadius : 0.0)), 0), d.distanceUnit());
    }
    return text;
}

// "vinf=...,c3=..." for CSV comment lines; vinf empty when bound.
QString targetCsv(double c3, const Display& d)
{
    const Target target = Target::fromC3(c3);
    return QStringLiteral("vinf=%1,c3=%2").arg(target.isBound() ? QString() : cnum(d.speed(*target.vinf())), cnum(d.c3(c3)));
}



QJsonArray scheduleBurnsJson(const Schedule& schedule, const Display& d)
{
    QJsonArray burns;
    for (const auto& burn : schedule.burns) {
        QJsonObject object;
        object[QStringLiteral("k")] = burn.index;
        object[QStringLiteral("dv")] = jnum(d.speed(burn.impulse));
        object[QStringLiteral("burn_time_s")] = jnum(burn.burnTime);
        object[QStringLiteral("start_mass_fraction")] = jnum(burn.startMassFraction);
        object[QStringLiteral("correction_factor")] = jnum(burn.correctionFactor);
        object[QStringLiteral("radial_displacement")] = jnum(d.distance(burn.radialDisplacement));
        object[QStringLiteral("gravity_loss")] = jnum(d.speed(burn.gravityLoss));
        object[QStringLiteral("short_burn_ok")] = burn.shortBurnOk;
        burns.append(object);
    }
    return burns;
}

QJsonArray scheduleCoastsJson(const Schedule& schedule, const Display& d)
{
    QJsonArray coasts;
    for (const auto& coast : schedule.coasts) {
        QJsonObject object;
        object[QStringLiteral("k")] = coast.index;
        object[QStringLiteral("sma")] = jnum(d.distance(coast.semiMajorAxis));
        object[QStringLiteral("period_h")] = jnum(d.hours(coast.period));
        coasts.append(object);
    }
    return coasts;
}

double firstImpulse(const Schedule& schedule)
{
    return schedule.burns.empty() ? 0.0 : schedule.burns.front().impulse;
}

QString scheduleSummary(const EscapeProblem& problem, const Schedule& schedule, const Display& d)
{
    QString text;
    text += QStringLiteral("Schedule: %1 burn%2 to %3, lambda = %4 %5\n")
                .arg(schedule.burnCount())
                .arg(schedule.burnCount() == 1 ? QString() : QStringLiteral("s"))
                .arg(targetHeadline(problem, schedule.c3, d), fixed(d.lambda(schedule.lambda), 1), d.lambdaUnit());
    text += QStringLiteral("  %1\n").arg(problemLine(problem, d.system));
    text += QStringLiteral("  total impulse %1 %2, gravity loss %3 %2, transfer time %4 h\n")
                .arg(fixed(d.speed(schedule.totalImpulse), 1), d.speedUnit(), fixed(d.speed(schedule.gravityLoss), 2),
                     fixed(d.hours(schedule.transferTime), 3));
    text += QStringLiteral("  longest burn %1 s, Tb_max %2 s: short-burn limit %3; escape constraint %4\n")
                .arg(fixed(schedule.longestBurnTime, 1), fixed(schedule.maxBurnTime, 1),
                     schedule.shortBurnOk ? QStringLiteral("met") : QStringLiteral("BROKEN"),
                     schedule.escapeConstraintOk ? QStringLiteral("met") : QStringLiteral("BROKEN"));
    return text;
}

QString scheduleBurnTable(const Schedule& schedule, const Display& d)
{
    TextTable table({QStringLiteral("k"), QStringLiteral("dV (%1)").arg(d.speedUnit()), QStringLiteral("Tb (s)"),
                     QStringLiteral("m/m0"), QStringLiteral("f"), QStringLiteral("d (%1)").arg(d.distanceUnit()),
                     QStringLiteral("loss (%1)").arg(d.speedUnit()), QStringLiteral("short"),
                     QStringLiteral("coast a (%1)").arg(d.distanceUnit()), QStringLiteral("coast T (h)")});
    for (std::size_t i = 0; i < schedule.burns.size(); ++i) {
        const auto& burn = schedule.burns[i];
        QStringList row{QString::number(burn.index), fixed(d.speed(burn.impulse), 1), fixed(burn.burnTime, 1),
                        fixed(burn.startMassFraction, 5), fixed(burn.correctionFactor, 5),
                        fixed(d.distance(burn.radialDisplacement), 3), fixed(d.speed(burn.gravityLoss), 3),
                        yesNo(burn.shortBurnOk)};
        if (i < schedule.coasts.size())
            row << fixed(d.distance(schedule.coasts[i].semiMajorAxis), 1) << fixed(d.hours(schedule.coasts[i].period), 3);
        else
            row << QStringLiteral("-") << QStringLiteral("-");
        table.addRow(row);
    }
    return table.render();
}

QByteArray scheduleCsvBody(const Schedule& schedule, const Display& d)
{
    QByteArray text;
    const QString speed = columnUnit(d.speedUnit());
    const QString distance = columnUnit(d.distanceUnit());
    text += csvLine({QStringLiteral("k"), QStringLiteral("dv_") + speed, QStringLiteral("burn_time_s"),
                     QStringLiteral("start_mass_fraction"), QStringLiteral("correction_factor"),
                     QStringLiteral("radial_displacement_") + distance, QStringLiteral("gravity_loss_") + speed,
                     QStringLiteral("short_burn_ok"), QStringLiteral("coast_sma_") + distance,
                     QStringLiteral("coast_period_h")});
    for (std::size_t i = 0; i < schedule.burns.size(); ++i) {
        const auto& burn = schedule.burns[i];
        QStringList row{QString::number(burn.index), cnum(d.speed(burn.impulse)), cnum(burn.burnTime),
                        cnum(burn.startMassFraction), cnum(burn.correctionFactor),
                        cnum(d.distance(burn.radialDisplacement)), cnum(d.speed(burn.gravityLoss)),
                        cbool(burn.shortBurnOk)};
        if (i < schedule.coasts.size())
            row << cnum(d.distance(schedule.coasts[i].semiMajorAxis)) << cnum(d.hours(schedule.coasts[i].period));
        else
            row << QString() << QString();
        text += csvLine(row);
    }
    return text;
}

QByteArray scheduleCsvComments(const EscapeProblem& problem, const Schedule& schedule, const Display& d)
{
    QByteArray text;
    text += QStringLiteral("# perigee schedule, units %1: mu %2, distances %3, speeds %4, lambda %5, times s or h as named\n")
                .arg(QString::fromLatin1(unitSystemName(d.system)), d.muUnit(), d.distanceUnit(), d.speedUnit(), d.lambdaUnit())
                .toUtf8();
    text += problemCsvComment(problem, d.system);
    text += QStringLiteral("# %1,n_burns=%2,lambda=%3,dv1=%4,total_impulse=%5,gravity_loss=%6,transfer_time_h=%7,"
                           "short_burn_ok=%8,max_burn_time_s=%9\n")
                .arg(targetCsv(schedule.c3, d), QString::number(schedule.burnCount()), cnum(d.lambda(schedule.lambda)),
                     cnum(d.speed(firstImpulse(schedule))), cnum(d.speed(schedule.totalImpulse)),
                     cnum(d.speed(schedule.gravityLoss)), cnum(d.hours(schedule.transferTime)),
                     cbool(schedule.shortBurnOk), cnum(schedule.maxBurnTime))
                .toUtf8();
    return text;
}

QJsonObject withUnits(UnitSystem units)
{
    QJsonObject object;
    object[QStringLiteral("unit_system")] = QString::fromLatin1(unitSystemName(units));
    object[QStringLiteral("units")] = unitsJson(units);
    return object;
}

QString statusText(Status status) { return QString::fromLatin1(statusName(status)); }

QJsonObject exactJson(const ExactSolution& solution, const Display& d)
{
    QJsonObject object;
    object[QStringLiteral("status")] = statusText(solution.status);
    object[QStringLiteral("reason")] = format::reasonText(solution.reason, d.system);
    object[QStringLiteral("residual")] = jnum(solution.residualNorm);
    object[QStringLiteral("iterations")] = solution.iterations;
    QJsonArray impulses;
    for (double impulse : solution.impulses)
        impulses.append(jnum(d.speed(impulse)));
    object[QStringLiteral("impulses")] = impulses;
    const bool hasSchedule = !solution.schedule.burns.empty();
    object[QStringLiteral("gravity_loss")] = hasSchedule ? jnum(d.speed(solution.schedule.gravityLoss)) : QJsonValue();
    object[QStringLiteral("total_impulse")] = hasSchedule ? jnum(d.speed(solution.schedule.totalImpulse)) : QJsonValue();
    object[QStringLiteral("transfer_time_h")] = hasSchedule ? jnum(d.hours(solution.schedule.transferTime)) : QJsonValue();
    object[QStringLiteral("short_burn_ok")] = solution.schedule.shortBurnOk;
    object[QStringLiteral("max_impulse_difference")] = jnum(d.speed(solution.maxImpulseDifference));
    object[QStringLiteral("gravity_loss_difference")] = jnum(d.speed(solution.gravityLossDifference));
    return object;
}

} // namespace

const char* reportFormatName(ReportFormat format)
{
    switch (format) {
    case ReportFormat::Table: return "table";
    case ReportFormat::Json: return "json";
    case ReportFormat::Csv: return "csv";
    }
    return "table";
}

std::optional<ReportFormat> reportFormatFromString(const QString& text)
{
    if (text == QLatin1String("table"))
        return ReportFormat::Table;
    if (text == QLatin1String("json"))
        return ReportFormat::Json;
    if (text == QLatin1String("csv"))
        return ReportFormat::Csv;
    return std::nullopt;
}

QByteArray jsonText(const QJsonObject& object)
{
    return QJsonDocument(object).toJson(QJsonDocument::Indented);
}

QString problemLine(const EscapeProblem& problem, UnitSystem units)
{
    const Display d{units};
    return QStringLiteral("mu = %1 %2, R = %3 %4, F/W = %5, Isp = %6 s")
        .arg(sig(d.mu(problem.gravitationalParameter), 6), d.muUnit(), fixed(d.distance(problem.parkingRadius), 1),
             d.distanceUnit(), sig(problem.thrustToWeight, 6), sig(problem.specificImpulse, 6));
}

QJsonObject problemJson(const EscapeProblem& problem, UnitSystem units)
{
    const Display d{units};
    QJsonObject object;
    object[QStringLiteral("mu")] = jnum(d.mu(problem.gravitationalParameter));
    object[QStringLiteral("parking_radius")] = jnum(d.distance(problem.parkingRadius));
    object[QStringLiteral("fw")] = jnum(problem.thrustToWeight);
    object[QStringLiteral("isp_s")] = jnum(problem.specificImpulse);
    object[QStringLiteral("exhaust_velocity")] = jnum(d.speed(problem.exhaustVelocity()));
    object[QStringLiteral("circular_speed")] = jnum(d.speed(problem.circularSpeed()));
    object[QStringLiteral("escape_speed")] = jnum(d.speed(problem.escapeSpeed()));
    return object;
}

QByteArray problemCsvComment(const EscapeProblem& problem, UnitSystem units)
{
    const Display d{units};
    return QStringLiteral("# mu=%1,parking_radius=%2,fw=%3,isp_s=%4\n")
        .arg(cnum(d.mu(problem.gravitationalParameter)), cnum(d.distance(problem.parkingRadius)), cnum(problem.thrustToWeight),
             cnum(problem.specificImpulse))
        .toUtf8();
}

QJsonObject unitsJson(UnitSystem units)
{
    auto name = [units](Quantity q) { return QString::fromLatin1(unitName(units, q)); };
    QJsonObject object;
    object[QStringLiteral("speed")] = name(Quantity::Speed);
    object[QStringLiteral("distance")] = name(Quantity::Distance);
    object[QStringLiteral("lambda")] = name(Quantity::Lambda);
    object[QStringLiteral("gravitational_parameter")] = name(Quantity::GravitationalParameter);
    object[QStringLiteral("acceleration")] = name(Quantity::Acceleration);
    object[QStringLiteral("time")] = name(Quantity::Time);
    object[QStringLiteral("period")] = name(Quantity::Hours);
    object[QStringLiteral("c3")] = name(Quantity::C3);
    return object;
}

// ---- schedule -----------------------------------------------------------------------------

QJsonObject scheduleJson(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = withUnits(units);
    object[QStringLiteral("problem")] = problemJson(problem, d.system);
    addTargetJson(object, problem, schedule.c3, d);
    object[QStringLiteral("n_burns")] = schedule.burnCount();
    object[QStringLiteral("lambda")] = jnum(d.lambda(schedule.lambda));
    object[QStringLiteral("dv1")] = jnum(d.speed(firstImpulse(schedule)));
    object[QStringLiteral("total_impulse")] = jnum(d.speed(schedule.totalImpulse));
    object[QStringLiteral("gravity_loss")] = jnum(d.speed(schedule.gravityLoss));
    object[QStringLiteral("transfer_time_h")] = jnum(d.hours(schedule.transferTime));
    object[QStringLiteral("short_burn_ok")] = schedule.shortBurnOk;
    object[QStringLiteral("escape_constraint_ok")] = schedule.escapeConstraintOk;
    object[QStringLiteral("max_burn_time_s")] = jnum(schedule.maxBurnTime);
    object[QStringLiteral("longest_burn_time_s")] = jnum(schedule.longestBurnTime);
    object[QStringLiteral("burns")] = scheduleBurnsJson(schedule, d);
    object[QStringLiteral("coasts")] = scheduleCoastsJson(schedule, d);
    return object;
}

QByteArray scheduleJsonText(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units)
{
    return jsonText(scheduleJson(problem, schedule, units));
}

QByteArray scheduleCsvText(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units)
{
    const Display d{units};
    return scheduleCsvComments(problem, schedule, d) + scheduleCsvBody(schedule, d);
}

QByteArray scheduleTsvText(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units)
{
    Q_UNUSED(problem);
    const Display d{units};
    QStringList header{QStringLiteral("k"), QStringLiteral("dV (%1)").arg(d.speedUnit()), QStringLiteral("Tb (s)"),
                       QStringLiteral("m/m0"), QStringLiteral("f"), QStringLiteral("d (%1)").arg(d.distanceUnit()),
                       QStringLiteral("loss (%1)").arg(d.speedUnit()), QStringLiteral("short burn"),
                       QStringLiteral("coast a (%1)").arg(d.distanceUnit()), QStringLiteral("coast T (h)")};
    QByteArray text = header.join(QLatin1Char('\t')).toUtf8() + '\n';
    for (std::size_t i = 0; i < schedule.burns.size(); ++i) {
        const auto& burn = schedule.burns[i];
        QStringList row{QString::number(burn.index), cnum(d.speed(burn.impulse)), cnum(burn.burnTime),
                        cnum(burn.startMassFraction), cnum(burn.correctionFactor),
                        cnum(d.distance(burn.radialDisplacement)), cnum(d.speed(burn.gravityLoss)),
                        cbool(burn.shortBurnOk)};
        if (i < schedule.coasts.size())
            row << cnum(d.distance(schedule.coasts[i].semiMajorAxis)) << cnum(d.hours(schedule.coasts[i].period));
        else
            row << QString() << QString();
        text += row.join(QLatin1Char('\t')).toUtf8() + '\n';
    }
    return text;
}

QString scheduleTable(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units)
{
    const Display d{units};
    return scheduleSummary(problem, schedule, d) + QLatin1Char('\n') + scheduleBurnTable(schedule, d);
}

QString scheduleSolutionsTable(const ScheduleResult& result, UnitSystem units)
{
    if (result.candidates.size() < 2)
        return {};
    const Display d{units};
    TextTable table({QStringLiteral("dV1 (%1)").arg(d.speedUnit()), QStringLiteral("loss (%1)").arg(d.speedUnit()),
                     QStringLiteral("T_s (h)"), QStringLiteral("lambda (%1)").arg(d.lambdaUnit()), QStringLiteral("short"),
                     QStringLiteral("returned"), QStringLiteral("note")});
    for (const auto& candidate : result.candidates)
        table.addRow({fixed(d.speed(candidate.firstImpulse), 2), fixed(d.speed(candidate.schedule.gravityLoss), 3),
                      fixed(d.hours(candidate.schedule.transferTime), 3), fixed(d.lambda(candidate.schedule.lambda), 1),
                      yesNo(candidate.schedule.shortBurnOk), candidate.chosen ? QStringLiteral("*") : QString(),
                      format::reasonText(candidate.note, units)});
    table.setLeftAligned(6);
    return QStringLiteral("\n%1 solutions share this request:\n").arg(result.candidates.size()) + table.render();
}

// ---- limits -------------------------------------------------------------------------------

namespace {

bool reaches(const FamilyRange& family, const Target& target) { return reachesTarget(family, target); }

QJsonValue c3Value(const std::optional<double>& c3, const Display& d) { return c3 ? jnum(d.c3(*c3)) : QJsonValue(); }

} // namespace

QJsonObject limitsJson(const EscapeProblem& problem, const LimitsReport& report, UnitSystem units)
{
    const Display d{units};
    const auto& a = report.approximate;
    QJsonObject object = withUnits(units);
    object[QStringLiteral("problem")] = problemJson(problem, d.system);
    addTargetJson(object, problem, report.target.c3(), d);
    object[QStringLiteral("total_impulse")] = jnum(d.speed(a.totalImpulse));
    object[QStringLiteral("circular_speed")] = jnum(d.speed(problem.circularSpeed()));
    object[QStringLiteral("escape_speed")] = jnum(d.speed(problem.escapeSpeed()));
    object[QStringLiteral("exhaust_velocity")] = jnum(d.speed(problem.exhaustVelocity()));
    object[QStringLiteral("circular_period_s")] = jnum(problem.circularPeriod());
    object[QStringLiteral("tb_max_s")] = jnum(a.maxBurnTime);
    object[QStringLiteral("dv_imax")] = jnum(d.speed(a.maxImpulsePerBurn));
    object[QStringLiteral("vinf_max_approx")] = jnum(d.speed(a.maxVinf));
    object[QStringLiteral("c3_max_approx")] = jnum(d.c3(a.maxC3));
    object[QStringLiteral("approx_min_burns")] = joptInt(a.minBurns);
    object[QStringLiteral("approx_max_burns")] = joptInt(a.maxBurns);
    object[QStringLiteral("approx_feasible")] = a.feasible;
    QJsonArray families;
    for (const auto& family : report.families) {
        QJsonObject f;
        f[QStringLiteral("n")] = family.burns;
        f[QStringLiteral("exists")] = family.exists;
        f[QStringLiteral("dv1_min")] = family.exists ? jnum(d.speed(family.firstImpulseMin)) : QJsonValue();
        f[QStringLiteral("dv1_max")] = family.exists ? jnum(d.speed(family.firstImpulseMax)) : QJsonValue();
        f[QStringLiteral("vinf_min")] = family.exists ? jnum(d.speed(family.minVinf)) : QJsonValue();
        f[QStringLiteral("vinf_max")] = family.exists ? jnum(d.speed(family.maxVinf)) : QJsonValue();
        f[QStringLiteral("short_burn_vinf_min")] =
            family.minVinfShortBurn ? jnum(d.speed(*family.minVinfShortBurn)) : QJsonValue();
        f[QStringLiteral("short_burn_vinf_max")] =
            family.maxVinfShortBurn ? jnum(d.speed(*family.maxVinfShortBurn)) : QJsonValue();
        const bool reachesAny = family.exists || family.reachesBound;
        f[QStringLiteral("c3_min")] = reachesAny ? jnum(d.c3(family.minC3)) : QJsonValue();
        f[QStringLiteral("c3_max")] = reachesAny ? jnum(d.c3(family.maxC3)) : QJsonValue();
        f[QStringLiteral("short_burn_c3_min")] = c3Value(family.minC3ShortBurn, d);
        f[QStringLiteral("short_burn_c3_max")] = c3Value(family.maxC3ShortBurn, d);
        f[QStringLiteral("reaches_target")] = reaches(family, report.target);
        f[QStringLiteral("reaches_vinf")] = reaches(family, report.target); // deprecated: reaches_target
        f[QStringLiteral("short_burn_ok")] = shortBurnAt(family, report.target);
        families.append(f);
    }
    object[QStringLiteral("families")] = families;
    return object;
}

QByteArray limitsCsvText(const EscapeProblem& problem, const LimitsReport& report, UnitSystem units)
{
    const Display d{units};
    const auto& a = report.approximate;
    auto optInt = [](const std::optional<int>& v) { return v ? QString::number(*v) : QString(); };
    QByteArray text;
    text += QStringLiteral("# perigee limits, units %1: speeds %2\n").arg(QString::fromLatin1(unitSystemName(units)), d.speedUnit()).toUtf8();
    text += problemCsvComment(problem, d.system);
    text += QStringLiteral("# %1,total_impulse=%2,tb_max_s=%3,dv_imax=%4,vinf_max_approx=%5,approx_min_burns=%6,"
                           "approx_max_burns=%7,approx_feasible=%8,c3_max_approx=%9\n")
                .arg(targetCsv(report.target.c3(), d), cnum(d.speed(a.totalImpulse)), cnum(a.maxBurnTime),
                     cnum(d.speed(a.maxImpulsePerBurn)), cnum(d.speed(a.maxVinf)), optInt(a.minBurns), optInt(a.maxBurns),
                     cbool(a.feasible), cnum(d.c3(a.maxC3)))
                .toUtf8();
    const QString speed = columnUnit(d.speedUnit());
    const QString c3 = columnUnit(d.c3Unit());
    text += csvLine({QStringLiteral("n"), QStringLiteral("exists"), QStringLiteral("dv1_min_") + speed,
                     QStringLiteral("dv1_max_") + speed, QStringLiteral("vinf_min_") + speed,
                     QStringLiteral("vinf_max_") + speed, QStringLiteral("short_burn_vinf_min_") + speed,
                     QStringLiteral("short_burn_vinf_max_") + speed, QStringLiteral("reaches_vinf"),
                     QStringLiteral("short_burn_ok"), QStringLiteral("c3_min_") + c3, QStringLiteral("c3_max_") + c3,
                     QStringLiteral("short_burn_c3_min_") + c3, QStringLiteral("short_burn_c3_max_") + c3,
                     QStringLiteral("reaches_target")});
    for (const auto& family : report.families) {
        auto opt = [&](const std::optional<double>& v) { return v ? cnum(d.speed(*v)) : QString(); };
        auto optC3 = [&](const std::optional<double>& v) { return v ? cnum(d.c3(*v)) : QString(); };
        auto ifExists = [&](double v) { return family.exists ? cnum(d.speed(v)) : QString(); };
        const bool reachesAny = family.exists || family.reachesBound;
        text += csvLine({QString::number(family.burns), cbool(family.exists), ifExists(family.firstImpulseMin),
                         ifExists(family.firstImpulseMax), ifExists(family.minVinf), ifExists(family.maxVinf),
                         opt(family.minVinfShortBurn), opt(family.maxVinfShortBurn), cbool(reaches(family, report.target)),
                         cbool(shortBurnAt(family, report.target)), reachesAny ? cnum(d.c3(family.minC3)) : QString(),
                         reachesAny ? cnum(d.c3(family.maxC3)) : QString(), optC3(family.minC3ShortBurn),
                         optC3(family.maxC3ShortBurn), cbool(reaches(family, report.target))});
    }
    return text;
}

QString limitsTable(const EscapeProblem& problem, const LimitsReport& report, UnitSystem units)
{
    const Display d{units};
    const auto& a = report.approximate;
    auto optInt = [](const std::optional<int>& v, const char* none) {
        return v ? QString::number(*v) : QString::fromLatin1(none);
    };
    QString text;
    text += QStringLiteral("Limits for %1\n").arg(targetHeadline(problem, report.target.c3(), d));
    text += QStringLiteral("  %1\n").arg(problemLine(problem, d.system));
    text += QStringLiteral("  V0 = %1 %4, VE = %2 %4, c = %3 %4, circular period %5 s\n")
                .arg(fixed(d.speed(problem.circularSpeed()), 1), fixed(d.speed(problem.escapeSpeed()), 1),
                     fixed(d.speed(problem.exhaustVelocity()), 1), d.speedUnit(), fixed(problem.circularPeriod(), 1));
    text += QStringLiteral("  total impulse dV_I = %1 %2\n").arg(fixed(d.speed(a.totalImpulse), 1), d.speedUnit());
    text += QStringLiteral("  short-burn limit Tb_max = %1 s, dV_Imax = %2 %4, V_inf,max (approximate) = %3 %4\n")
                .arg(fixed(a.maxBurnTime, 1),
                     std::isfinite(a.maxImpulsePerBurn) ? fixed(d.speed(a.maxImpulsePerBurn), 1) : QStringLiteral("unbounded"),
                     std::isfinite(a.maxVinf) ? fixed(d.speed(a.maxVinf), 1) : QStringLiteral("unbounded"), d.speedUnit());
    text += QStringLiteral("  approximate solution (Table 3.1): N from %1 to %2%3\n")
                .arg(optInt(a.minBurns, "-"), optInt(a.maxBurns, "unbounded"),
                     a.feasible ? QString() : QStringLiteral(" (no N satisfies both limits)"));
    text += QStringLiteral("\nTime-open families (lambda = 0):\n");
    TextTable table({QStringLiteral("N"), QStringLiteral("dV1 min (%1)").arg(d.speedUnit()),
                     QStringLiteral("dV1 max (%1)").arg(d.speedUnit()), QStringLiteral("V_inf min (%1)").arg(d.speedUnit()),
                     QStringLiteral("V_inf max (%1)").arg(d.speedUnit()),
                     QStringLiteral("short-burn V_inf (%1)").arg(d.speedUnit()), QStringLiteral("reaches"),
                     QStringLiteral("short")});
    for (const auto& family : report.families) {
        if (!family.exists) {
            table.addRow({QString::number(family.burns), QStringLiteral("-"), QStringLiteral("-"), QStringLiteral("-"),
                          QStringLiteral("-"), QStringLiteral("none"), QStringLiteral("no"), QStringLiteral("no")});
            continue;
        }
        QString shortRange = QStringLiteral("none");
        if (family.minVinfShortBurn && family.maxVinfShortBurn)
            shortRange = QStringLiteral("%1 - %2").arg(fixed(d.speed(*family.minVinfShortBurn), 1),
                                                       fixed(d.speed(*family.maxVinfShortBurn), 1));
        table.addRow({QString::number(family.burns), fixed(d.speed(family.firstImpulseMin), 1),
                      fixed(d.speed(family.firstImpulseMax), 1), fixed(d.speed(family.minVinf), 1),
                      fixed(d.speed(family.maxVinf), 1), shortRange, yesNo(reaches(family, report.target)),
                      yesNo(shortBurnAt(family, report.target))});
    }
    text += table.render();
    if (report.target.isBound()) {
        text += QStringLiteral("\nBound targets (C3 < 0), lambda = 0:\n");
        TextTable bound({QStringLiteral("N"), QStringLiteral("C3 min (%1)").arg(d.c3Unit()), QStringLiteral("C3 max (%1)").arg(d.c3Unit()),
                         QStringLiteral("short-burn C3 (%1)").arg(d.c3Unit()), QStringLiteral("reaches"), QStringLiteral("short")});
        for (const auto& family : report.families) {
            QString shortRange = QStringLiteral("none");
            if (family.minC3ShortBurn && family.maxC3ShortBurn)
                shortRange = QStringLiteral("%1 - %2").arg(sig(d.c3(*family.minC3ShortBurn), 6), sig(d.c3(*family.maxC3ShortBurn), 6));
            const bool any = family.exists || family.reachesBound;
            bound.addRow({QString::number(family.burns), any ? sig(d.c3(family.minC3), 6) : QStringLiteral("-"),
                          any ? sig(d.c3(family.maxC3), 6) : QStringLiteral("-"), shortRange,
                          yesNo(reaches(family, report.target)), yesNo(shortBurnAt(family, report.target))});
        }
        text += bound.render();
    }
    return text;
}

// ---- tradeoff -----------------------------------------------------------------------------

QJsonObject tradeoffJson(const EscapeProblem& problem, const TradeoffFamily& family, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = withUnits(units);
    object[QStringLiteral("problem")] = problemJson(problem, d.system);
    addTargetJson(object, problem, family.c3, d);
    QJsonArray curves;
    QJsonArray points;
    for (const auto& curve : family.curves) {
        QJsonObject c;
        c[QStringLiteral("n")] = curve.burns;
        c[QStringLiteral("status")] = statusText(curve.status);
        c[QStringLiteral("reason")] = format::reasonText(curve.reason, units);
        c[QStringLiteral("points")] = static_cast<int>(curve.points.size());
        curves.append(c);
        for (const auto& point : curve.points) {
            QJsonObject p;
            p[QStringLiteral("n")] = curve.burns;
            p[QStringLiteral("lambda")] = jnum(d.lambda(point.lambda));
            p[QStringLiteral("dv1")] = jnum(d.speed(point.firstImpulse));
            p[QStringLiteral("transfer_time_h")] = jnum(d.hours(point.transferTime));
            p[QStringLiteral("gravity_loss")] = jnum(d.speed(point.gravityLoss));
            p[QStringLiteral("longest_burn_time_s")] = jnum(point.longestBurnTime);
            p[QStringLiteral("short_burn_ok")] = point.shortBurnOk;
            p[QStringLiteral("on_envelope")] = point.onEnvelope;
            points.append(p);
        }
    }
    object[QStringLiteral("curves")] = curves;
    object[QStringLiteral("points")] = points;
    return object;
}

QByteArray tradeoffCsvText(const EscapeProblem& problem, const TradeoffFamily& family, UnitSystem units)
{
    const Display d{units};
    QByteArray text;
    text += QStringLiteral("# perigee tradeoff, units %1: %2 (speeds %3, C3 %4)\n")
                .arg(QString::fromLatin1(unitSystemName(units)), targetCsv(family.c3, d), d.speedUnit(), d.c3Unit())
                .toUtf8();
    text += problemCsvComment(problem, d.system);
    for (const auto& curve : family.curves)
        if (curve.status != Status::Ok)
            text += QStringLiteral("# n=%1: %2: %3\n")
                        .arg(QString::number(curve.burns), statusText(curve.status), format::reasonText(curve.reason, units))
                        .toUtf8();
    const QString speed = columnUnit(d.speedUnit());
    text += csvLine({QStringLiteral("n"), QStringLiteral("lambda_") + columnUnit(d.lambdaUnit()),
                     QStringLiteral("dv1_") + speed, QStringLiteral("transfer_time_h"),
                     QStringLiteral("gravity_loss_") + speed, QStringLiteral("longest_burn_time_s"),
                     QStringLiteral("short_burn_ok"), QStringLiteral("on_envelope")});
    for (const auto& curve : family.curves)
        for (const auto& point : curve.points)
            text += csvLine({QString::number(curve.burns), cnum(d.lambda(point.lambda)), cnum(d.speed(point.firstImpulse)),
                             cnum(d.hours(point.transferTime)), cnum(d.speed(point.gravityLoss)),
                             cnum(point.longestBurnTime), cbool(point.shortBurnOk), cbool(point.onEnvelope)});
    return text;
}

QString tradeoffTable(const EscapeProblem& problem, const TradeoffFamily& family, UnitSystem units)
{
    const Display d{units};
    QString text;
    text += QStringLiteral("Tradeoff for %1 (* = on the lower envelope)\n").arg(targetHeadline(problem, family.c3, d));
    text += QStringLiteral("  %1\n").arg(problemLine(problem, d.system));
    for (const auto& curve : family.curves) {
        text += QStringLiteral("\nN = %1").arg(curve.burns);
        if (curve.status != Status::Ok) {
            text += QStringLiteral(": %1: %2\n").arg(statusText(curve.status), format::reasonText(curve.reason, units));
            if (curve.points.empty())
                continue;
        } else {
            text += QLatin1Char('\n');
        }
        TextTable table({QStringLiteral("lambda (%1)").arg(d.lambdaUnit()), QStringLiteral("dV1 (%1)").arg(d.speedUnit()),
                         QStringLiteral("T_s (h)"), QStringLiteral("loss (%1)").arg(d.speedUnit()),
                         QStringLiteral("longest Tb (s)"), QStringLiteral("short"), QStringLiteral("env")});
        for (const auto& point : curve.points)
            table.addRow({fixed(d.lambda(point.lambda), 1), fixed(d.speed(point.firstImpulse), 1),
                          fixed(d.hours(point.transferTime), 3), fixed(d.speed(point.gravityLoss), 2),
                          fixed(point.longestBurnTime, 1), yesNo(point.shortBurnOk),
                          point.onEnvelope ? QStringLiteral("*") : QString()});
        text += table.render();
    }
    return text;
}

// ---- best ---------------------------------------------------------------------------------

namespace {

QJsonArray bestCandidatesJson(const BestResult& result, const Display& d)
{
    QJsonArray candidates;
    for (const auto& candidate : result.candidates) {
        QJsonObject c;
        c[QStringLiteral("n")] = candidate.burns;
        c[QStringLiteral("status")] = statusText(candidate.status);
        const bool ok = candidate.status == Status::Ok;
        c[QStringLiteral("gravity_loss")] = ok ? jnum(d.speed(candidate.gravityLoss)) : QJsonValue();
        c[QStringLiteral("lambda")] = ok ? jnum(d.lambda(candidate.lambda)) : QJsonValue();
        c[QStringLiteral("reason")] = format::reasonText(candidate.reason, d.system);
        c[QStringLiteral("best")] = ok && candidate.burns == result.burns;
        candidates.append(c);
    }
    return candidates;
}

const Schedule& bestSchedule(const BestResult& result)
{
    static const Schedule empty;
    return result.best.schedule ? *result.best.schedule : empty;
}

} // namespace

QJsonObject bestJson(const EscapeProblem& problem, const BestResult& result, double requiredTransferTime, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = scheduleJson(problem, bestSchedule(result), units);
    object[QStringLiteral("required_transfer_time_h")] = jnum(d.hours(requiredTransferTime));
    object[QStringLiteral("candidates")] = bestCandidatesJson(result, d);
    return object;
}

QByteArray bestCsvText(const EscapeProblem& problem, const BestResult& result, double requiredTransferTime, UnitSystem units)
{
    const Display d{units};
    QByteArray text = scheduleCsvComments(problem, bestSchedule(result), d);
    text += QStringLiteral("# best: n_burns=%1,required_transfer_time_h=%2\n")
                .arg(QString::number(result.burns), cnum(d.hours(requiredTransferTime)))
                .toUtf8();
    for (const auto& candidate : result.candidates) {
        if (candidate.status == Status::Ok)
            text += QStringLiteral("# candidate n=%1: gravity_loss=%2,lambda=%3\n")
                        .arg(QString::number(candidate.burns), cnum(d.speed(candidate.gravityLoss)),
                             cnum(d.lambda(candidate.lambda)))
                        .toUtf8();
        else
            text += QStringLiteral("# candidate n=%1: %2: %3\n")
                        .arg(QString::number(candidate.burns), statusText(candidate.status),
                             format::reasonText(candidate.reason, units))
                        .toUtf8();
    }
    return text + scheduleCsvBody(bestSchedule(result), d);
}

QString bestTable(const EscapeProblem& problem, const BestResult& result, double requiredTransferTime, UnitSystem units)
{
    const Display d{units};
    QString text = QStringLiteral("Best N for T_s = %1 h: N = %2\n\n").arg(fixed(d.hours(requiredTransferTime), 3)).arg(result.burns);
    text += scheduleTable(problem, bestSchedule(result), units);
    text += QStringLiteral("\nCandidates:\n");
    TextTable table({QStringLiteral("N"), QStringLiteral("loss (%1)").arg(d.speedUnit()),
                     QStringLiteral("lambda (%1)").arg(d.lambdaUnit()), QStringLiteral("note")});
    for (const auto& candidate : result.candidates) {
        const bool ok = candidate.status == Status::Ok;
        QString note = ok ? (candidate.burns == result.burns ? QStringLiteral("best") : QString())
                          : statusText(candidate.status) + QStringLiteral(": ") + format::reasonText(candidate.reason, units);
        table.addRow({QString::number(candidate.burns), ok ? fixed(d.speed(candidate.gravityLoss), 2) : QStringLiteral("-"),
                      ok ? fixed(d.lambda(candidate.lambda), 1) : QStringLiteral("-"), note});
    }
    table.setLeftAligned(3);
    text += table.render();
    return text;
}

// ---- optimum ------------------------------------------------------------------------------

namespace {

const Schedule& recursionSchedule(const OptimumReport& report)
{
    static const Schedule empty;
    return report.recursion.schedule ? *report.recursion.schedule : empty;
}

} // namespace

QJsonObject optimumJson(const EscapeProblem& problem, const OptimumReport& report, const Target& target,
                        std::optional<double> transferTime, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = withUnits(units);
    object[QStringLiteral("problem")] = problemJson(problem, d.system);
    addTargetJson(object, problem, target.c3(), d);
    object[QStringLiteral("n_burns")] = recursionSchedule(report).burnCount();
    object[QStringLiteral("required_transfer_time_h")] = transferTime ? jnum(d.hours(*transferTime)) : QJsonValue();
    QJsonObject recursion = scheduleJson(problem, recursionSchedule(report), units);
    recursion.remove(QStringLiteral("units"));
    recursion.remove(QStringLiteral("unit_system"));
    recursion.remove(QStringLiteral("problem"));
    object[QStringLiteral("recursion")] = recursion;
    object[QStringLiteral("first_order")] = exactJson(report.firstOrder, d);
    object[QStringLiteral("true_optimum")] = exactJson(report.trueOptimum, d);
    return object;
}

QByteArray optimumCsvText(const EscapeProblem& problem, const OptimumReport& report, const Target& target,
                          std::optional<double> transferTime, UnitSystem units)
{
    const Display d{units};
    const Schedule& recursion = recursionSchedule(report);
    QByteArray text;
    text += QStringLiteral("# perigee optimum, units %1: speeds %2\n").arg(QString::fromLatin1(unitSystemName(units)), d.speedUnit()).toUtf8();
    text += problemCsvComment(problem, d.system);
    text += QStringLiteral("# %1,n_burns=%2,required_transfer_time_h=%3\n")
                .arg(targetCsv(target.c3(), d), QString::number(recursion.burnCount()),
                     transferTime ? cnum(d.hours(*transferTime)) : QString())
                .toUtf8();
    auto summary = [&](const char* name, const ExactSolution& s) {
        text += QStringLiteral("# %1: status=%2,residual=%3,iterations=%4,gravity_loss=%5,transfer_time_h=%6,"
                               "max_impulse_difference=%7,gravity_loss_difference=%8%9\n")
                    .arg(QString::fromLatin1(name), statusText(s.status), cnum(s.residualNorm), QString::number(s.iterations),
                         s.schedule.burns.empty() ? QString() : cnum(d.speed(s.schedule.gravityLoss)),
                         s.schedule.burns.empty() ? QString() : cnum(d.hours(s.schedule.transferTime)),
                         cnum(d.speed(s.maxImpulseDifference)), cnum(d.speed(s.gravityLossDifference)),
                         s.reason.empty() ? QString() : QStringLiteral(",reason=") + format::reasonText(s.reason, units))
                    .toUtf8();
    };
    text += QStringLiteral("# recursion: gravity_loss=%1,transfer_time_h=%2,lambda=%3\n")
                .arg(cnum(d.speed(recursion.gravityLoss)), cnum(d.hours(recursion.transferTime)),
                     cnum(d.lambda(recursion.lambda)))
                .toUtf8();
    summary("first_order", report.firstOrder);
    summary("true_optimum", report.trueOptimum);
    const QString speed = columnUnit(d.speedUnit());
    text += csvLine({QStringLiteral("k"), QStringLiteral("recursion_dv_") + speed, QStringLiteral("first_order_dv_") + speed,
                     QStringLiteral("true_optimum_dv_") + speed});
    auto at = [](const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : std::nan(""); };
    for (std::size_t i = 0; i < recursion.burns.size(); ++i)
        text += csvLine({QString::number(i + 1), cnum(d.speed(recursion.burns[i].impulse)),
                         cnum(d.speed(at(report.firstOrder.impulses, i))), cnum(d.speed(at(report.trueOptimum.impulses, i)))});
    return text;
}

QString optimumTable(const EscapeProblem& problem, const OptimumReport& report, const Target& target,
                     std::optional<double> transferTime, UnitSystem units)
{
    const Display d{units};
    const Schedule& recursion = recursionSchedule(report);
    QString text;
    text += QStringLiteral("Optimum for %1, N = %2, %3\n")
                .arg(targetHeadline(problem, target.c3(), d))
                .arg(recursion.burnCount())
                .arg(transferTime ? QStringLiteral("T_s = %1 h").arg(fixed(d.hours(*transferTime), 3))
                                  : QStringLiteral("time-open"));
    text += QStringLiteral("  %1\n\n").arg(problemLine(problem, d.system));
    TextTable summary({QStringLiteral("solution"), QStringLiteral("status"), QStringLiteral("loss (%1)").arg(d.speedUnit()),
                       QStringLiteral("T_s (h)"), QStringLiteral("residual"), QStringLiteral("iterations"),
                       QStringLiteral("max |ddV| (%1)").arg(d.speedUnit()), QStringLiteral("d loss (%1)").arg(d.speedUnit())});
    summary.setLeftAligned(0);
    summary.addRow({QStringLiteral("recursion (3.2-19)"), statusText(report.recursion.status), fixed(d.speed(recursion.gravityLoss), 4),
                    fixed(d.hours(recursion.transferTime), 4), QStringLiteral("-"),
                    QString::number(report.recursion.iterations), QStringLiteral("-"), QStringLiteral("-")});
    auto row = [&](const QString& name, const ExactSolution& s) {
        const bool has = !s.schedule.burns.empty();
        summary.addRow({name, statusText(s.status), has ? fixed(d.speed(s.schedule.gravityLoss), 4) : QStringLiteral("-"),
                        has ? fixed(d.hours(s.schedule.transferTime), 4) : QStringLiteral("-"), sig(s.residualNorm, 3),
                        QString::number(s.iterations), sig(d.speed(s.maxImpulseDifference), 3),
                        sig(d.speed(s.gravityLossDifference), 3)});
    };
    row(QStringLiteral("first-order (3.2-13)"), report.firstOrder);
    row(QStringLiteral("true optimum"), report.trueOptimum);
    text += summary.render();
    for (const auto* s : {&report.firstOrder, &report.trueOptimum})
        if (!s->reason.empty())
            text += QStringLiteral("  %1: %2\n")
                        .arg(s == &report.firstOrder ? QStringLiteral("first-order") : QStringLiteral("true optimum"),
                             format::reasonText(s->reason, units));
    text += QLatin1Char('\n');
    TextTable impulses({QStringLiteral("k"), QStringLiteral("recursion dV (%1)").arg(d.speedUnit()),
                        QStringLiteral("first-order dV (%1)").arg(d.speedUnit()),
                        QStringLiteral("true optimum dV (%1)").arg(d.speedUnit())});
    auto at = [](const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : std::nan(""); };
    for (std::size_t i = 0; i < recursion.burns.size(); ++i)
        impulses.addRow({QString::number(i + 1), fixed(d.speed(recursion.burns[i].impulse), 3),
                         fixed(d.speed(at(report.firstOrder.impulses, i)), 3),
                         fixed(d.speed(at(report.trueOptimum.impulses, i)), 3)});
    text += impulses.render();
    return text;
}

// ---- verify -------------------------------------------------------------------------------

QJsonObject verifyJson(const EscapeProblem& problem, const Schedule& schedule,
                       const std::vector<VerificationResult>& results, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = withUnits(units);
    object[QStringLiteral("problem")] = problemJson(problem, d.system);
    addTargetJson(object, problem, schedule.c3, d);
    object[QStringLiteral("n_burns")] = schedule.burnCount();
    object[QStringLiteral("lambda")] = jnum(d.lambda(schedule.lambda));
    object[QStringLiteral("predicted_loss")] = jnum(d.speed(schedule.gravityLoss));
    object[QStringLiteral("total_impulse")] = jnum(d.speed(schedule.totalImpulse));
    QJsonObject steering;
    for (const auto& result : results) {
        QJsonObject r;
        r[QStringLiteral("status")] = statusText(result.status);
        if (!result.reason.empty())
            r[QStringLiteral("reason")] = format::reasonText(result.reason, units);
        r[QStringLiteral("integrated_loss")] = jnum(d.speed(result.integratedLoss));
        r[QStringLiteral("predicted_loss")] = jnum(d.speed(result.predictedLoss));
        r[QStringLiteral("final_vinf")] = result.finalC3 < 0.0 ? QJsonValue() : jnum(d.speed(result.finalVinf));
        r[QStringLiteral("final_c3")] = jnum(d.c3(result.finalC3));
        r[QStringLiteral("propellant_fraction")] = jnum(result.propellantFraction);
        r[QStringLiteral("function_evaluations")] = static_cast<double>(result.functionEvaluations);
        QJsonArray burns;
        for (const auto& burn : result.burns) {
            QJsonObject b;
            b[QStringLiteral("k")] = burn.index;
            b[QStringLiteral("burn_time_s")] = jnum(burn.burnTime);
            b[QStringLiteral("integrated_loss")] = jnum(d.speed(burn.integratedLoss));
            b[QStringLiteral("predicted_loss")] = jnum(d.speed(burn.predictedLoss));
            b[QStringLiteral("perigee_displacement")] = jnum(d.distance(burn.perigeeDisplacement));
            b[QStringLiteral("predicted_displacement")] = jnum(d.distance(burn.predictedDisplacement));
            b[QStringLiteral("perigee_drift_deg")] = jnum(burn.perigeeDrift * 180.0 / constants::pi);
            burns.append(b);
        }
        r[QStringLiteral("burns")] = burns;
        steering[QString::fromLatin1(steeringLawName(result.steering))] = r;
    }
    object[QStringLiteral("steering")] = steering;
    return object;
}

QByteArray verifyCsvText(const EscapeProblem& problem, const Schedule& schedule,
                         const std::vector<VerificationResult>& results, UnitSystem units)
{
    const Display d{units};
    QByteArray text;
    text += QStringLiteral("# perigee verify, units %1: speeds %2, distances %3\n")
                .arg(QString::fromLatin1(unitSystemName(units)), d.speedUnit(), d.distanceUnit())
                .toUtf8();
    text += problemCsvComment(problem, d.system);
    text += QStringLiteral("# %1,n_burns=%2,lambda=%3,predicted_loss=%4,total_impulse=%5\n")
                .arg(targetCsv(schedule.c3, d), QString::number(schedule.burnCount()), cnum(d.lambda(schedule.lambda)),
                     cnum(d.speed(schedule.gravityLoss)), cnum(d.speed(schedule.totalImpulse)))
                .toUtf8();
    for (const auto& result : results)
        text += QStringLiteral("# %1: status=%2,integrated_loss=%3,predicted_loss=%4,%5,propellant_fraction=%6,"
                               "function_evaluations=%7%8\n")
                    .arg(QString::fromLatin1(steeringLawName(result.steering)), statusText(result.status),
                         cnum(d.speed(result.integratedLoss)), cnum(d.speed(result.predictedLoss)),
                         QStringLiteral("final_vinf=%1,final_c3=%2")
                             .arg(result.finalC3 < 0.0 ? QString() : cnum(d.speed(result.finalVinf)), cnum(d.c3(result.finalC3))),
                         cnum(result.propellantFraction),
                         QString::number(result.functionEvaluations),
                         result.reason.empty() ? QString() : QStringLiteral(",reason=") + format::reasonText(result.reason, units))
                    .toUtf8();
    const QString speed = columnUnit(d.speedUnit());
    const QString distance = columnUnit(d.distanceUnit());
    text += csvLine({QStringLiteral("steering"), QStringLiteral("k"), QStringLiteral("burn_time_s"),
                     QStringLiteral("integrated_loss_") + speed, QStringLiteral("predicted_loss_") + speed,
                     QStringLiteral("perigee_displacement_") + distance, QStringLiteral("predicted_displacement_") + distance,
                     QStringLiteral("perigee_drift_deg")});
    for (const auto& result : results)
        for (const auto& burn : result.burns)
            text += csvLine({QString::fromLatin1(steeringLawName(result.steering)), QString::number(burn.index), cnum(burn.burnTime),
                             cnum(d.speed(burn.integratedLoss)), cnum(d.speed(burn.predictedLoss)),
                             cnum(d.distance(burn.perigeeDisplacement)), cnum(d.distance(burn.predictedDisplacement)),
                             cnum(burn.perigeeDrift * 180.0 / constants::pi)});
    return text;
}

QString verifyTable(const EscapeProblem& problem, const Schedule& schedule,
                    const std::vector<VerificationResult>& results, UnitSystem units)
{
    const Display d{units};
    QString text;
    text += QStringLiteral("Verification of the %1-burn schedule to %2, lambda = %3 %4\n")
                .arg(schedule.burnCount())
                .arg(targetHeadline(problem, schedule.c3, d), fixed(d.lambda(schedule.lambda), 1), d.lambdaUnit());
    text += QStringLiteral("  %1\n").arg(problemLine(problem, d.system));
    text += QStringLiteral("  total impulse %1 %3, predicted (Robbins) gravity loss %2 %3\n\n")
                .arg(fixed(d.speed(schedule.totalImpulse), 1), fixed(d.speed(schedule.gravityLoss), 3), d.speedUnit());
    TextTable summary({QStringLiteral("steering"), QStringLiteral("status"), QStringLiteral("integrated loss (%1)").arg(d.speedUnit()),
                       QStringLiteral("predicted (%1)").arg(d.speedUnit()),
                       schedule.isBound() ? QStringLiteral("final C3 (%1)").arg(d.c3Unit())
                                          : QStringLiteral("final V_inf (%1)").arg(d.speedUnit()),
                       QStringLiteral("propellant"), QStringLiteral("RHS evals")});
    summary.setLeftAligned(0);
    for (const auto& result : results)
        summary.addRow({QString::fromLatin1(steeringLawName(result.steering)), statusText(result.status),
                        fixed(d.speed(result.integratedLoss), 3), fixed(d.speed(result.predictedLoss), 3),
                        schedule.isBound() ? sig(d.c3(result.finalC3), 6) : fixed(d.speed(result.finalVinf), 2),
                        fixed(result.propellantFraction, 5),
                        QString::number(result.functionEvaluations)});
    text += summary.render();
    for (const auto& result : results) {
        if (!result.reason.empty())
            text += QStringLiteral("  %1: %2\n").arg(QString::fromLatin1(steeringLawName(result.steering)), format::reasonText(result.reason, units));
        if (result.burns.empty())
            continue;
        text += QStringLiteral("\n%1 steering, per burn:\n").arg(QString::fromLatin1(steeringLawName(result.steering)));
        TextTable burns({QStringLiteral("k"), QStringLiteral("Tb (s)"), QStringLiteral("integrated (%1)").arg(d.speedUnit()),
                         QStringLiteral("predicted (%1)").arg(d.speedUnit()),
                         QStringLiteral("perigee shift (%1)").arg(d.distanceUnit()),
                         QStringLiteral("(2.1-4) (%1)").arg(d.distanceUnit()), QStringLiteral("drift (deg)")});
        for (const auto& burn : result.burns)
            burns.addRow({QString::number(burn.index), fixed(burn.burnTime, 2), fixed(d.speed(burn.integratedLoss), 3),
                          fixed(d.speed(burn.predictedLoss), 3), fixed(d.distance(burn.perigeeDisplacement), 3),
                          fixed(d.distance(burn.predictedDisplacement), 3), fixed(burn.perigeeDrift * 180.0 / constants::pi, 4)});
        text += burns.render();
    }
    return text;
}

QByteArray trajectoryCsvHeader(UnitSystem units)
{
    const Display d{units};
    const QString distance = columnUnit(d.distanceUnit());
    const QString speed = columnUnit(d.speedUnit());
    return csvLine({QStringLiteral("steering"), QStringLiteral("t_s"), QStringLiteral("x_") + distance,
                    QStringLiteral("y_") + distance, QStringLiteral("z_") + distance, QStringLiteral("vx_") + speed,
                    QStringLiteral("vy_") + speed, QStringLiteral("vz_") + speed, QStringLiteral("mass_fraction"),
                    QStringLiteral("thrusting")});
}

QByteArray trajectoryCsvRow(SteeringLaw law, const TrajectorySample& sample, UnitSystem units)
{
    const Display d{units};
    return csvLine({QString::fromLatin1(steeringLawName(law)), cnum(sample.time), cnum(d.distance(sample.position.x())),
                    cnum(d.distance(sample.position.y())), cnum(d.distance(sample.position.z())),
                    cnum(d.speed(sample.velocity.x())), cnum(d.speed(sample.velocity.y())),
                    cnum(d.speed(sample.velocity.z())), cnum(sample.massFraction),
                    sample.thrusting ? QStringLiteral("1") : QStringLiteral("0")});
}

// ---- tgo ----------------------------------------------------------------------------------

namespace {

QJsonArray vectorJson(const Eigen::Vector3d& v, double factor)
{
    return QJsonArray{jnum(v.x() / factor), jnum(v.y() / factor), jnum(v.z() / factor)};
}

} // namespace

QJsonObject tgoJson(const CoppsInput& input, const CoppsEstimate& estimate, const CoppsIntegrated& integrated, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = withUnits(units);
    QJsonObject in;
    in[QStringLiteral("vg")] = vectorJson(input.velocityToBeGained, unitFactor(units, Quantity::Speed));
    in[QStringLiteral("b")] = vectorJson(input.bVector, unitFactor(units, Quantity::Acceleration));
    in[QStringLiteral("tau_s")] = jnum(input.massTimeConstant);
    in[QStringLiteral("at")] = jnum(d.accel(input.thrustAcceleration));
    object[QStringLiteral("input")] = in;
    object[QStringLiteral("burn_time_s")] = estimate.usable ? jnum(estimate.burnTime) : QJsonValue();
    object[QStringLiteral("delta_v")] = estimate.usable ? jnum(d.speed(estimate.deltaV)) : QJsonValue();
    object[QStringLiteral("usable")] = estimate.usable;
    if (!estimate.usable)
        object[QStringLiteral("reason")] = format::reasonText(estimate.reason, units);
    QJsonObject integ;
    integ[QStringLiteral("completed")] = integrated.completed;
    integ[QStringLiteral("burn_time_s")] = integrated.completed ? jnum(integrated.burnTime) : QJsonValue();
    integ[QStringLiteral("delta_v")] = integrated.completed ? jnum(d.speed(integrated.deltaV)) : QJsonValue();
    if (!integrated.completed)
        integ[QStringLiteral("reason")] = format::reasonText(integrated.reason, units);
    object[QStringLiteral("integrated")] = integ;
    return object;
}

QByteArray tgoCsvText(const CoppsInput& input, const CoppsEstimate& estimate, const CoppsIntegrated& integrated, UnitSystem units)
{
    Q_UNUSED(input);
    const Display d{units};
    const QString speed = columnUnit(d.speedUnit());
    QByteArray text = QStringLiteral("# perigee tgo, units %1: speeds %2\n").arg(QString::fromLatin1(unitSystemName(units)), d.speedUnit()).toUtf8();
    text += csvLine({QStringLiteral("burn_time_s"), QStringLiteral("delta_v_") + speed, QStringLiteral("usable"),
                     QStringLiteral("reason"), QStringLiteral("integrated_completed"),
                     QStringLiteral("integrated_burn_time_s"), QStringLiteral("integrated_delta_v_") + speed});
    text += csvLine({estimate.usable ? cnum(estimate.burnTime) : QString(),
                     estimate.usable ? cnum(d.speed(estimate.deltaV)) : QString(), cbool(estimate.usable),
                     estimate.usable ? QString() : format::reasonText(estimate.reason, units), cbool(integrated.completed),
                     integrated.completed ? cnum(integrated.burnTime) : QString(),
                     integrated.completed ? cnum(d.speed(integrated.deltaV)) : QString()});
    return text;
}

QString tgoTable(const CoppsInput& input, const CoppsEstimate& estimate, const CoppsIntegrated& integrated, UnitSystem units)
{
    const Display d{units};
    const double sf = unitFactor(units, Quantity::Speed);
    const double af = unitFactor(units, Quantity::Acceleration);
    QString text;
    text += QStringLiteral("Copps time-to-go estimate\n");
    text += QStringLiteral("  Vg = (%1, %2, %3) %4, b = (%5, %6, %7) %8, tau = %9 s, a_T = %10 %8\n")
                .arg(sig(input.velocityToBeGained.x() / sf, 8), sig(input.velocityToBeGained.y() / sf, 8),
                     sig(input.velocityToBeGained.z() / sf, 8), d.speedUnit(), sig(input.bVector.x() / af, 8),
                     sig(input.bVector.y() / af, 8), sig(input.bVector.z() / af, 8), d.accelUnit(),
                     sig(input.massTimeConstant, 8))
                .arg(sig(d.accel(input.thrustAcceleration), 8));
    if (!estimate.usable)
        text += QStringLiteral("  estimate not usable: %1\n").arg(format::reasonText(estimate.reason, units));
    if (!integrated.completed)
        text += QStringLiteral("  integration did not complete: %1\n").arg(format::reasonText(integrated.reason, units));
    text += QLatin1Char('\n');
    TextTable table({QString(), QStringLiteral("burn time (s)"), QStringLiteral("delta-v (%1)").arg(d.speedUnit())});
    table.setLeftAligned(0);
    table.addRow({QStringLiteral("estimate (Copps)"), estimate.usable ? fixed(estimate.burnTime, 3) : QStringLiteral("-"),
                  estimate.usable ? fixed(d.speed(estimate.deltaV), 3) : QStringLiteral("-")});
    table.addRow({QStringLiteral("integrated"), integrated.completed ? fixed(integrated.burnTime, 3) : QStringLiteral("-"),
                  integrated.completed ? fixed(d.speed(integrated.deltaV), 3) : QStringLiteral("-")});
    text += table.render();
    return text;
}

QByteArray meterCsvText(const std::vector<MeterSample>& samples, UnitSystem units)
{
    const Display d{units};
    const QString speed = columnUnit(d.speedUnit());
    QByteArray text = csvLine({QStringLiteral("time_s"), QStringLiteral("estimated_time_to_go_s"),
                               QStringLiteral("true_time_to_go_s"), QStringLiteral("estimated_delta_v_") + speed,
                               QStringLiteral("true_delta_v_") + speed, QStringLiteral("velocity_to_be_gained_") + speed});
    for (const auto& s : samples)
        text += csvLine({cnum(s.time), cnum(s.estimatedTimeToGo), cnum(s.trueTimeToGo), cnum(d.speed(s.estimatedDeltaV)),
                         cnum(d.speed(s.trueDeltaV)), cnum(d.speed(s.velocityToBeGained))});
    return text;
}

} // namespace perigee::io
