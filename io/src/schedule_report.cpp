#include "perigee/io/report.h"

#include "perigee/base/constants.h"

#include "report_common.h"
#include "schedule_columns.h"

#include <QJsonArray>

namespace perigee::io {

namespace schedule {

using columns::some;

std::vector<BurnRow> burnRows(const Schedule& schedule)
{
    std::vector<BurnRow> rows;
    for (std::size_t i = 0; i < schedule.burns.size(); ++i)
        rows.push_back({&schedule.burns[i], i < schedule.coasts.size() ? &schedule.coasts[i] : nullptr});
    return rows;
}

const columns::Columns<Schedule>& totalColumns()
{
    using Q = Quantity;
    using S = Schedule;
    static const columns::Columns<S> cs = {
        {QStringLiteral("n_burns"), QStringLiteral("N"), std::nullopt, 0, [](const S& s) { return some(s.burnCount()); }},
        {QStringLiteral("lambda"), QStringLiteral("lambda"), Q::Lambda, 1, [](const S& s) { return some(s.lambda); }},
        {QStringLiteral("dv1"), QStringLiteral("dV1"), Q::Speed, 1,
         [](const S& s) { return some(s.burns.empty() ? 0.0 : s.burns.front().impulse); }},
        {QStringLiteral("total_impulse"), QStringLiteral("total impulse"), Q::Speed, 1, [](const S& s) { return some(s.totalImpulse); }},
        {QStringLiteral("gravity_loss"), QStringLiteral("gravity loss"), Q::Speed, 2, [](const S& s) { return some(s.gravityLoss); }},
        {QStringLiteral("transfer_time_h"), QStringLiteral("transfer time (h)"), std::nullopt, 3,
         [](const S& s) { return some(s.transferTime / constants::hour); }},
        {QStringLiteral("short_burn_ok"), QStringLiteral("short"), std::nullopt, 0, [](const S& s) { return some(s.shortBurnOk); }, true},
        {QStringLiteral("escape_constraint_ok"), QStringLiteral("escape constraint"), std::nullopt, 0,
         [](const S& s) { return some(s.escapeConstraintOk); }, true},
        {QStringLiteral("max_burn_time_s"), QStringLiteral("Tb_max (s)"), std::nullopt, 1, [](const S& s) { return some(s.maxBurnTime); }},
        {QStringLiteral("longest_burn_time_s"), QStringLiteral("longest burn (s)"), std::nullopt, 1,
         [](const S& s) { return some(s.longestBurnTime); }},
    };
    return cs;
}

const columns::Columns<Burn>& burnColumns()
{
    using Q = Quantity;
    using B = Burn;
    static const columns::Columns<B> cs = {
        {QStringLiteral("k"), QStringLiteral("k"), std::nullopt, 0, [](const B& b) { return some(b.index); }, false, false,
         QStringLiteral("Burn number k")},
        {QStringLiteral("dv"), QStringLiteral("dV"), Q::Speed, 1, [](const B& b) { return some(b.impulse); }, false, true,
         QStringLiteral("Impulse of burn k, Singleton (3.2-19)")},
        {QStringLiteral("burn_time_s"), QStringLiteral("Tb (s)"), std::nullopt, 1, [](const B& b) { return some(b.burnTime); }, false,
         true, QStringLiteral("Burn duration (3.1-6); red over Tb_max")},
        {QStringLiteral("start_mass_fraction"), QStringLiteral("m/m0"), std::nullopt, 5, [](const B& b) { return some(b.startMassFraction); },
         false, false, QStringLiteral("Mass at ignition over the initial mass (3.1-7)")},
        {QStringLiteral("correction_factor"), QStringLiteral("f"), std::nullopt, 5, [](const B& b) { return some(b.correctionFactor); },
         false, false, QStringLiteral("Correction factor f_k (2.1-3)")},
        {QStringLiteral("radial_displacement"), QStringLiteral("d"), Q::Distance, 3, [](const B& b) { return some(b.radialDisplacement); },
         false, false, QStringLiteral("Radial displacement d_k of the thrust arc (2.1-4)")},
        {QStringLiteral("gravity_loss"), QStringLiteral("loss"), Q::Speed, 3, [](const B& b) { return some(b.gravityLoss); }, false, true,
         QStringLiteral("Gravity loss of burn k, Robbins' approximation (3.1-2)")},
        {QStringLiteral("short_burn_ok"), QStringLiteral("short"), std::nullopt, 0, [](const B& b) { return some(b.shortBurnOk); }, true,
         false, QStringLiteral("Burn k is shorter than Tb_max (3.1-11)")},
    };
    return cs;
}

const columns::Columns<Coast>& coastColumns()
{
    using Q = Quantity;
    using C = Coast;
    static const columns::Columns<C> cs = {
        {QStringLiteral("k"), QStringLiteral("k"), std::nullopt, 0, [](const C& c) { return some(c.index); }},
        {QStringLiteral("sma"), QStringLiteral("coast a"), Q::Distance, 1, [](const C& c) { return some(c.semiMajorAxis); }, false, false,
         QStringLiteral("Semi-major axis of the coast after burn k")},
        {QStringLiteral("period_h"), QStringLiteral("coast T (h)"), std::nullopt, 3, [](const C& c) { return some(c.period / constants::hour); },
         false, true, QStringLiteral("Period of that coast (3.2-7); the total is the transfer time T_s")},
    };
    return cs;
}

const columns::Columns<BurnRow>& burnTableColumns()
{
    static const columns::Columns<BurnRow> cs = [] {
        auto out = columns::lifted<BurnRow, Burn>(burnColumns(), QString(), [](const BurnRow& r) { return r.burn; });
        const columns::Columns<Coast> coast(coastColumns().begin() + 1, coastColumns().end()); // its k is the burn's
        for (auto& c : columns::lifted<BurnRow, Coast>(coast, QStringLiteral("coast_"), [](const BurnRow& r) { return r.coast; }))
            out.push_back(std::move(c));
        return out;
    }();
    return cs;
}

} // namespace schedule

namespace report {

QStringList scheduleJsonKeys()
{
    return targetJsonKeys() + columns::keys(schedule::totalColumns())
           << columns::arrayKey(QStringLiteral("burns"), columns::keys(schedule::burnColumns()))
           << columns::arrayKey(QStringLiteral("coasts"), columns::keys(schedule::coastColumns()));
}

} // namespace report

namespace {

using report::Display;
using format::fixed;

template <typename Row>
QJsonArray jsonRows(UnitSystem units, const columns::Columns<Row>& cs, const std::vector<Row>& rows)
{
    QJsonArray array;
    for (const auto& row : rows)
        array.append(columns::json(units, cs, row));
    return array;
}

} // namespace

QJsonObject scheduleJson(const EscapeProblem& problem, const Schedule& s, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = report::withUnits(units);
    object[QStringLiteral("problem")] = problemJson(problem, units);
    report::addTargetJson(object, problem, s.c3, d);
    columns::addJson(object, units, schedule::totalColumns(), s);
    object[QStringLiteral("burns")] = jsonRows(units, schedule::burnColumns(), s.burns);
    object[QStringLiteral("coasts")] = jsonRows(units, schedule::coastColumns(), s.coasts);
    return object;
}

QByteArray scheduleJsonText(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units)
{
    return jsonText(scheduleJson(problem, schedule, units));
}

namespace report {

QByteArray scheduleCsvComments(const EscapeProblem& problem, const Schedule& s, UnitSystem units)
{
    const Display d{units};
    QByteArray text;
    text += QStringLiteral("# perigee schedule, units %1: mu %2, distances %3, speeds %4, lambda %5, times s or h as named\n")
                .arg(QString::fromLatin1(unitSystemName(units)), d.muUnit(), d.distanceUnit(), d.speedUnit(), d.lambdaUnit())
                .toUtf8();
    text += problemCsvComment(problem, units);
    const QStringList pairs = columns::csvPairs(units, schedule::totalColumns(), s,
                                                {QStringLiteral("n_burns"), QStringLiteral("lambda"), QStringLiteral("dv1"),
                                                 QStringLiteral("total_impulse"), QStringLiteral("gravity_loss"),
                                                 QStringLiteral("transfer_time_h"), QStringLiteral("short_burn_ok"),
                                                 QStringLiteral("max_burn_time_s")});
    text += (QStringLiteral("# ") + targetCsv(s.c3, d) + QLatin1Char(',') + pairs.join(QLatin1Char(',')) + QLatin1Char('\n')).toUtf8();
    return text;
}

QByteArray scheduleCsvBody(const Schedule& s, UnitSystem units)
{
    const auto& cs = schedule::burnTableColumns();
    QByteArray text = format::csvLine(columns::csvNames(units, cs));
    for (const auto& row : schedule::burnRows(s))
        text += format::csvLine(columns::csvCells(units, cs, row));
    return text;
}

QString scheduleBurnTable(const Schedule& s, UnitSystem units)
{
    const auto& cs = schedule::burnTableColumns();
    format::TextTable table(columns::tableHeaders(units, cs));
    for (const auto& row : schedule::burnRows(s))
        table.addRow(columns::tableCells(units, cs, row));
    return table.render();
}

} // namespace report

QByteArray scheduleCsvText(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units)
{
    return report::scheduleCsvComments(problem, schedule, units) + report::scheduleCsvBody(schedule, units);
}

QByteArray scheduleTsvText(const EscapeProblem& problem, const Schedule& s, UnitSystem units)
{
    Q_UNUSED(problem);
    const auto& cs = schedule::burnTableColumns();
    QByteArray text = columns::tableHeaders(units, cs).join(QLatin1Char('\t')).toUtf8() + '\n';
    for (const auto& row : schedule::burnRows(s))
        text += columns::csvCells(units, cs, row).join(QLatin1Char('\t')).toUtf8() + '\n';
    return text;
}

QString scheduleTable(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units)
{
    const Display d{units};
    QString text;
    text += QStringLiteral("Schedule: %1 burn%2 to %3, lambda = %4 %5\n")
                .arg(schedule.burnCount())
                .arg(schedule.burnCount() == 1 ? QString() : QStringLiteral("s"))
                .arg(report::targetHeadline(problem, schedule.c3, d), fixed(d.lambda(schedule.lambda), 1), d.lambdaUnit());
    text += QStringLiteral("  %1\n").arg(problemLine(problem, units));
    text += QStringLiteral("  total impulse %1 %2, gravity loss %3 %2, transfer time %4 h\n")
                .arg(fixed(d.speed(schedule.totalImpulse), 1), d.speedUnit(), fixed(d.speed(schedule.gravityLoss), 2),
                     fixed(d.hours(schedule.transferTime), 3));
    text += QStringLiteral("  longest burn %1 s, Tb_max %2 s: short-burn limit %3; escape constraint %4\n")
                .arg(fixed(schedule.longestBurnTime, 1), fixed(schedule.maxBurnTime, 1),
                     schedule.shortBurnOk ? QStringLiteral("met") : QStringLiteral("BROKEN"),
                     schedule.escapeConstraintOk ? QStringLiteral("met") : QStringLiteral("BROKEN"));
    return text + QLatin1Char('\n') + report::scheduleBurnTable(schedule, units);
}

QString scheduleSolutionsTable(const ScheduleResult& result, UnitSystem units)
{
    if (result.candidates.size() < 2)
        return {};
    const Display d{units};
    format::TextTable table({QStringLiteral("dV1 (%1)").arg(d.speedUnit()), QStringLiteral("loss (%1)").arg(d.speedUnit()),
                             QStringLiteral("T_s (h)"), QStringLiteral("lambda (%1)").arg(d.lambdaUnit()), QStringLiteral("short"),
                             QStringLiteral("returned"), QStringLiteral("note")});
    for (const auto& candidate : result.candidates)
        table.addRow({fixed(d.speed(candidate.firstImpulse), 2), fixed(d.speed(candidate.schedule.gravityLoss), 3),
                      fixed(d.hours(candidate.schedule.transferTime), 3), fixed(d.lambda(candidate.schedule.lambda), 1),
                      format::yesNo(candidate.schedule.shortBurnOk), candidate.chosen ? QStringLiteral("*") : QString(),
                      format::reasonText(candidate.note, units)});
    table.setLeftAligned(6);
    return QStringLiteral("\n%1 solutions share this request:\n").arg(result.candidates.size()) + table.render();
}

} // namespace perigee::io
