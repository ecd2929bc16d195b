#include "perigee/io/which_n_report.h"

#include "perigee/base/constants.h"

#include "columns.h"
#include "format.h"
#include "report_common.h"
#include "which_n_columns.h"

#include <QJsonArray>

namespace perigee::io {

namespace whichn {

namespace {

using columns::some;
using Q = Quantity;

std::optional<double> hours(const std::optional<double>& seconds)
{
    return seconds ? std::optional(*seconds / constants::hour) : std::nullopt;
}

QString statusOf(const WhichNRow& row)
{
    if (!row.designError.isEmpty())
        return QStringLiteral("error");
    return row.designStatus ? report::statusText(*row.designStatus) : QStringLiteral("pending");
}

WhichNColumn number(columns::Column<Row> column, bool timedOnly = false) { return {std::move(column), {}, timedOnly}; }

WhichNColumn text(const QString& key, const QString& header, const QString& tip, std::function<QString(const Row&, UnitSystem)> get)
{
    columns::Column<Row> column{key, header, std::nullopt, 0, [](const Row&) { return std::optional<double>(); }};
    column.tip = tip;
    return {std::move(column), std::move(get), false};
}

std::vector<WhichNColumn> allColumns()
{
    using R = Row;
    auto tipped = [](columns::Column<R> c, const QString& tip) {
        c.tip = tip;
        return c;
    };
    return {
        number(tipped({QStringLiteral("n"), QStringLiteral("N"), std::nullopt, 0, [](const R& r) { return some(r.row->burns); }},
                      QObject::tr("The number of perigee burns"))),
        number(tipped({QStringLiteral("singleton_loss"), QStringLiteral("Singleton loss"), Q::Speed, 2,
                       [](const R& r) { return r.row->singletonLoss; }},
                      QObject::tr("Robbins' gravity loss (3.1-2) of Singleton's time-open schedule (lambda = 0) for N; empty where "
                                  "no N-burn schedule reaches the target"))),
        number(tipped({QStringLiteral("singleton_transfer_time_h"), QStringLiteral("Singleton T_s (h)"), std::nullopt, 2,
                       [](const R& r) { return hours(r.row->singletonTransferTime); }},
                      QObject::tr("The time-open schedule's transfer time: the N - 1 coast periods (3.2-7)"))),
        number(tipped({QStringLiteral("singleton_apogee_altitude"), QStringLiteral("Singleton apogee"), Q::Distance, 0,
                       [](const R& r) { return r.row->singletonApogeeAltitude; }},
                      QObject::tr("The highest apogee of the time-open schedule's coasts, above the body's surface"))),
        number(tipped({QStringLiteral("short_burn_ok"), QStringLiteral("short burns"), std::nullopt, 0,
                       [](const R& r) { return r.row->singletonShortBurnOk ? std::optional<double>(*r.row->singletonShortBurnOk) : std::nullopt; },
                       true},
                      QObject::tr("Every burn of the time-open schedule under Tb_max = sqrt(R^3/mu) (3.1-11), where Robbins' "
                                  "loss holds"))),
        number(tipped({QStringLiteral("timed_loss"), QStringLiteral("loss at T_s"), Q::Speed, 2, [](const R& r) { return r.row->timedLoss; }},
                      QObject::tr("Singleton's loss for N at the required transfer time (lambda solved), where N meets it with "
                                  "every burn short")),
               true),
        number(tipped({QStringLiteral("best"), QStringLiteral("best"), std::nullopt, 0, [](const R& r) { return some(r.row->best); }, true},
                      QObject::tr("The least-loss N for the required transfer time (what perigee-cli best answers)")),
               true),
        number(tipped({QStringLiteral("design_loss"), QStringLiteral("designed loss"), Q::Speed, 2, [](const R& r) { return r.row->designLoss; }},
                      QObject::tr("The finite-burn design's gravity loss c ln(m0/mf) - Delta-V_I on the integrated trajectory "
                                  "(time-open, the Loss against N tab's)"))),
        number(tipped({QStringLiteral("design_total_time_h"), QStringLiteral("total time (h)"), std::nullopt, 2,
                       [](const R& r) { return hours(r.row->designTotalTime); }},
                      QObject::tr("The design's time from burn 1's ignition to the end of burn N"))),
        number(tipped({QStringLiteral("longest_burn_s"), QStringLiteral("longest burn (s)"), std::nullopt, 1,
                       [](const R& r) { return r.row->longestBurn; }},
                      QObject::tr("The design's longest burn"))),
        number(tipped({QStringLiteral("design_apogee_altitude"), QStringLiteral("highest apogee"), Q::Distance, 0,
                       [](const R& r) { return r.row->designApogeeAltitude; }},
                      QObject::tr("The design's highest apogee between burns, above the body's surface"))),
        text(QStringLiteral("status"), QStringLiteral("status"),
             QObject::tr("The design's status: ok, infeasible, not converged, ...; pending until designed"),
             [](const R& r, UnitSystem) { return statusOf(*r.row); }),
        text(QStringLiteral("binding"), QStringLiteral("binding"),
             QObject::tr("The design's constraints binding at the answer (max_apogee, max_total_time, max_burn_time, "
                         "perigee_floor), joined by +"),
             [](const R& r, UnitSystem) { return r.row->binding.join(QLatin1Char('+')); }),
        text(QStringLiteral("note"), QStringLiteral("note"), QObject::tr("What makes the row's time or apogee not physical"),
             [](const R& r, UnitSystem u) { return whichNNote(*r.table, *r.row, u); }),
    };
}

} // namespace

const std::vector<WhichNColumn>& columnsFor(bool timed)
{
    static const std::vector<WhichNColumn> all = allColumns();
    static const std::vector<WhichNColumn> open = [] {
        std::vector<WhichNColumn> out;
        for (const WhichNColumn& c : all)
            if (!c.timedOnly)
                out.push_back(c);
        return out;
    }();
    return timed ? all : open;
}

QString cell(const WhichNColumn& c, const Row& row, UnitSystem units)
{
    return c.text ? c.text(row, units) : columns::tableCell(units, c.column, row);
}

QString csvCell(const WhichNColumn& c, const Row& row, UnitSystem units)
{
    return c.text ? c.text(row, units) : columns::csvCell(units, c.column, row);
}

QJsonValue jsonValue(const WhichNColumn& c, const Row& row, UnitSystem units)
{
    if (!c.text)
        return columns::jsonValue(units, c.column, row);
    const QString value = c.text(row, units);
    return value.isEmpty() ? QJsonValue(QJsonValue::Null) : QJsonValue(value);
}

} // namespace whichn

QString whichNNote(const WhichNTable& table, const WhichNRow& row, UnitSystem units)
{
    const report::Display d{units};
    auto altitude = [&](const std::optional<double>& a) {
        return a ? QStringLiteral("%1 %2").arg(format::fixed(d.distance(*a), 0), d.distanceUnit()) : QString();
    };
    QStringList notes;
    if (row.flags & SingletonApogeeBeyondSphere)
        notes << QObject::tr("Singleton's apogee is beyond the sphere of influence (%1): T_s is not a two-body time")
                     .arg(altitude(table.sphereAltitude));
    else if (row.flags & SingletonApogeeOverCap)
        notes << QObject::tr("Singleton's apogee is above the design's apogee cap (%1)").arg(altitude(table.apogeeCap));
    if (row.flags & DesignApogeeBeyondSphere)
        notes << QObject::tr("the design's apogee is beyond the sphere of influence (%1)").arg(altitude(table.sphereAltitude));
    else if (row.flags & DesignApogeeOverCap)
        notes << QObject::tr("the design's apogee is above its cap (%1)").arg(altitude(table.apogeeCap));
    return notes.join(QStringLiteral("; "));
}

QByteArray whichNCsvText(const WhichNTable& table, UnitSystem units)
{
    const bool timed = table.requiredTransferTime.has_value();
    const auto& cs = whichn::columnsFor(timed);
    QByteArray out;
    if (timed)
        out += QStringLiteral("# required_transfer_time_h=%1,best_n=%2,best_gravity_loss_%3=%4\n")
                   .arg(format::cnum(*table.requiredTransferTime / constants::hour),
                        table.bestBurns ? QString::number(*table.bestBurns) : QString(),
                        format::columnUnit(QString::fromLatin1(unitName(units, Quantity::Speed))),
                        table.bestBurns ? format::cnum(toDisplay(units, Quantity::Speed, table.bestLoss)) : QString())
                   .toUtf8();
    QStringList header;
    for (const auto& c : cs)
        header << columns::csvName(units, c.column);
    out += format::csvLine(header);
    for (const WhichNRow& r : table.rows) {
        const whichn::Row row{&table, &r};
        QStringList cells;
        for (const auto& c : cs)
            cells << whichn::csvCell(c, row, units);
        out += format::csvLine(cells);
    }
    return out;
}

QJsonValue whichNBestJson(const WhichNTable& table, UnitSystem units)
{
    if (!table.bestBurns)
        return QJsonValue(QJsonValue::Null);
    QJsonObject best;
    best[QStringLiteral("n")] = *table.bestBurns;
    best[QStringLiteral("gravity_loss")] = format::jnum(toDisplay(units, Quantity::Speed, table.bestLoss));
    return best;
}

QJsonObject whichNJson(const WhichNTable& table, UnitSystem units)
{
    QJsonObject object = report::withUnits(units);
    const bool timed = table.requiredTransferTime.has_value();
    object[QStringLiteral("required_transfer_time_h")] = timed ? format::jnum(*table.requiredTransferTime / constants::hour) : QJsonValue();
    object[QStringLiteral("best")] = whichNBestJson(table, units);
    QJsonArray rows;
    for (const WhichNRow& r : table.rows) {
        const whichn::Row row{&table, &r};
        QJsonObject o;
        for (const auto& c : whichn::columnsFor(timed))
            o[c.column.key] = whichn::jsonValue(c, row, units);
        rows.append(o);
    }
    object[QStringLiteral("rows")] = rows;
    return object;
}

} // namespace perigee::io
