#include "perigee/io/departure_report.h"

#include "perigee/constants.h"
#include "perigee/io/report.h"

#include "format.h"

#include <QJsonArray>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

namespace perigee::io {

namespace {

constexpr double kDegree = 180.0 / constants::pi;
using format::cnum;
using format::columnUnit;
using format::csvLine;
using format::fixed;
using format::jnum;

// Degrees, [0, 360) for right ascensions and nodes.
double raDeg(double radians)
{
    double d = std::fmod(radians * kDegree, 360.0);
    if (d < 0.0)
        d += 360.0;
    return d >= 360.0 ? 0.0 : d;
}

enum class Kind { Angle, Degrees, C3, Hours, Seconds, Speed, Plain };

// One numeric column: its JSON key, where it nests (empty: top level of the row), the
// table header, the quantity, the value in SI/radians.
template <class Row>
struct Column {
    QString key;
    QString group;   // "no_j2", "j2_bias", "achieved" or empty
    QString header;  // table header without the unit
    Kind kind;
    int decimals;
    std::function<double(const Row&)> value;
};

struct Units {
    UnitSystem system;
    double display(Kind kind, double si) const
    {
        switch (kind) {
        case Kind::Angle: return raDeg(si);
        case Kind::Degrees: return si * kDegree;
        case Kind::C3: return si / unitFactor(system, Quantity::C3);
        case Kind::Hours: return si / constants::hour;
        case Kind::Seconds: return si;
        case Kind::Speed: return toDisplay(system, Quantity::Speed, si);
        case Kind::Plain: return si;
        }
        return si;
    }
    QString unit(Kind kind) const
    {
        switch (kind) {
        case Kind::Angle:
        case Kind::Degrees: return QStringLiteral("deg");
        case Kind::C3: return QString::fromLatin1(unitName(system, Quantity::C3));
        case Kind::Hours: return QStringLiteral("h");
        case Kind::Seconds: return QStringLiteral("s");
        case Kind::Speed: return QString::fromLatin1(unitName(system, Quantity::Speed));
        case Kind::Plain: return {};
        }
        return {};
    }
    // CSV name: the JSON key (group_ prefixed), with the unit appended where the system decides it.
    template <class Row>
    QString csvName(const Column<Row>& c) const
    {
        const QString base = c.group.isEmpty() ? c.key : c.group + QLatin1Char('_') + c.key;
        return c.kind == Kind::C3 || c.kind == Kind::Speed ? base + QLatin1Char('_') + columnUnit(unit(c.kind)) : base;
    }
};

const std::vector<Column<AimedDeparture>>& solutionColumns()
{
    using S = AimedDeparture;
    static const std::vector<Column<S>> columns = {
        {QStringLiteral("raan_deg"), {}, QStringLiteral("RAAN"), Kind::Angle, 6, [](const S& s) { return s.orientation.raan; }},
        {QStringLiteral("ignition_arg_latitude_deg"), {}, QStringLiteral("ignition u"), Kind::Angle, 6,
         [](const S& s) { return s.orientation.ignitionArgumentOfLatitude; }},
        {QStringLiteral("raan_deg"), QStringLiteral("no_j2"), QStringLiteral("no-J2 RAAN"), Kind::Angle, 6,
         [](const S& s) { return s.noJ2.raan; }},
        {QStringLiteral("ignition_arg_latitude_deg"), QStringLiteral("no_j2"), QStringLiteral("no-J2 u"), Kind::Angle, 6,
         [](const S& s) { return s.noJ2.ignitionArgumentOfLatitude; }},
        {QStringLiteral("raan_deg"), QStringLiteral("j2_bias"), QStringLiteral("bias RAAN"), Kind::Degrees, 4,
         [](const S& s) { return s.raanBias; }},
        {QStringLiteral("ignition_arg_latitude_deg"), QStringLiteral("j2_bias"), QStringLiteral("bias u"), Kind::Degrees, 4,
         [](const S& s) { return s.ignitionBias; }},
        {QStringLiteral("miss_if_j2_ignored_deg"), {}, QStringLiteral("miss if J2 ignored"), Kind::Degrees, 4,
         [](const S& s) { return s.missIfJ2Ignored; }},
        {QStringLiteral("rla_deg"), QStringLiteral("achieved"), QStringLiteral("RLA"), Kind::Angle, 6,
         [](const S& s) { return s.flight.ok() ? s.flight.rightAscension : std::nan(""); }},
        {QStringLiteral("dla_deg"), QStringLiteral("achieved"), QStringLiteral("DLA"), Kind::Degrees, 6,
         [](const S& s) { return s.flight.ok() ? s.flight.declination : std::nan(""); }},
        {QStringLiteral("c3"), QStringLiteral("achieved"), QStringLiteral("C3"), Kind::C3, 4,
         [](const S& s) { return s.flight.ok() ? s.flight.c3 : std::nan(""); }},
        {QStringLiteral("total_time_h"), {}, QStringLiteral("T"), Kind::Hours, 3,
         [](const S& s) { return s.flight.ok() ? s.flight.totalTime : std::nan(""); }},
        {QStringLiteral("integrated_loss"), {}, QStringLiteral("gravity loss"), Kind::Speed, 3,
         [](const S& s) { return s.flight.ok() ? s.flight.integratedLoss : std::nan(""); }},
    };
    return columns;
}

const std::vector<Column<DepartureBurn>>& burnColumns()
{
    using B = DepartureBurn;
    static const std::vector<Column<B>> columns = {
        {QStringLiteral("start_time_s"), {}, QStringLiteral("start"), Kind::Seconds, 2, [](const B& b) { return b.startTime; }},
        {QStringLiteral("burn_time_s"), {}, QStringLiteral("Tb"), Kind::Seconds, 3, [](const B& b) { return b.burnTime; }},
        {QStringLiteral("apse_ra_deg"), {}, QStringLiteral("apse RA"), Kind::Angle, 4, [](const B& b) { return b.apseRightAscension; }},
        {QStringLiteral("apse_dec_deg"), {}, QStringLiteral("apse Dec"), Kind::Degrees, 4, [](const B& b) { return b.apseDeclination; }},
        {QStringLiteral("raan_deg"), {}, QStringLiteral("RAAN"), Kind::Angle, 4, [](const B& b) { return b.raan; }},
        {QStringLiteral("inclination_deg"), {}, QStringLiteral("i"), Kind::Degrees, 4, [](const B& b) { return b.inclination; }},
    };
    return columns;
}

const std::vector<Column<DepartureWindow>>& windowColumns()
{
    using W = DepartureWindow;
    static const std::vector<Column<W>> columns = {
        {QStringLiteral("start_h"), {}, QStringLiteral("ignition after epoch"), Kind::Hours, 4, [](const W& w) { return w.startTime; }},
        {QStringLiteral("loiter_revolutions"), {}, QStringLiteral("loiter revs"), Kind::Plain, 3,
         [](const W& w) { return w.loiterRevolutions; }},
        {QStringLiteral("raan_deg"), {}, QStringLiteral("RAAN"), Kind::Angle, 4, [](const W& w) { return w.raan; }},
        {QStringLiteral("raan_error_deg"), {}, QStringLiteral("RAAN error"), Kind::Degrees, 4, [](const W& w) { return w.raanError; }},
    };
    return columns;
}

QString headerWithUnit(const QString& header, const QString& unit)
{
    return unit.isEmpty() ? header : QStringLiteral("%1 (%2)").arg(header, unit);
}

// Aligned text table, right-aligned cells (the first column left).
QString renderTable(const QStringList& headers, const std::vector<QStringList>& rows)
{
    format::TextTable table(headers);
    table.setLeftAligned(0);
    for (const auto& r : rows)
        table.addRow(r);
    return table.render();
}

QString j2Text(const DepartureRequest& r, const Units& u)
{
    if (r.j2 == 0.0)
        return QStringLiteral("J2 off (point mass)");
    return QStringLiteral("J2 = %1 at Re = %2 %3 (%4)")
        .arg(QString::number(r.j2, 'g', 9), fixed(toDisplay(u.system, Quantity::Distance, r.j2ReferenceRadius), 3),
             QString::fromLatin1(unitName(u.system, Quantity::Distance)), r.j2Source);
}

} // namespace

QString departureJsonKeys()
{
    auto names = [](const auto& columns) {
        QStringList top;
        std::map<QString, QStringList> groups;
        for (const auto& c : columns)
            (c.group.isEmpty() ? top : groups[c.group]) << c.key;
        for (const auto& [group, keys] : groups)
            top << group + QLatin1Char('{') + keys.join(QStringLiteral(", ")) + QLatin1Char('}');
        return top.join(QStringLiteral(", "));
    };
    return QStringLiteral("target{c3, rla_deg, dla_deg}, vinf, inclination_deg, n_burns, schedule, steering, j2{value, reference_radius, "
                          "source}, status, reason, least_inclination_deg, schedule_status, in_plane_sweep_deg, solutions[branch, "
                          "status, reason, %1, burns[k, %2], windows[branch, %3]]")
        .arg(names(solutionColumns()), names(burnColumns()), names(windowColumns()));
}

QJsonObject departureJson(const EscapeProblem& problem, const DepartureRequest& request, const DepartureAim& aim, UnitSystem system)
{
    const Units u{system};
    QJsonObject object;
    object[QStringLiteral("units")] = unitsJson(system);
    object[QStringLiteral("unit_system")] = QString::fromLatin1(unitSystemName(system));
    QJsonObject p;
    p[QStringLiteral("mu")] = jnum(toDisplay(system, Quantity::GravitationalParameter, problem.gravitationalParameter));
    p[QStringLiteral("parking_radius")] = jnum(toDisplay(system, Quantity::Distance, problem.parkingRadius));
    p[QStringLiteral("fw")] = jnum(problem.thrustToWeight);
    p[QStringLiteral("isp_s")] = jnum(problem.specificImpulse);
    p[QStringLiteral("exhaust_velocity")] = jnum(toDisplay(system, Quantity::Speed, problem.exhaustVelocity()));
    p[QStringLiteral("circular_speed")] = jnum(toDisplay(system, Quantity::Speed, problem.circularSpeed()));
    p[QStringLiteral("escape_speed")] = jnum(toDisplay(system, Quantity::Speed, problem.escapeSpeed()));
    object[QStringLiteral("problem")] = p;
    QJsonObject target;
    target[QStringLiteral("c3")] = jnum(u.display(Kind::C3, request.target.c3));
    target[QStringLiteral("rla_deg")] = jnum(raDeg(request.target.rightAscension));
    target[QStringLiteral("dla_deg")] = jnum(request.target.declination * kDegree);
    object[QStringLiteral("target")] = target;
    object[QStringLiteral("vinf")] = jnum(toDisplay(system, Quantity::Speed, std::sqrt(request.target.c3)));
    object[QStringLiteral("inclination_deg")] = jnum(request.inclination * kDegree);
    object[QStringLiteral("n_burns")] = request.burns;
    object[QStringLiteral("schedule")] = QString::fromLatin1(departureScheduleName(aim.scheduleKind));
    // The design engine's burns carry their own pitch programmes: no steering law.
    object[QStringLiteral("steering")] = aim.scheduleKind == DepartureSchedule::Design
                                             ? QStringLiteral("pitch programme")
                                             : QString::fromLatin1(steeringLawName(request.steering));
    QJsonObject j2;
    j2[QStringLiteral("value")] = jnum(request.j2);
    j2[QStringLiteral("reference_radius")] =
        request.j2 == 0.0 ? QJsonValue(QJsonValue::Null) : jnum(toDisplay(system, Quantity::Distance, request.j2ReferenceRadius));
    j2[QStringLiteral("source")] = request.j2Source;
    object[QStringLiteral("j2")] = j2;
    object[QStringLiteral("status")] = QString::fromLatin1(statusName(aim.status));
    if (!aim.reason.empty())
        object[QStringLiteral("reason")] = format::reasonText(aim.reason, system);
    object[QStringLiteral("least_inclination_deg")] = jnum(aim.leastInclination * kDegree);
    object[QStringLiteral("schedule_status")] =
        aim.planned() ? QJsonValue(QString::fromLatin1(statusName(aim.scheduleStatus))) : QJsonValue(QJsonValue::Null);
    object[QStringLiteral("in_plane_sweep_deg")] = aim.planned() ? jnum(aim.inPlaneSweep * kDegree) : QJsonValue(QJsonValue::Null);
    QJsonArray solutions;
    for (const AimedDeparture& s : aim.solutions) {
        QJsonObject o;
        o[QStringLiteral("branch")] = QString::fromLatin1(departureBranchName(s.branch));
        o[QStringLiteral("status")] = QString::fromLatin1(statusName(s.status));
        o[QStringLiteral("reason")] = format::reasonText(s.reason, system);
        std::map<QString, QJsonObject> groups;
        for (const auto& c : solutionColumns()) {
            const QJsonValue v = jnum(u.display(c.kind, c.value(s)));
            if (c.group.isEmpty())
                o[c.key] = v;
            else
                groups[c.group][c.key] = v;
        }
        for (const auto& [name, group] : groups)
            o[name] = group;
        QJsonArray burns;
        for (const DepartureBurn& b : s.flight.burns) {
            QJsonObject bo;
            bo[QStringLiteral("k")] = b.index;
            for (const auto& c : burnColumns())
                bo[c.key] = jnum(u.display(c.kind, c.value(b)));
            burns.append(bo);
        }
        o[QStringLiteral("burns")] = burns;
        if (request.windowsAsked) {
            QJsonArray windows;
            for (const DepartureWindow& w : request.windows) {
                if (w.branch != s.branch)
                    continue;
                QJsonObject wo;
                wo[QStringLiteral("branch")] = QString::fromLatin1(departureBranchName(w.branch));
                for (const auto& c : windowColumns())
                    wo[c.key] = jnum(u.display(c.kind, c.value(w)));
                windows.append(wo);
            }
            o[QStringLiteral("windows")] = windows;
        }
        solutions.append(o);
    }
    object[QStringLiteral("solutions")] = solutions;
    return object;
}

QByteArray departureCsvText(const EscapeProblem& problem, const DepartureRequest& request, const DepartureAim& aim, UnitSystem system)
{
    const Units u{system};
    QByteArray text;
    text += QStringLiteral("# perigee depart, units %1: C3 %2, angles deg, speeds %3\n")
                .arg(QString::fromLatin1(unitSystemName(system)), QString::fromLatin1(unitName(system, Quantity::C3)),
                     QString::fromLatin1(unitName(system, Quantity::Speed)))
                .toUtf8();
    text += QStringLiteral("# mu=%1,parking_radius=%2,fw=%3,isp_s=%4\n")
                .arg(cnum(toDisplay(system, Quantity::GravitationalParameter, problem.gravitationalParameter)),
                     cnum(toDisplay(system, Quantity::Distance, problem.parkingRadius)), cnum(problem.thrustToWeight),
                     cnum(problem.specificImpulse))
                .toUtf8();
    text += QStringLiteral("# target_c3=%1,target_rla_deg=%2,target_dla_deg=%3,inclination_deg=%4,n_burns=%5,schedule=%6,steering=%7,"
                           "j2=%8,j2_reference_radius=%9\n")
                .arg(cnum(u.display(Kind::C3, request.target.c3)), cnum(raDeg(request.target.rightAscension)),
                     cnum(request.target.declination * kDegree), cnum(request.inclination * kDegree),
                     QString::number(request.burns), QString::fromLatin1(departureScheduleName(aim.scheduleKind)),
                     aim.scheduleKind == DepartureSchedule::Design ? QStringLiteral("pitch programme")
                                                                   : QString::fromLatin1(steeringLawName(request.steering)),
                     cnum(request.j2), request.j2 == 0.0 ? QString() : cnum(toDisplay(system, Quantity::Distance, request.j2ReferenceRadius)))
                .toUtf8();
    QString statusLine = QStringLiteral("# status=%1,least_inclination_deg=%2").arg(QString::fromLatin1(statusName(aim.status)),
                                                                                   cnum(aim.leastInclination * kDegree));
    if (!aim.reason.empty())
        statusLine += QStringLiteral(",reason=") + format::reasonText(aim.reason, system);
    text += (statusLine + QLatin1Char('\n')).toUtf8();
    for (const AimedDeparture& s : aim.solutions) {
        QStringList pairs{QStringLiteral("branch=") + QString::fromLatin1(departureBranchName(s.branch)),
                          QStringLiteral("status=") + QString::fromLatin1(statusName(s.status))};
        for (const auto& c : solutionColumns())
            pairs << u.csvName(c) + QLatin1Char('=') + cnum(u.display(c.kind, c.value(s)));
        if (!s.reason.empty())
            pairs << QStringLiteral("reason=") + format::reasonText(s.reason, system);
        text += (QStringLiteral("# ") + pairs.join(QLatin1Char(',')) + QLatin1Char('\n')).toUtf8();
    }
    if (request.windowsAsked) {
        text += QStringLiteral("# windows: raan_at_epoch_deg=%1,arg_latitude_at_epoch_deg=%2,window_h=%3,count=%4\n")
                    .arg(cnum(raDeg(request.epoch.raan)), cnum(raDeg(request.epoch.argumentOfLatitude)),
                         cnum(request.windowLength / constants::hour), QString::number(request.windows.size()))
                    .toUtf8();
        for (const DepartureWindow& w : request.windows) {
            QStringList pairs{QStringLiteral("branch=") + QString::fromLatin1(departureBranchName(w.branch))};
            for (const auto& c : windowColumns())
                pairs << u.csvName(c) + QLatin1Char('=') + cnum(u.display(c.kind, c.value(w)));
            text += (QStringLiteral("# window: ") + pairs.join(QLatin1Char(',')) + QLatin1Char('\n')).toUtf8();
        }
    }
    QStringList header{QStringLiteral("branch"), QStringLiteral("k")};
    for (const auto& c : burnColumns())
        header << u.csvName(c);
    text += csvLine(header);
    for (const AimedDeparture& s : aim.solutions)
        for (const DepartureBurn& b : s.flight.burns) {
            QStringList row{QString::fromLatin1(departureBranchName(s.branch)), QString::number(b.index)};
            for (const auto& c : burnColumns())
                row << cnum(u.display(c.kind, c.value(b)));
            text += csvLine(row);
        }
    return text;
}

QString departureTable(const EscapeProblem& problem, const DepartureRequest& request, const DepartureAim& aim, UnitSystem system)
{
    const Units u{system};
    QString text;
    text += QStringLiteral("Departure: %1 burns to C3 = %2 %3 (V_inf = %4 %5), RLA = %6 deg, DLA = %7 deg, from i = %8 deg\n")
                .arg(request.burns)
                .arg(fixed(u.display(Kind::C3, request.target.c3), 4), QString::fromLatin1(unitName(system, Quantity::C3)),
                     fixed(toDisplay(system, Quantity::Speed, std::sqrt(request.target.c3)), 1),
                     QString::fromLatin1(unitName(system, Quantity::Speed)), fixed(raDeg(request.target.rightAscension), 4),
                     fixed(request.target.declination * kDegree, 4), fixed(request.inclination * kDegree, 4));
    text += QStringLiteral("  mu = %1 %2, R = %3 %4, F/W = %5, Isp = %6 s, %7, %8\n")
                .arg(QString::number(toDisplay(system, Quantity::GravitationalParameter, problem.gravitationalParameter), 'g', 6),
                     QString::fromLatin1(unitName(system, Quantity::GravitationalParameter)),
                     fixed(toDisplay(system, Quantity::Distance, problem.parkingRadius), 1),
                     QString::fromLatin1(unitName(system, Quantity::Distance)), QString::number(problem.thrustToWeight, 'g', 6),
                     QString::number(problem.specificImpulse, 'g', 6),
                     aim.scheduleKind == DepartureSchedule::Design
                         ? QStringLiteral("the design engine's burns (their pitch programmes)")
                         : QStringLiteral("Singleton's schedule, %1 steering").arg(QString::fromLatin1(steeringLawName(request.steering))),
                     j2Text(request, u));
    text += QStringLiteral("  status %1").arg(QString::fromLatin1(statusName(aim.status)));
    if (!aim.reason.empty())
        text += QStringLiteral(": ") + format::reasonText(aim.reason, system);
    text += QLatin1Char('\n');
    if (aim.solutions.empty())
        return text;
    text += QStringLiteral("  frame: the body's equatorial inertial frame; point-mass in-plane sweep from ignition to asymptote %1 deg\n\n")
                .arg(fixed(aim.inPlaneSweep * kDegree, 4));
    QStringList headers{QStringLiteral("branch"), QStringLiteral("status")};
    for (const auto& c : solutionColumns())
        headers << headerWithUnit(c.header, u.unit(c.kind));
    std::vector<QStringList> rows;
    for (const AimedDeparture& s : aim.solutions) {
        QStringList row{QString::fromLatin1(departureBranchName(s.branch)), QString::fromLatin1(statusName(s.status))};
        for (const auto& c : solutionColumns())
            row << fixed(u.display(c.kind, c.value(s)), c.decimals);
        rows.push_back(row);
    }
    text += renderTable(headers, rows);
    for (const AimedDeparture& s : aim.solutions) {
        if (!s.reason.empty())
            text += QStringLiteral("  %1: %2\n").arg(QString::fromLatin1(departureBranchName(s.branch)), format::reasonText(s.reason, system));
        if (s.flight.burns.empty())
            continue;
        text += QStringLiteral("\n%1 branch, after each burn:\n").arg(QString::fromLatin1(departureBranchName(s.branch)));
        QStringList bh{QStringLiteral("k")};
        for (const auto& c : burnColumns())
            bh << headerWithUnit(c.header, u.unit(c.kind));
        std::vector<QStringList> br;
        for (const DepartureBurn& b : s.flight.burns) {
            QStringList row{QString::number(b.index)};
            for (const auto& c : burnColumns())
                row << fixed(u.display(c.kind, c.value(b)), c.decimals);
            br.push_back(row);
        }
        text += renderTable(bh, br);
    }
    if (request.windowsAsked) {
        text += QStringLiteral("\nDeparture windows within %1 h of the epoch (RAAN %2 deg, u %3 deg): %4\n")
                    .arg(fixed(request.windowLength / constants::hour, 2), fixed(raDeg(request.epoch.raan), 4),
                         fixed(raDeg(request.epoch.argumentOfLatitude), 4))
                    .arg(request.windows.size());
        if (!request.windows.empty()) {
            QStringList wh{QStringLiteral("branch")};
            for (const auto& c : windowColumns())
                wh << headerWithUnit(c.header, u.unit(c.kind));
            std::vector<QStringList> wr;
            for (const DepartureWindow& w : request.windows) {
                QStringList row{QString::fromLatin1(departureBranchName(w.branch))};
                for (const auto& c : windowColumns())
                    row << fixed(u.display(c.kind, c.value(w)), c.decimals);
                wr.push_back(row);
            }
            text += renderTable(wh, wr);
        }
    }
    return text;
}

} // namespace perigee::io
