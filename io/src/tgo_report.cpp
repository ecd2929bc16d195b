#include "perigee/io/report.h"

#include "report_common.h"

#include <QJsonArray>

namespace perigee::io {

namespace {

using report::Display;
using format::sig;

// Copps's estimate; its burn time and delta-v are null when it is not usable.
const columns::Columns<CoppsEstimate>& estimateColumns()
{
    using E = CoppsEstimate;
    auto usable = [](const E& e, double v) { return e.usable ? std::optional(v) : std::nullopt; };
    static const columns::Columns<E> cs = {
        {QStringLiteral("burn_time_s"), QStringLiteral("burn time (s)"), std::nullopt, 3, [=](const E& e) { return usable(e, e.burnTime); }},
        {QStringLiteral("delta_v"), QStringLiteral("delta-v"), Quantity::Speed, 3, [=](const E& e) { return usable(e, e.deltaV); }},
        {QStringLiteral("usable"), QStringLiteral("usable"), std::nullopt, 0, [](const E& e) { return std::optional<double>(e.usable); }, true},
    };
    return cs;
}

// The integrated burn; null where it did not complete.
const columns::Columns<CoppsIntegrated>& integratedColumns()
{
    using I = CoppsIntegrated;
    auto completed = [](const I& i, double v) { return i.completed ? std::optional(v) : std::nullopt; };
    static const columns::Columns<I> cs = {
        {QStringLiteral("completed"), QStringLiteral("completed"), std::nullopt, 0, [](const I& i) { return std::optional<double>(i.completed); }, true},
        {QStringLiteral("burn_time_s"), QStringLiteral("burn time (s)"), std::nullopt, 3, [=](const I& i) { return completed(i, i.burnTime); }},
        {QStringLiteral("delta_v"), QStringLiteral("delta-v"), Quantity::Speed, 3, [=](const I& i) { return completed(i, i.deltaV); }},
    };
    return cs;
}

const columns::Columns<MeterSample>& meterColumns()
{
    using Q = Quantity;
    using M = MeterSample;
    static const columns::Columns<M> cs = {
        {QStringLiteral("time_s"), QStringLiteral("t (s)"), std::nullopt, 1, [](const M& m) { return std::optional(m.time); }},
        {QStringLiteral("estimated_time_to_go_s"), QStringLiteral("estimated t_go (s)"), std::nullopt, 1,
         [](const M& m) { return std::optional(m.estimatedTimeToGo); }},
        {QStringLiteral("true_time_to_go_s"), QStringLiteral("true t_go (s)"), std::nullopt, 1, [](const M& m) { return std::optional(m.trueTimeToGo); }},
        {QStringLiteral("estimated_delta_v"), QStringLiteral("estimated delta-v"), Q::Speed, 1, [](const M& m) { return std::optional(m.estimatedDeltaV); }},
        {QStringLiteral("true_delta_v"), QStringLiteral("true delta-v"), Q::Speed, 1, [](const M& m) { return std::optional(m.trueDeltaV); }},
        {QStringLiteral("velocity_to_be_gained"), QStringLiteral("|Vg|"), Q::Speed, 1, [](const M& m) { return std::optional(m.velocityToBeGained); }},
    };
    return cs;
}

// The input's keys (vg and b are vectors) and the reason written where a part failed.
const QStringList inputKeys{QStringLiteral("vg"), QStringLiteral("b"), QStringLiteral("tau_s"), QStringLiteral("at")};
const QString reasonKey = QStringLiteral("reason");

QJsonArray vectorJson(const Eigen::Vector3d& v, double factor)
{
    return QJsonArray{format::jnum(v.x() / factor), format::jnum(v.y() / factor), format::jnum(v.z() / factor)};
}

} // namespace

QString report::tgoJsonKeys()
{
    return columns::keyList(QStringList{columns::objectKey(QStringLiteral("input"), inputKeys)} + columns::keys(estimateColumns())
                            << reasonKey
                            << columns::objectKey(QStringLiteral("integrated"), columns::keys(integratedColumns()) << reasonKey));
}

QJsonObject tgoJson(const CoppsInput& input, const CoppsEstimate& estimate, const CoppsIntegrated& integrated, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = report::withUnits(units);
    QJsonObject in;
    in[inputKeys[0]] = vectorJson(input.velocityToBeGained, unitFactor(units, Quantity::Speed));
    in[inputKeys[1]] = vectorJson(input.bVector, unitFactor(units, Quantity::Acceleration));
    in[inputKeys[2]] = format::jnum(input.massTimeConstant);
    in[inputKeys[3]] = format::jnum(d.accel(input.thrustAcceleration));
    object[QStringLiteral("input")] = in;
    columns::addJson(object, units, estimateColumns(), estimate);
    if (!estimate.usable)
        object[reasonKey] = d.reason(estimate.reason);
    QJsonObject integ = columns::json(units, integratedColumns(), integrated);
    if (!integrated.completed)
        integ[reasonKey] = d.reason(integrated.reason);
    object[QStringLiteral("integrated")] = integ;
    return object;
}

QByteArray tgoCsvText(const CoppsInput& input, const CoppsEstimate& estimate, const CoppsIntegrated& integrated, UnitSystem units)
{
    Q_UNUSED(input);
    const Display d{units};
    QByteArray text = QStringLiteral("# perigee tgo, units %1: speeds %2\n").arg(QString::fromLatin1(unitSystemName(units)), d.speedUnit()).toUtf8();
    const auto integ = columns::lifted<CoppsIntegrated, CoppsIntegrated>(integratedColumns(), QStringLiteral("integrated_"),
                                                                         [](const CoppsIntegrated& i) { return &i; });
    text += format::csvLine(columns::csvNames(units, estimateColumns()) << reasonKey << columns::csvNames(units, integ));
    text += format::csvLine(columns::csvCells(units, estimateColumns(), estimate)
                            << (estimate.usable ? QString() : d.reason(estimate.reason)) << columns::csvCells(units, integ, integrated));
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
        text += QStringLiteral("  estimate not usable: %1\n").arg(d.reason(estimate.reason));
    if (!integrated.completed)
        text += QStringLiteral("  integration did not complete: %1\n").arg(d.reason(integrated.reason));
    text += QLatin1Char('\n');
    // Burn time and delta-v of each: the first two estimate columns, the last two integrated.
    const columns::Columns<CoppsEstimate> e(estimateColumns().begin(), estimateColumns().begin() + 2);
    const columns::Columns<CoppsIntegrated> i(integratedColumns().begin() + 1, integratedColumns().end());
    format::TextTable table(QStringList{QString()} + columns::tableHeaders(units, e));
    table.setLeftAligned(0);
    table.addRow(QStringList{QStringLiteral("estimate (Copps)")} + columns::tableCells(units, e, estimate));
    table.addRow(QStringList{QStringLiteral("integrated")} + columns::tableCells(units, i, integrated));
    text += table.render();
    return text;
}

QByteArray meterCsvText(const std::vector<MeterSample>& samples, UnitSystem units)
{
    QByteArray text = format::csvLine(columns::csvNames(units, meterColumns()));
    for (const auto& s : samples)
        text += format::csvLine(columns::csvCells(units, meterColumns(), s));
    return text;
}

} // namespace perigee::io
