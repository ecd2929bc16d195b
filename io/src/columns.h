#pragma once
// Internal to perigee::io: a report described once as a list of columns (key, table header,
// the quantity that decides the unit, decimals, SI getter), from which its JSON, CSV, aligned
// table, clipboard TSV, the GUI's table model and the --help key list are all rendered, so that
// they cannot disagree.

#include "perigee/base/units.h"

#include "format.h"

#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace perigee::io::columns {

// One column of a report: its JSON key, its table header, the quantity that decides its unit
// (none: the key names it, as in burn_time_s), the table's decimals and the SI getter (none: null).
// A flag column's getter gives 1 or 0: JSON and CSV write true/false, tables yes/no. A summed
// column has a total (the GUI's totals row). `tip` says what the column is (tooltips). A column
// in a group sits in the JSON object of that name, and its CSV name starts group_.
template <typename Row>
struct Column {
    QString key;
    QString header;
    std::optional<Quantity> quantity;
    int decimals = 3;
    std::function<std::optional<double>(const Row&)> get;
    bool flag = false;
    bool summed = false;
    QString tip = {};
    QString group = {};
};

template <typename Row>
Column<Row> inGroup(const QString& group, Column<Row> column)
{
    column.group = group;
    return column;
}

template <typename Row>
using Columns = std::vector<Column<Row>>;

// A getter's value that is always there.
inline std::optional<double> some(double value) { return value; }

inline QJsonValue jnum(std::optional<double> value) { return value ? format::jnum(*value) : QJsonValue(QJsonValue::Null); }
inline QString cnum(std::optional<double> value) { return value ? format::cnum(*value) : QString(); }
inline QString fixed(std::optional<double> value, int decimals) { return value ? format::fixed(*value, decimals) : QStringLiteral("-"); }

inline double toUnits(UnitSystem units, const std::optional<Quantity>& q, double si) { return q ? toDisplay(units, *q, si) : si; }

// The column's value in the system's units; none where the getter has none.
template <typename Row>
std::optional<double> shown(UnitSystem units, const Column<Row>& c, const Row& row)
{
    const std::optional<double> si = c.get(row);
    if (!si)
        return std::nullopt;
    return toUnits(units, c.quantity, *si);
}

// CSV header: the key, with the unit appended where the system decides it ("gravity_loss_ft_s").
template <typename Row>
QString csvName(UnitSystem units, const Column<Row>& c)
{
    const QString key = c.group.isEmpty() ? c.key : c.group + QLatin1Char('_') + c.key;
    return c.quantity ? key + QLatin1Char('_') + format::columnUnit(QString::fromLatin1(unitName(units, *c.quantity))) : key;
}

template <typename Row>
QString tableHeader(UnitSystem units, const Column<Row>& c)
{
    return c.quantity ? c.header + QStringLiteral(" (%1)").arg(QString::fromLatin1(unitName(units, *c.quantity))) : c.header;
}

template <typename Row>
QString tableCell(UnitSystem units, const Column<Row>& c, const Row& row)
{
    const std::optional<double> value = shown(units, c, row);
    if (c.flag)
        return value ? format::yesNo(*value != 0.0) : QStringLiteral("-");
    return fixed(value, c.decimals);
}

template <typename Row>
QJsonValue jsonValue(UnitSystem units, const Column<Row>& c, const Row& row)
{
    const std::optional<double> value = shown(units, c, row);
    if (c.flag)
        return value ? QJsonValue(*value != 0.0) : QJsonValue(QJsonValue::Null);
    return jnum(value);
}

template <typename Row>
QString csvCell(UnitSystem units, const Column<Row>& c, const Row& row)
{
    const std::optional<double> value = shown(units, c, row);
    if (c.flag)
        return value ? format::cbool(*value != 0.0) : QString();
    return cnum(value);
}

// ---- whole rows ----------------------------------------------------------------------------

