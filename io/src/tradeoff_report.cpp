#include "perigee/io/report.h"

#include "perigee/base/constants.h"

#include "report_common.h"

#include <QJsonArray>

namespace perigee::io {

namespace {

using report::Display;

struct PointRow {
    int burns;
    const TradeoffPoint* point;
};

const columns::Columns<PointRow>& pointColumns()
{
    using Q = Quantity;
    using R = PointRow;
    static const columns::Columns<R> cs = {
        {QStringLiteral("n"), QStringLiteral("N"), std::nullopt, 0, [](const R& r) { return std::optional<double>(r.burns); }},
        {QStringLiteral("lambda"), QStringLiteral("lambda"), Q::Lambda, 1, [](const R& r) { return std::optional(r.point->lambda); }},
        {QStringLiteral("dv1"), QStringLiteral("dV1"), Q::Speed, 1, [](const R& r) { return std::optional(r.point->firstImpulse); }},
        {QStringLiteral("transfer_time_h"), QStringLiteral("T_s (h)"), std::nullopt, 3,
         [](const R& r) { return std::optional(r.point->transferTime / constants::hour); }},
        {QStringLiteral("gravity_loss"), QStringLiteral("loss"), Q::Speed, 2, [](const R& r) { return std::optional(r.point->gravityLoss); }},
        {QStringLiteral("longest_burn_time_s"), QStringLiteral("longest Tb (s)"), std::nullopt, 1,
         [](const R& r) { return std::optional(r.point->longestBurnTime); }},
        {QStringLiteral("short_burn_ok"), QStringLiteral("short"), std::nullopt, 0, [](const R& r) { return std::optional<double>(r.point->shortBurnOk); }, true},
        {QStringLiteral("on_envelope"), QStringLiteral("env"), std::nullopt, 0, [](const R& r) { return std::optional<double>(r.point->onEnvelope); }, true},
    };
    return cs;
}

// The aligned table leaves out N (one table per curve) and marks the envelope with '*'.
const columns::Columns<PointRow>& pointTableColumns()
{
    static const columns::Columns<PointRow> cs(pointColumns().begin() + 1, pointColumns().end() - 1);
    return cs;
}

const QStringList curveKeys{QStringLiteral("n"), QStringLiteral("status"), QStringLiteral("reason"), QStringLiteral("points")};

} // namespace

QString report::tradeoffJsonKeys()
{
    return columns::keyList(targetJsonKeys() << columns::arrayKey(QStringLiteral("curves"), curveKeys)
                                             << columns::arrayKey(QStringLiteral("points"), columns::keys(pointColumns())));
}

QJsonObject tradeoffJson(const EscapeProblem& problem, const TradeoffFamily& family, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = report::withUnits(units);
    object[QStringLiteral("problem")] = problemJson(problem, units);
    report::addTargetJson(object, problem, family.c3, d);
    QJsonArray curves;
    QJsonArray points;
    for (const auto& curve : family.curves) {
        QJsonObject c;
        c[curveKeys[0]] = curve.burns;
        c[curveKeys[1]] = report::statusText(curve.status);
        c[curveKeys[2]] = d.reason(curve.reason);
        c[curveKeys[3]] = static_cast<int>(curve.points.size());
        curves.append(c);
        for (const auto& point : curve.points)
            points.append(columns::json(units, pointColumns(), PointRow{curve.burns, &point}));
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
                .arg(QString::fromLatin1(unitSystemName(units)), report::targetCsv(family.c3, d), d.speedUnit(), d.c3Unit())
                .toUtf8();
    text += problemCsvComment(problem, units);
    for (const auto& curve : family.curves)
        if (curve.status != Status::Ok)
            text += QStringLiteral("# n=%1: %2: %3\n")
                        .arg(QString::number(curve.burns), report::statusText(curve.status), d.reason(curve.reason))
                        .toUtf8();
    text += format::csvLine(columns::csvNames(units, pointColumns()));
    for (const auto& curve : family.curves)
        for (const auto& point : curve.points)
            text += format::csvLine(columns::csvCells(units, pointColumns(), PointRow{curve.burns, &point}));
    return text;
}

QString tradeoffTable(const EscapeProblem& problem, const TradeoffFamily& family, UnitSystem units)
{
    const Display d{units};
    QString text;
    text += QStringLiteral("Tradeoff for %1 (* = on the lower envelope)\n").arg(report::targetHeadline(problem, family.c3, d));
    text += QStringLiteral("  %1\n").arg(problemLine(problem, units));
    for (const auto& curve : family.curves) {
        text += QStringLiteral("\nN = %1").arg(curve.burns);
        if (curve.status != Status::Ok) {
            text += QStringLiteral(": %1: %2\n").arg(report::statusText(curve.status), d.reason(curve.reason));
            if (curve.points.empty())
                continue;
        } else {
            text += QLatin1Char('\n');
        }
        format::TextTable table(columns::tableHeaders(units, pointTableColumns()) << pointColumns().back().header);
        for (const auto& point : curve.points)
            table.addRow(columns::tableCells(units, pointTableColumns(), PointRow{curve.burns, &point})
                         << (point.onEnvelope ? QStringLiteral("*") : QString()));
        text += table.render();
    }
    return text;
}

} // namespace perigee::io
