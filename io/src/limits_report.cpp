#include "perigee/io/report.h"

#include "report_common.h"

#include <QJsonArray>

#include <cmath>

namespace perigee::io {

namespace {

using report::Display;
using format::fixed;
using format::sig;
using format::yesNo;

struct LimitsRow {
    const EscapeProblem* problem;
    const ApproximateLimits* approximate;
};

std::optional<double> optional(const std::optional<int>& v) { return v ? std::optional(static_cast<double>(*v)) : std::nullopt; }

const columns::Columns<LimitsRow>& limitsColumns()
{
    using Q = Quantity;
    using R = LimitsRow;
    static const columns::Columns<R> cs = {
        {QStringLiteral("total_impulse"), QStringLiteral("dV_I"), Q::Speed, 1, [](const R& r) { return std::optional(r.approximate->totalImpulse); }},
        {QStringLiteral("circular_speed"), QStringLiteral("V0"), Q::Speed, 1, [](const R& r) { return std::optional(r.problem->circularSpeed()); }},
        {QStringLiteral("escape_speed"), QStringLiteral("VE"), Q::Speed, 1, [](const R& r) { return std::optional(r.problem->escapeSpeed()); }},
        {QStringLiteral("exhaust_velocity"), QStringLiteral("c"), Q::Speed, 1, [](const R& r) { return std::optional(r.problem->exhaustVelocity()); }},
        {QStringLiteral("circular_period_s"), QStringLiteral("circular period (s)"), std::nullopt, 1,
         [](const R& r) { return std::optional(r.problem->circularPeriod()); }},
        {QStringLiteral("tb_max_s"), QStringLiteral("Tb_max (s)"), std::nullopt, 1, [](const R& r) { return std::optional(r.approximate->maxBurnTime); }},
        {QStringLiteral("dv_imax"), QStringLiteral("dV_Imax"), Q::Speed, 1, [](const R& r) { return std::optional(r.approximate->maxImpulsePerBurn); }},
        {QStringLiteral("vinf_max_approx"), QStringLiteral("V_inf,max"), Q::Speed, 1, [](const R& r) { return std::optional(r.approximate->maxVinf); }},
        {QStringLiteral("c3_max_approx"), QStringLiteral("C3 max"), Q::C3, 4, [](const R& r) { return std::optional(r.approximate->maxC3); }},
        {QStringLiteral("approx_min_burns"), QStringLiteral("N min"), std::nullopt, 0, [](const R& r) { return optional(r.approximate->minBurns); }},
        {QStringLiteral("approx_max_burns"), QStringLiteral("N max"), std::nullopt, 0, [](const R& r) { return optional(r.approximate->maxBurns); }},
        {QStringLiteral("approx_feasible"), QStringLiteral("feasible"), std::nullopt, 0,
         [](const R& r) { return std::optional<double>(r.approximate->feasible); }, true},
    };
    return cs;
}

struct FamilyRow {
    const FamilyRange* family;
    const Target* target;
};

// The ranges of the escaping part (none when the family does not escape) and the C3 reach,
// bound targets included.
const columns::Columns<FamilyRow>& familyColumns()
{
    using Q = Quantity;
    using R = FamilyRow;
    auto escaping = [](const R& r, double v) { return r.family->exists ? std::optional(v) : std::nullopt; };
    auto reach = [](const R& r, double v) { return r.family->exists || r.family->reachesBound ? std::optional(v) : std::nullopt; };
    auto reaches = [](const R& r) { return std::optional<double>(reachesTarget(*r.family, *r.target)); };
    static const columns::Columns<R> cs = {
        {QStringLiteral("n"), QStringLiteral("N"), std::nullopt, 0, [](const R& r) { return std::optional<double>(r.family->burns); }},
        {QStringLiteral("exists"), QStringLiteral("escapes"), std::nullopt, 0, [](const R& r) { return std::optional<double>(r.family->exists); }, true},
        {QStringLiteral("dv1_min"), QStringLiteral("dV1 min"), Q::Speed, 1, [=](const R& r) { return escaping(r, r.family->firstImpulseMin); }},
        {QStringLiteral("dv1_max"), QStringLiteral("dV1 max"), Q::Speed, 1, [=](const R& r) { return escaping(r, r.family->firstImpulseMax); }},
        {QStringLiteral("vinf_min"), QStringLiteral("V_inf min"), Q::Speed, 1, [=](const R& r) { return escaping(r, r.family->minVinf); }},
        {QStringLiteral("vinf_max"), QStringLiteral("V_inf max"), Q::Speed, 1, [=](const R& r) { return escaping(r, r.family->maxVinf); }},
        {QStringLiteral("short_burn_vinf_min"), QStringLiteral("short-burn V_inf min"), Q::Speed, 1, [](const R& r) { return r.family->minVinfShortBurn; }},
        {QStringLiteral("short_burn_vinf_max"), QStringLiteral("short-burn V_inf max"), Q::Speed, 1, [](const R& r) { return r.family->maxVinfShortBurn; }},
        // deprecated: reaches_target
        {QStringLiteral("reaches_vinf"), QStringLiteral("reaches"), std::nullopt, 0, reaches, true},
        {QStringLiteral("short_burn_ok"), QStringLiteral("short"), std::nullopt, 0,
         [](const R& r) { return std::optional<double>(shortBurnAt(*r.family, *r.target)); }, true},
        {QStringLiteral("c3_min"), QStringLiteral("C3 min"), Q::C3, 4, [=](const R& r) { return reach(r, r.family->minC3); }},
        {QStringLiteral("c3_max"), QStringLiteral("C3 max"), Q::C3, 4, [=](const R& r) { return reach(r, r.family->maxC3); }},
        {QStringLiteral("short_burn_c3_min"), QStringLiteral("short-burn C3 min"), Q::C3, 4, [](const R& r) { return r.family->minC3ShortBurn; }},
        {QStringLiteral("short_burn_c3_max"), QStringLiteral("short-burn C3 max"), Q::C3, 4, [](const R& r) { return r.family->maxC3ShortBurn; }},
        {QStringLiteral("reaches_target"), QStringLiteral("reaches"), std::nullopt, 0, reaches, true},
    };
    return cs;
}

std::vector<FamilyRow> familyRows(const LimitsReport& report)
{
    std::vector<FamilyRow> rows;
    for (const auto& family : report.families)
        rows.push_back({&family, &report.target});
    return rows;
}

// A column by key, for the aligned table's cells.
const columns::Column<FamilyRow>& familyColumn(const char* key)
{
    for (const auto& c : familyColumns())
        if (c.key == QLatin1String(key))
            return c;
    return familyColumns().front();
}

} // namespace

QString report::limitsJsonKeys()
{
    return columns::keyList(targetJsonKeys() + columns::keys(limitsColumns())
                            << columns::arrayKey(QStringLiteral("families"), columns::keys(familyColumns())));
}

QJsonObject limitsJson(const EscapeProblem& problem, const LimitsReport& report, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = report::withUnits(units);
    object[QStringLiteral("problem")] = problemJson(problem, units);
    report::addTargetJson(object, problem, report.target.c3(), d);
    columns::addJson(object, units, limitsColumns(), LimitsRow{&problem, &report.approximate});
    QJsonArray families;
    for (const auto& row : familyRows(report))
        families.append(columns::json(units, familyColumns(), row));
    object[QStringLiteral("families")] = families;
    return object;
}

QByteArray limitsCsvText(const EscapeProblem& problem, const LimitsReport& report, UnitSystem units)
{
    const Display d{units};
    QByteArray text;
    text += QStringLiteral("# perigee limits, units %1: speeds %2\n").arg(QString::fromLatin1(unitSystemName(units)), d.speedUnit()).toUtf8();
    text += problemCsvComment(problem, units);
    const QStringList pairs = columns::csvPairs(units, limitsColumns(), LimitsRow{&problem, &report.approximate},
                                                {QStringLiteral("total_impulse"), QStringLiteral("tb_max_s"), QStringLiteral("dv_imax"),
                                                 QStringLiteral("vinf_max_approx"), QStringLiteral("approx_min_burns"),
                                                 QStringLiteral("approx_max_burns"), QStringLiteral("approx_feasible"),
                                                 QStringLiteral("c3_max_approx")});
    text += (QStringLiteral("# ") + report::targetCsv(report.target.c3(), d) + QLatin1Char(',') + pairs.join(QLatin1Char(',')) +
             QLatin1Char('\n'))
                .toUtf8();
    text += format::csvLine(columns::csvNames(units, familyColumns()));
    for (const auto& row : familyRows(report))
        text += format::csvLine(columns::csvCells(units, familyColumns(), row));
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
    text += QStringLiteral("Limits for %1\n").arg(report::targetHeadline(problem, report.target.c3(), d));
    text += QStringLiteral("  %1\n").arg(problemLine(problem, units));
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
    // The short-burn range is one cell ("min - max", or none); a family that does not escape
    // neither reaches nor is short.
    auto range = [&](const FamilyRow& row, const char* minKey, const char* maxKey) {
        const auto lo = columns::shown(units, familyColumn(minKey), row);
        const auto hi = columns::shown(units, familyColumn(maxKey), row);
        const int decimals = familyColumn(minKey).quantity == Quantity::C3 ? -1 : 1;
        auto cell = [&](double v) { return decimals < 0 ? sig(v, 6) : fixed(v, decimals); };
        return lo && hi ? QStringLiteral("%1 - %2").arg(cell(*lo), cell(*hi)) : QStringLiteral("none");
    };
    auto cells = [&](const FamilyRow& row, std::initializer_list<const char*> keys) {
        QStringList out;
        for (const char* key : keys)
            out << columns::tableCell(units, familyColumn(key), row);
        return out;
    };
    text += QStringLiteral("\nTime-open families (lambda = 0):\n");
    format::TextTable table({QStringLiteral("N"), QStringLiteral("dV1 min (%1)").arg(d.speedUnit()),
                             QStringLiteral("dV1 max (%1)").arg(d.speedUnit()), QStringLiteral("V_inf min (%1)").arg(d.speedUnit()),
                             QStringLiteral("V_inf max (%1)").arg(d.speedUnit()),
                             QStringLiteral("short-burn V_inf (%1)").arg(d.speedUnit()), QStringLiteral("reaches"),
                             QStringLiteral("short")});
    for (const auto& row : familyRows(report)) {
        const bool escapes = row.family->exists;
        table.addRow(cells(row, {"n", "dv1_min", "dv1_max", "vinf_min", "vinf_max"})
                     << (escapes ? range(row, "short_burn_vinf_min", "short_burn_vinf_max") : QStringLiteral("none"))
                     << (escapes ? cells(row, {"reaches_target", "short_burn_ok"}) : QStringList{yesNo(false), yesNo(false)}));
    }
    text += table.render();
    if (report.target.isBound()) {
        text += QStringLiteral("\nBound targets (C3 < 0), lambda = 0:\n");
        format::TextTable bound({QStringLiteral("N"), QStringLiteral("C3 min (%1)").arg(d.c3Unit()),
                                 QStringLiteral("C3 max (%1)").arg(d.c3Unit()), QStringLiteral("short-burn C3 (%1)").arg(d.c3Unit()),
                                 QStringLiteral("reaches"), QStringLiteral("short")});
        auto c3 = [&](const FamilyRow& row, const char* key) {
            const auto v = columns::shown(units, familyColumn(key), row);
            return v ? sig(*v, 6) : QStringLiteral("-");
        };
        for (const auto& row : familyRows(report))
            bound.addRow(QStringList{QString::number(row.family->burns), c3(row, "c3_min"), c3(row, "c3_max"),
                                     range(row, "short_burn_c3_min", "short_burn_c3_max")}
                         << cells(row, {"reaches_target", "short_burn_ok"}));
        text += bound.render();
    }
    return text;
}

} // namespace perigee::io