template <typename Row>
void addJson(QJsonObject& object, UnitSystem units, const Columns<Row>& cs, const Row& row)
{
    for (const auto& c : cs) {
        if (c.group.isEmpty()) {
            object[c.key] = jsonValue(units, c, row);
            continue;
        }
        QJsonObject group = object[c.group].toObject();
        group[c.key] = jsonValue(units, c, row);
        object[c.group] = group;
    }
}

template <typename Row>
QJsonObject json(UnitSystem units, const Columns<Row>& cs, const Row& row)
{
    QJsonObject object;
    addJson(object, units, cs, row);
    return object;
}

// One text per column.
template <typename Row, typename Text>
QStringList each(const Columns<Row>& cs, Text text)
{
    QStringList out;
    for (const auto& c : cs)
        out << text(c);
    return out;
}

template <typename Row>
QStringList csvNames(UnitSystem units, const Columns<Row>& cs)
{
    return each(cs, [&](const Column<Row>& c) { return csvName(units, c); });
}

template <typename Row>
QStringList csvCells(UnitSystem units, const Columns<Row>& cs, const Row& row)
{
    return each(cs, [&](const Column<Row>& c) { return csvCell(units, c, row); });
}

template <typename Row>
QStringList tableHeaders(UnitSystem units, const Columns<Row>& cs)
{
    return each(cs, [&](const Column<Row>& c) { return tableHeader(units, c); });
}

template <typename Row>
QStringList tableCells(UnitSystem units, const Columns<Row>& cs, const Row& row)
{
    return each(cs, [&](const Column<Row>& c) { return tableCell(units, c, row); });
}

// Every column's "csv_name=value", for a CSV comment line.
template <typename Row>
QStringList csvPairs(UnitSystem units, const Columns<Row>& cs, const Row& row)
{
    return each(cs, [&](const Column<Row>& c) { return csvName(units, c) + QLatin1Char('=') + csvCell(units, c, row); });
}

// "key=value" pairs of the named columns, in the order named, for a CSV comment line.
template <typename Row>
QStringList csvPairs(UnitSystem units, const Columns<Row>& cs, const Row& row, const QStringList& keys)
{
    QStringList pairs;
    for (const auto& key : keys)
        for (const auto& c : cs)
            if (c.key == key && c.group.isEmpty())
                pairs << c.key + QLatin1Char('=') + csvCell(units, c, row);
    return pairs;
}


// The columns of an inner row seen from an outer one (a burn's coast from the burn's row):
// `inner` gives the inner row (none: every cell empty), `prefix` goes before each key.
template <typename Outer, typename Inner>
Columns<Outer> lifted(const Columns<Inner>& cs, const QString& prefix, std::function<const Inner*(const Outer&)> inner)
{
    Columns<Outer> out;
    for (const auto& c : cs) {
        Column<Outer> o{prefix + c.key, c.header, c.quantity, c.decimals,
                        [get = c.get, inner](const Outer& row) -> std::optional<double> {
                            const Inner* in = inner(row);
                            return in ? get(*in) : std::nullopt;
                        },
                        c.flag, c.summed, c.tip, c.group};
        out.push_back(std::move(o));
    }
    return out;
}

// ---- the --help key list (report.h's grammar: "a, b{c, d}, e[f, g]") ------------------------

inline QString keyList(const QStringList& keys) { return keys.join(QStringLiteral(", ")); }
inline QString objectKey(const QString& name, const QStringList& keys) { return name + QLatin1Char('{') + keyList(keys) + QLatin1Char('}'); }

// The columns' keys in order, then each group's as group{...}, groups in name order.
template <typename Row>
QStringList keys(const Columns<Row>& cs)
{
    QStringList names;
    std::map<QString, QStringList> groups;
    for (const auto& c : cs)
        (c.group.isEmpty() ? names : groups[c.group]) << c.key;
    for (const auto& [group, inner] : groups)
        names << objectKey(group, inner);
    return names;
}
inline QString arrayKey(const QString& name, const QStringList& keys) { return name + QLatin1Char('[') + keyList(keys) + QLatin1Char(']'); }

} // namespace perigee::io::columns
