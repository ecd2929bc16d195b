#include "perigee/io/report.h"

#include "perigee/base/constants.h"

#include "report_common.h"

#include <QJsonArray>

namespace perigee::io {

namespace {

using report::Display;
using format::fixed;
using format::sig;

constexpr double kDegree = 180.0 / constants::pi;

// One steering law's totals; final_vinf is null for a bound final orbit.
const columns::Columns<VerificationResult>& lawColumns()
{
    using Q = Quantity;
    using V = VerificationResult;
    static const columns::Columns<V> cs = {
        {QStringLiteral("integrated_loss"), QStringLiteral("integrated loss"), Q::Speed, 3, [](const V& v) { return std::optional(v.integratedLoss); }},
        {QStringLiteral("predicted_loss"), QStringLiteral("predicted"), Q::Speed, 3, [](const V& v) { return std::optional(v.predictedLoss); }},
        {QStringLiteral("final_vinf"), QStringLiteral("final V_inf"), Q::Speed, 2,
         [](const V& v) { return v.finalC3 < 0.0 ? std::nullopt : std::optional(v.finalVinf); }},
        {QStringLiteral("final_c3"), QStringLiteral("final C3"), Q::C3, 6, [](const V& v) { return std::optional(v.finalC3); }},
        {QStringLiteral("propellant_fraction"), QStringLiteral("propellant"), std::nullopt, 5,
         [](const V& v) { return std::optional(v.propellantFraction); }},
        {QStringLiteral("function_evaluations"), QStringLiteral("RHS evals"), std::nullopt, 0,
         [](const V& v) { return std::optional(static_cast<double>(v.functionEvaluations)); }},
    };
    return cs;
}

// status always; reason only when there is one.
const QStringList lawTextKeys{QStringLiteral("status"), QStringLiteral("reason")};

const columns::Columns<BurnVerification>& burnColumns()
{
    using Q = Quantity;
    using B = BurnVerification;
    static const columns::Columns<B> cs = {
        {QStringLiteral("k"), QStringLiteral("k"), std::nullopt, 0, [](const B& b) { return std::optional<double>(b.index); }},
        {QStringLiteral("burn_time_s"), QStringLiteral("Tb (s)"), std::nullopt, 2, [](const B& b) { return std::optional(b.burnTime); }},
        {QStringLiteral("integrated_loss"), QStringLiteral("integrated"), Q::Speed, 3, [](const B& b) { return std::optional(b.integratedLoss); }},
        {QStringLiteral("predicted_loss"), QStringLiteral("predicted"), Q::Speed, 3, [](const B& b) { return std::optional(b.predictedLoss); }},
        {QStringLiteral("perigee_displacement"), QStringLiteral("perigee shift"), Q::Distance, 3,
         [](const B& b) { return std::optional(b.perigeeDisplacement); }},
        {QStringLiteral("predicted_displacement"), QStringLiteral("(2.1-4)"), Q::Distance, 3,
         [](const B& b) { return std::optional(b.predictedDisplacement); }},
        {QStringLiteral("perigee_drift_deg"), QStringLiteral("drift (deg)"), std::nullopt, 4,
         [](const B& b) { return std::optional(b.perigeeDrift * kDegree); }},
    };
    return cs;
}

struct SampleRow {
    const TrajectorySample* sample;
};

// The trajectory CSV's numbers (steering before them, thrusting 0|1 after).
const columns::Columns<SampleRow>& sampleColumns()
{
    using Q = Quantity;
    using R = SampleRow;
    static const columns::Columns<R> cs = {
        {QStringLiteral("t_s"), QStringLiteral("t (s)"), std::nullopt, 3, [](const R& r) { return std::optional(r.sample->time); }},
        {QStringLiteral("x"), QStringLiteral("x"), Q::Distance, 3, [](const R& r) { return std::optional(r.sample->position.x()); }},
        {QStringLiteral("y"), QStringLiteral("y"), Q::Distance, 3, [](const R& r) { return std::optional(r.sample->position.y()); }},
        {QStringLiteral("z"), QStringLiteral("z"), Q::Distance, 3, [](const R& r) { return std::optional(r.sample->position.z()); }},
        {QStringLiteral("vx"), QStringLiteral("vx"), Q::Speed, 3, [](const R& r) { return std::optional(r.sample->velocity.x()); }},
        {QStringLiteral("vy"), QStringLiteral("vy"), Q::Speed, 3, [](const R& r) { return std::optional(r.sample->velocity.y()); }},
        {QStringLiteral("vz"), QStringLiteral("vz"), Q::Speed, 3, [](const R& r) { return std::optional(r.sample->velocity.z()); }},
        {QStringLiteral("mass_fraction"), QStringLiteral("m/m0"), std::nullopt, 5, [](const R& r) { return std::optional(r.sample->massFraction); }},
    };
    return cs;
}

QString lawName(const VerificationResult& result) { return QString::fromLatin1(steeringLawName(result.steering)); }

} // namespace

QString report::verifyJsonKeys()
{
    const QString law = columns::keyList(lawTextKeys + columns::keys(lawColumns())
                                         << columns::arrayKey(QStringLiteral("burns"), columns::keys(burnColumns())));
    QStringList laws;
    for (SteeringLaw l : {SteeringLaw::Primer, SteeringLaw::Tangent, SteeringLaw::Inertial})
        laws << QString::fromLatin1(steeringLawName(l)) + QLatin1Char('{') + law + QLatin1Char('}');
    return columns::keyList(targetJsonKeys() << QStringLiteral("n_burns") << QStringLiteral("lambda") << QStringLiteral("predicted_loss")
                                             << QStringLiteral("total_impulse") << columns::objectKey(QStringLiteral("steering"), laws));
}

QJsonObject verifyJson(const EscapeProblem& problem, const Schedule& schedule,
                       const std::vector<VerificationResult>& results, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = report::withUnits(units);
    object[QStringLiteral("problem")] = problemJson(problem, units);
    report::addTargetJson(object, problem, schedule.c3, d);
    object[QStringLiteral("n_burns")] = schedule.burnCount();
    object[QStringLiteral("lambda")] = format::jnum(d.lambda(schedule.lambda));
    object[QStringLiteral("predicted_loss")] = format::jnum(d.speed(schedule.gravityLoss));
    object[QStringLiteral("total_impulse")] = format::jnum(d.speed(schedule.totalImpulse));
    QJsonObject steering;
    for (const auto& result : results) {
        QJsonObject r = columns::json(units, lawColumns(), result);
        r[lawTextKeys[0]] = report::statusText(result.status);
        if (!result.reason.empty())
            r[lawTextKeys[1]] = d.reason(result.reason);
        QJsonArray burns;
        for (const auto& burn : result.burns)
            burns.append(columns::json(units, burnColumns(), burn));
        r[QStringLiteral("burns")] = burns;
        steering[lawName(result)] = r;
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
    text += problemCsvComment(problem, units);
    text += QStringLiteral("# %1,n_burns=%2,lambda=%3,predicted_loss=%4,total_impulse=%5\n")
                .arg(report::targetCsv(schedule.c3, d), QString::number(schedule.burnCount()), format::cnum(d.lambda(schedule.lambda)),
                     format::cnum(d.speed(schedule.gravityLoss)), format::cnum(d.speed(schedule.totalImpulse)))
                .toUtf8();
    for (const auto& result : results)
        text += QStringLiteral("# %1: status=%2,%3%4\n")
                    .arg(lawName(result), report::statusText(result.status),
                         columns::csvPairs(units, lawColumns(), result, columns::keys(lawColumns())).join(QLatin1Char(',')),
                         result.reason.empty() ? QString() : QStringLiteral(",reason=") + d.reason(result.reason))
                    .toUtf8();
    text += format::csvLine(QStringList{QStringLiteral("steering")} + columns::csvNames(units, burnColumns()));
    for (const auto& result : results)
        for (const auto& burn : result.burns)
            text += format::csvLine(QStringList{lawName(result)} + columns::csvCells(units, burnColumns(), burn));
    return text;
}

QString verifyTable(const EscapeProblem& problem, const Schedule& schedule,
                    const std::vector<VerificationResult>& results, UnitSystem units)
{
    const Display d{units};
    QString text;
    text += QStringLiteral("Verification of the %1-burn schedule to %2, lambda = %3 %4\n")
                .arg(schedule.burnCount())
                .arg(report::targetHeadline(problem, schedule.c3, d), fixed(d.lambda(schedule.lambda), 1), d.lambdaUnit());
    text += QStringLiteral("  %1\n").arg(problemLine(problem, units));
    text += QStringLiteral("  total impulse %1 %3, predicted (Robbins) gravity loss %2 %3\n\n")
                .arg(fixed(d.speed(schedule.totalImpulse), 1), fixed(d.speed(schedule.gravityLoss), 3), d.speedUnit());
    // The final energy: C3 for a bound schedule, else V_inf.
    const auto& law = lawColumns();
    const auto& final = schedule.isBound() ? law[3] : law[2];
    const columns::Columns<VerificationResult> shownColumns{law[0], law[1], final, law[4], law[5]};
    format::TextTable summary(QStringList{QStringLiteral("steering"), QStringLiteral("status")} + columns::tableHeaders(units, shownColumns));
    summary.setLeftAligned(0);
    for (const auto& result : results) {
        QStringList cells = columns::tableCells(units, shownColumns, result);
        if (schedule.isBound())
            cells[2] = sig(d.c3(result.finalC3), 6);
        else
            cells[2] = fixed(d.speed(result.finalVinf), 2);
        summary.addRow(QStringList{lawName(result), report::statusText(result.status)} + cells);
    }
    text += summary.render();
    for (const auto& result : results) {
        if (!result.reason.empty())
            text += QStringLiteral("  %1: %2\n").arg(lawName(result), d.reason(result.reason));
        if (result.burns.empty())
            continue;
        text += QStringLiteral("\n%1 steering, per burn:\n").arg(lawName(result));
        format::TextTable burns(columns::tableHeaders(units, burnColumns()));
        for (const auto& burn : result.burns)
            burns.addRow(columns::tableCells(units, burnColumns(), burn));
        text += burns.render();
    }
    return text;
}

QByteArray trajectoryCsvHeader(UnitSystem units)
{
    return format::csvLine(QStringList{QStringLiteral("steering")} + columns::csvNames(units, sampleColumns()) << QStringLiteral("thrusting"));
}

QByteArray trajectoryCsvRow(SteeringLaw law, const TrajectorySample& sample, UnitSystem units)
{
    return format::csvLine(QStringList{QString::fromLatin1(steeringLawName(law))} + columns::csvCells(units, sampleColumns(), SampleRow{&sample})
                           << (sample.thrusting ? QStringLiteral("1") : QStringLiteral("0")));
}

} // namespace perigee::io
