#include "perigee/io/families_report.h"

#include "perigee/base/constants.h"
#include "perigee/io/report.h"

#include "columns.h"
#include "format.h"
#include "report_common.h"

#include <QJsonArray>
#include <QStringList>

#include <optional>
#include <vector>

namespace perigee::io {

namespace {

using columns::Column;
using columns::cnum;
using columns::csvName;
using columns::jnum;
using columns::shown;
using columns::tableCell;
using columns::tableHeader;
using format::csvLine;

// One plotted point of any families figure: a scan point (Figures 4.1/4.2, vinf and dv1 its
// own) or one N of a V_inf series (Figures 3.1-3.2 approximate, 4.3-4.4 optimal).
struct FamilyRow {
    QString figure; // "scan", "optimal" or "approximate"
    int burns = 0;
    std::optional<double> vinf;
    std::optional<double> firstImpulse; // scan only
    double transferTime = 0.0;
    double gravityLoss = 0.0;
    bool shortBurnOk = false;
    std::optional<Status> status; // series only
};

const std::vector<Column<FamilyRow>>& rowColumns()
{
    using Q = Quantity;
    using R = FamilyRow;
    static const std::vector<Column<R>> columns = {
        {QStringLiteral("vinf"), QStringLiteral("V_inf"), Q::Speed, 1, [](const R& r) { return r.vinf; }},
        {QStringLiteral("dv1"), QStringLiteral("dV1"), Q::Speed, 2, [](const R& r) { return r.firstImpulse; }},
        {QStringLiteral("transfer_time_h"), QStringLiteral("T_s (h)"), std::nullopt, 3,
         [](const R& r) { return std::optional(r.transferTime / constants::hour); }},
        {QStringLiteral("gravity_loss"), QStringLiteral("loss"), Q::Speed, 3, [](const R& r) { return std::optional(r.gravityLoss); }},
    };
    return columns;
}

FamilyRow scanRow(int burns, const FamilyScanPoint& p)
{
    return {QStringLiteral("scan"), burns, p.vinf, p.firstImpulse, p.transferTime, p.gravityLoss, p.shortBurnOk, std::nullopt};
}

FamilyRow seriesRow(const QString& figure, double vinf, const BurnCountPoint& p)
{
    return {figure, p.burns, vinf, std::nullopt, p.transferTime, p.gravityLoss, p.shortBurnOk, p.status};
}

// Every row, in the order the CSV lists them: the scan by N, then each series, optimal first.
std::vector<FamilyRow> allRows(const FamiliesData& data)
{
    std::vector<FamilyRow> rows;
    for (const FamilyScanCurve& curve : data.scan)
        for (const FamilyScanPoint& p : curve.points)
            rows.push_back(scanRow(curve.burns, p));
    for (const BurnCountSeries& series : data.byBurns) {
        for (const BurnCountPoint& p : series.optimal)
            rows.push_back(seriesRow(QStringLiteral("optimal"), series.vinf, p));
        for (const BurnCountPoint& p : series.approximate)
            rows.push_back(seriesRow(QStringLiteral("approximate"), series.vinf, p));
    }
    return rows;
}

// The JSON object of one point; `skip` names the columns its parent already holds.
QJsonObject pointJson(const FamilyRow& row, UnitSystem units, const QStringList& skip)
{
    QJsonObject object;
    if (row.status) {
        object[QStringLiteral("n")] = row.burns;
        object[QStringLiteral("status")] = QString::fromLatin1(statusName(*row.status));
    }
    for (const auto& c : rowColumns())
        if (!skip.contains(c.key))
            object[c.key] = jnum(shown(units, c, row));
    object[QStringLiteral("short_burn_ok")] = row.shortBurnOk;
    return object;
}

} // namespace

QString report::familiesJsonKeys()
{
    using columns::arrayKey;
    const QString shortBurn = QStringLiteral("short_burn_ok");
    QStringList series{QStringLiteral("n"), QStringLiteral("status")};
    for (const QString& key : columns::keys(rowColumns()))
        if (key != QLatin1String("vinf") && key != QLatin1String("dv1"))
            series << key;
    series << shortBurn;
    return columns::keyList({QStringLiteral("max_burn_time_s"),
                             arrayKey(QStringLiteral("scan"), {QStringLiteral("n"), arrayKey(QStringLiteral("points"), columns::keys(rowColumns()) << shortBurn)}),
                             arrayKey(QStringLiteral("by_burns"), {QStringLiteral("vinf"), arrayKey(QStringLiteral("optimal"), series),
                                                                   arrayKey(QStringLiteral("approximate"), series)})});
}

QJsonObject familiesJson(const EscapeProblem& problem, const FamiliesData& data, UnitSystem units)
{
    QJsonObject object;
    object[QStringLiteral("units")] = unitsJson(units);
    object[QStringLiteral("unit_system")] = QString::fromLatin1(unitSystemName(units));
    object[QStringLiteral("problem")] = problemJson(problem, units);
    object[QStringLiteral("max_burn_time_s")] = format::jnum(data.maxBurnTime);
    QJsonArray scan;
    for (const FamilyScanCurve& curve : data.scan) {
        QJsonArray points;
        for (const FamilyScanPoint& p : curve.points)
            points.append(pointJson(scanRow(curve.burns, p), units, {}));
        scan.append(QJsonObject{{QStringLiteral("n"), curve.burns}, {QStringLiteral("points"), points}});
    }
    object[QStringLiteral("scan")] = scan;
    QJsonArray byBurns;
    const QStringList perSeries{QStringLiteral("vinf"), QStringLiteral("dv1")};
    for (const BurnCountSeries& series : data.byBurns) {
        QJsonObject s;
        s[QStringLiteral("vinf")] = format::jnum(toDisplay(units, Quantity::Speed, series.vinf));
        for (const auto& [key, points] : {std::pair{QStringLiteral("optimal"), &series.optimal},
                                          std::pair{QStringLiteral("approximate"), &series.approximate}}) {
            QJsonArray list;
            for (const BurnCountPoint& p : *points)
                list.append(pointJson(seriesRow(key, series.vinf, p), units, perSeries));
            s[key] = list;
        }
        byBurns.append(s);
    }
    object[QStringLiteral("by_burns")] = byBurns;
    return object;
}

QByteArray familiesCsvText(const EscapeProblem& problem, const FamiliesData& data, UnitSystem units, FamiliesFigures figures)
{
    QByteArray text;
    text += QStringLiteral("# perigee families, units %1: speeds %2, times h; figure scan = Figures 4.1/4.2, optimal = "
                           "4.3/4.4, approximate = 3.1/3.2\n")
                .arg(QString::fromLatin1(unitSystemName(units)), QString::fromLatin1(unitName(units, Quantity::Speed)))
                .toUtf8();
    text += problemCsvComment(problem, units);
    text += QStringLiteral("# max_burn_time_s=%1\n").arg(format::cnum(data.maxBurnTime)).toUtf8();
    QStringList header{QStringLiteral("figure"), QStringLiteral("n")};
    for (const auto& c : rowColumns())
        header << csvName(units, c);
    header << QStringLiteral("short_burn_ok") << QStringLiteral("status");
    text += csvLine(header);
    for (const FamilyRow& row : allRows(data)) {
        const bool scan = !row.status;
        if ((figures == FamiliesFigures::Scan && !scan) || (figures == FamiliesFigures::ByBurns && scan))
            continue;
        QStringList cells{row.figure, QString::number(row.burns)};
        for (const auto& c : rowColumns())
            cells << cnum(shown(units, c, row));
        cells << format::cbool(row.shortBurnOk) << (row.status ? QString::fromLatin1(statusName(*row.status)) : QString());
        text += csvLine(cells);
    }
    return text;
}

QString familiesTable(const EscapeProblem& problem, const FamiliesData& data, UnitSystem units)
{
    const QString speed = QString::fromLatin1(unitName(units, Quantity::Speed));
    QString text = QStringLiteral("Families (Singleton Figures 3.1-4.4)\n  %1, Tb_max = %2 s\n\n")
                       .arg(problemLine(problem, units), format::fixed(data.maxBurnTime, 1));
    text += QStringLiteral("Time-open scan (Figures 4.1, 4.2): each N-burn family's first impulses and the V_inf and T_s they reach\n");
    format::TextTable scan({QStringLiteral("N"), QStringLiteral("points"), QStringLiteral("dV1 from (%1)").arg(speed),
                            QStringLiteral("dV1 to (%1)").arg(speed), QStringLiteral("V_inf to (%1)").arg(speed),
                            QStringLiteral("T_s to (h)")});
    for (const FamilyScanCurve& curve : data.scan) {
        if (curve.points.empty())
            continue;
        const FamilyRow first = scanRow(curve.burns, curve.points.front());
        const FamilyRow last = scanRow(curve.burns, curve.points.back());
        const auto& c = rowColumns();
        scan.addRow({QString::number(curve.burns), QString::number(curve.points.size()), tableCell(units, c[1], first),
                     tableCell(units, c[1], last), tableCell(units, c[0], last), tableCell(units, c[2], last)});
    }
    text += scan.render() + QLatin1Char('\n');
    const std::vector<Column<FamilyRow>> perN(rowColumns().begin() + 2, rowColumns().end());
    for (const BurnCountSeries& series : data.byBurns) {
        text += QStringLiteral("V_inf = %1 %2: optimal time-open (Figures 4.3, 4.4) and approximate (Figures 3.1, 3.2)\n")
                    .arg(format::fixed(toDisplay(units, Quantity::Speed, series.vinf), 0), speed);
        QStringList head{QStringLiteral("solution"), QStringLiteral("N")};
        for (const auto& c : perN)
            head << tableHeader(units, c);
        head << QStringLiteral("short-burn ok") << QStringLiteral("status");
        format::TextTable table(head);
        table.setLeftAligned(0);
        for (const FamilyRow& row : allRows(FamiliesData{{}, {series}, data.maxBurnTime, false})) {
            QStringList cells{row.figure, QString::number(row.burns)};
            for (const auto& c : perN)
                cells << tableCell(units, c, row);
            cells << format::yesNo(row.shortBurnOk) << QString::fromLatin1(statusName(*row.status));
            table.addRow(cells);
        }
        text += (table.empty() ? QStringLiteral("  (no N reaches it)\n") : table.render()) + QLatin1Char('\n');
    }
    return text;
}

} // namespace perigee::io
