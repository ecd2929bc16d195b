#include "perigee/io/report.h"

#include "perigee/base/constants.h"

#include "report_common.h"
#include "schedule_columns.h"

#include <QJsonArray>

#include <cmath>

namespace perigee::io {

namespace {

using report::Display;
using format::fixed;
using format::sig;

// The first-order and true-optimum solutions; the schedule's keys are null when it has no burns.
const columns::Columns<ExactSolution>& exactColumns()
{
    using Q = Quantity;
    using S = ExactSolution;
    auto some = [](const S& s, double v) { return s.schedule.burns.empty() ? std::nullopt : std::optional(v); };
    static const columns::Columns<S> cs = {
        {QStringLiteral("residual"), QStringLiteral("residual"), std::nullopt, 3, [](const S& s) { return std::optional(s.residualNorm); }},
        {QStringLiteral("iterations"), QStringLiteral("iterations"), std::nullopt, 0,
         [](const S& s) { return std::optional<double>(s.iterations); }},
        {QStringLiteral("gravity_loss"), QStringLiteral("loss"), Q::Speed, 4, [=](const S& s) { return some(s, s.schedule.gravityLoss); }},
        {QStringLiteral("total_impulse"), QStringLiteral("total impulse"), Q::Speed, 4,
         [=](const S& s) { return some(s, s.schedule.totalImpulse); }},
        {QStringLiteral("transfer_time_h"), QStringLiteral("T_s (h)"), std::nullopt, 4,
         [=](const S& s) { return some(s, s.schedule.transferTime / constants::hour); }},
        {QStringLiteral("short_burn_ok"), QStringLiteral("short"), std::nullopt, 0,
         [](const S& s) { return std::optional<double>(s.schedule.shortBurnOk); }, true},
        {QStringLiteral("max_impulse_difference"), QStringLiteral("max |ddV|"), Q::Speed, 3,
         [](const S& s) { return std::optional(s.maxImpulseDifference); }},
        {QStringLiteral("gravity_loss_difference"), QStringLiteral("d loss"), Q::Speed, 3,
         [](const S& s) { return std::optional(s.gravityLossDifference); }},
    };
    return cs;
}

// Keys that are not numbers: status, reason and the impulses (an array in the speed unit).
const QStringList exactTextKeys{QStringLiteral("status"), QStringLiteral("reason"), QStringLiteral("impulses")};

QJsonObject exactJson(const ExactSolution& solution, UnitSystem units)
{
    QJsonObject object = columns::json(units, exactColumns(), solution);
    object[exactTextKeys[0]] = report::statusText(solution.status);
    object[exactTextKeys[1]] = format::reasonText(solution.reason, units);
    QJsonArray impulses;
    for (double impulse : solution.impulses)
        impulses.append(format::jnum(toDisplay(units, Quantity::Speed, impulse)));
    object[exactTextKeys[2]] = impulses;
    return object;
}

// Burn k's impulse in each solution (none where a solution has fewer).
struct ImpulseRow {
    std::size_t index;
    const OptimumReport* report;
};

std::optional<double> impulse(const std::vector<double>& impulses, std::size_t i)
{
    return i < impulses.size() ? std::optional(impulses[i]) : std::nullopt;
}

const Schedule& recursionSchedule(const OptimumReport& report)
{
    static const Schedule empty;
    return report.recursion.schedule ? *report.recursion.schedule : empty;
}

const columns::Columns<ImpulseRow>& impulseColumns()
{
    using Q = Quantity;
    using R = ImpulseRow;
    static const columns::Columns<R> cs = {
        {QStringLiteral("k"), QStringLiteral("k"), std::nullopt, 0, [](const R& r) { return std::optional<double>(r.index + 1); }},
        {QStringLiteral("recursion_dv"), QStringLiteral("recursion dV"), Q::Speed, 3,
         [](const R& r) { return std::optional(recursionSchedule(*r.report).burns[r.index].impulse); }},
        {QStringLiteral("first_order_dv"), QStringLiteral("first-order dV"), Q::Speed, 3,
         [](const R& r) { return impulse(r.report->firstOrder.impulses, r.index); }},
        {QStringLiteral("true_optimum_dv"), QStringLiteral("true optimum dV"), Q::Speed, 3,
         [](const R& r) { return impulse(r.report->trueOptimum.impulses, r.index); }},
    };
    return cs;
}

std::vector<ImpulseRow> impulseRows(const OptimumReport& report)
{
    std::vector<ImpulseRow> rows;
    for (std::size_t i = 0; i < recursionSchedule(report).burns.size(); ++i)
        rows.push_back({i, &report});
    return rows;
}

} // namespace

QString report::optimumJsonKeys()
{
    const QStringList exact = exactTextKeys + columns::keys(exactColumns());
    return columns::keyList(targetJsonKeys() << QStringLiteral("n_burns") << QStringLiteral("required_transfer_time_h")
                                             << columns::objectKey(QStringLiteral("recursion"), scheduleJsonKeys())
                                             << columns::objectKey(QStringLiteral("first_order"), exact)
                                             << columns::objectKey(QStringLiteral("true_optimum"), exact));
}

QJsonObject optimumJson(const EscapeProblem& problem, const OptimumReport& report, const Target& target,
                        std::optional<double> transferTime, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = report::withUnits(units);
    object[QStringLiteral("problem")] = problemJson(problem, units);
    report::addTargetJson(object, problem, target.c3(), d);
    object[QStringLiteral("n_burns")] = recursionSchedule(report).burnCount();
    object[QStringLiteral("required_transfer_time_h")] = transferTime ? format::jnum(d.hours(*transferTime)) : QJsonValue();
    QJsonObject recursion = scheduleJson(problem, recursionSchedule(report), units);
    recursion.remove(QStringLiteral("units"));
    recursion.remove(QStringLiteral("unit_system"));
    recursion.remove(QStringLiteral("problem"));
    object[QStringLiteral("recursion")] = recursion;
    object[QStringLiteral("first_order")] = exactJson(report.firstOrder, units);
    object[QStringLiteral("true_optimum")] = exactJson(report.trueOptimum, units);
    return object;
}

QByteArray optimumCsvText(const EscapeProblem& problem, const OptimumReport& report, const Target& target,
                          std::optional<double> transferTime, UnitSystem units)
{
    const Display d{units};
    const Schedule& recursion = recursionSchedule(report);
    QByteArray text;
    text += QStringLiteral("# perigee optimum, units %1: speeds %2\n").arg(QString::fromLatin1(unitSystemName(units)), d.speedUnit()).toUtf8();
    text += problemCsvComment(problem, units);
    text += QStringLiteral("# %1,n_burns=%2,required_transfer_time_h=%3\n")
                .arg(report::targetCsv(target.c3(), d), QString::number(recursion.burnCount()),
                     transferTime ? format::cnum(d.hours(*transferTime)) : QString())
                .toUtf8();
    text += (QStringLiteral("# recursion: ") +
             columns::csvPairs(units, schedule::totalColumns(), recursion,
                               {QStringLiteral("gravity_loss"), QStringLiteral("transfer_time_h"), QStringLiteral("lambda")})
                 .join(QLatin1Char(',')) +
             QLatin1Char('\n'))
                .toUtf8();
    auto summary = [&](const char* name, const ExactSolution& s) {
        const QStringList pairs =
            columns::csvPairs(units, exactColumns(), s,
                              {QStringLiteral("residual"), QStringLiteral("iterations"), QStringLiteral("gravity_loss"),
                               QStringLiteral("transfer_time_h"), QStringLiteral("max_impulse_difference"),
                               QStringLiteral("gravity_loss_difference")});
        text += QStringLiteral("# %1: status=%2,%3%4\n")
                    .arg(QString::fromLatin1(name), report::statusText(s.status), pairs.join(QLatin1Char(',')),
                         s.reason.empty() ? QString() : QStringLiteral(",reason=") + d.reason(s.reason))
                    .toUtf8();
    };
    summary("first_order", report.firstOrder);
    summary("true_optimum", report.trueOptimum);
    text += format::csvLine(columns::csvNames(units, impulseColumns()));
    for (const auto& row : impulseRows(report))
        text += format::csvLine(columns::csvCells(units, impulseColumns(), row));
    return text;
}

QString optimumTable(const EscapeProblem& problem, const OptimumReport& report, const Target& target,
                     std::optional<double> transferTime, UnitSystem units)
{
    const Display d{units};
    const Schedule& recursion = recursionSchedule(report);
    QString text;
    text += QStringLiteral("Optimum for %1, N = %2, %3\n")
                .arg(report::targetHeadline(problem, target.c3(), d))
                .arg(recursion.burnCount())
                .arg(transferTime ? QStringLiteral("T_s = %1 h").arg(fixed(d.hours(*transferTime), 3))
                                  : QStringLiteral("time-open"));
    text += QStringLiteral("  %1\n\n").arg(problemLine(problem, units));
    format::TextTable summary({QStringLiteral("solution"), QStringLiteral("status"), QStringLiteral("loss (%1)").arg(d.speedUnit()),
                               QStringLiteral("T_s (h)"), QStringLiteral("residual"), QStringLiteral("iterations"),
                               QStringLiteral("max |ddV| (%1)").arg(d.speedUnit()), QStringLiteral("d loss (%1)").arg(d.speedUnit())});
    summary.setLeftAligned(0);
    summary.addRow({QStringLiteral("recursion (3.2-19)"), report::statusText(report.recursion.status),
                    fixed(d.speed(recursion.gravityLoss), 4), fixed(d.hours(recursion.transferTime), 4), QStringLiteral("-"),
                    QString::number(report.recursion.iterations), QStringLiteral("-"), QStringLiteral("-")});
    auto row = [&](const QString& name, const ExactSolution& s) {
        const bool has = !s.schedule.burns.empty();
        summary.addRow({name, report::statusText(s.status), has ? fixed(d.speed(s.schedule.gravityLoss), 4) : QStringLiteral("-"),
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
                        .arg(s == &report.firstOrder ? QStringLiteral("first-order") : QStringLiteral("true optimum"), d.reason(s->reason));
    text += QLatin1Char('\n');
    format::TextTable impulses(columns::tableHeaders(units, impulseColumns()));
    for (const auto& r : impulseRows(report))
        impulses.addRow(columns::tableCells(units, impulseColumns(), r));
    text += impulses.render();
    return text;
}

} // namespace perigee::io
