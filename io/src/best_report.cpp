#include "perigee/io/report.h"

#include "report_common.h"

#include <QJsonArray>

namespace perigee::io {

namespace {

using report::Display;
using format::fixed;

struct CandidateRow {
    const BestCandidate* candidate;
    int bestBurns;
    bool ok() const { return candidate->status == Status::Ok; }
};

// gravity_loss and lambda are null unless the candidate is ok.
const columns::Columns<CandidateRow>& candidateColumns()
{
    using Q = Quantity;
    using R = CandidateRow;
    static const columns::Columns<R> cs = {
        {QStringLiteral("n"), QStringLiteral("N"), std::nullopt, 0, [](const R& r) { return std::optional<double>(r.candidate->burns); }},
        {QStringLiteral("gravity_loss"), QStringLiteral("loss"), Q::Speed, 2,
         [](const R& r) { return r.ok() ? std::optional(r.candidate->gravityLoss) : std::nullopt; }},
        {QStringLiteral("lambda"), QStringLiteral("lambda"), Q::Lambda, 1,
         [](const R& r) { return r.ok() ? std::optional(r.candidate->lambda) : std::nullopt; }},
        {QStringLiteral("best"), QStringLiteral("best"), std::nullopt, 0,
         [](const R& r) { return std::optional<double>(r.ok() && r.candidate->burns == r.bestBurns); }, true},
    };
    return cs;
}

const QStringList candidateTextKeys{QStringLiteral("status"), QStringLiteral("reason")};

std::vector<CandidateRow> candidateRows(const BestResult& result)
{
    std::vector<CandidateRow> rows;
    for (const auto& candidate : result.candidates)
        rows.push_back({&candidate, result.burns});
    return rows;
}

const Schedule& bestSchedule(const BestResult& result)
{
    static const Schedule empty;
    return result.best.schedule ? *result.best.schedule : empty;
}

} // namespace

QString report::bestJsonKeys()
{
    return columns::keyList(scheduleJsonKeys() << QStringLiteral("required_transfer_time_h")
                                               << columns::arrayKey(QStringLiteral("candidates"),
                                                                    columns::keys(candidateColumns()) + candidateTextKeys));
}

QJsonObject bestJson(const EscapeProblem& problem, const BestResult& result, double requiredTransferTime, UnitSystem units)
{
    const Display d{units};
    QJsonObject object = scheduleJson(problem, bestSchedule(result), units);
    object[QStringLiteral("required_transfer_time_h")] = format::jnum(d.hours(requiredTransferTime));
    QJsonArray candidates;
    for (const auto& row : candidateRows(result)) {
        QJsonObject c = columns::json(units, candidateColumns(), row);
        c[candidateTextKeys[0]] = report::statusText(row.candidate->status);
        c[candidateTextKeys[1]] = d.reason(row.candidate->reason);
        candidates.append(c);
    }
    object[QStringLiteral("candidates")] = candidates;
    return object;
}

QByteArray bestCsvText(const EscapeProblem& problem, const BestResult& result, double requiredTransferTime, UnitSystem units)
{
    const Display d{units};
    QByteArray text = report::scheduleCsvComments(problem, bestSchedule(result), units);
    text += QStringLiteral("# best: n_burns=%1,required_transfer_time_h=%2\n")
                .arg(QString::number(result.burns), format::cnum(d.hours(requiredTransferTime)))
                .toUtf8();
    for (const auto& row : candidateRows(result)) {
        const QString detail = row.ok() ? columns::csvPairs(units, candidateColumns(), row, {QStringLiteral("gravity_loss"), QStringLiteral("lambda")})
                                              .join(QLatin1Char(','))
                                        : report::statusText(row.candidate->status) + QStringLiteral(": ") + d.reason(row.candidate->reason);
        text += QStringLiteral("# candidate n=%1: %2\n").arg(QString::number(row.candidate->burns), detail).toUtf8();
    }
    return text + report::scheduleCsvBody(bestSchedule(result), units);
}

QString bestTable(const EscapeProblem& problem, const BestResult& result, double requiredTransferTime, UnitSystem units)
{
    const Display d{units};
    QString text = QStringLiteral("Best N for T_s = %1 h: N = %2\n\n").arg(fixed(d.hours(requiredTransferTime), 3)).arg(result.burns);
    text += scheduleTable(problem, bestSchedule(result), units);
    text += QStringLiteral("\nCandidates:\n");
    // N, loss, lambda, then a note in place of the best flag.
    const columns::Columns<CandidateRow> shownColumns(candidateColumns().begin(), candidateColumns().end() - 1);
    format::TextTable table(columns::tableHeaders(units, shownColumns) << QStringLiteral("note"));
    for (const auto& row : candidateRows(result)) {
        const QString note = row.ok() ? (row.candidate->burns == result.burns ? QStringLiteral("best") : QString())
                                      : report::statusText(row.candidate->status) + QStringLiteral(": ") + d.reason(row.candidate->reason);
        table.addRow(columns::tableCells(units, shownColumns, row) << note);
    }
    table.setLeftAligned(3);
    text += table.render();
    return text;
}

} // namespace perigee::io
