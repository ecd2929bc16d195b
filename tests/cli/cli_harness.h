#pragma once

// Drives perigee-cli in-process through perigee::cli::runCli and reads what it prints: JSON
// through QJsonDocument, CSV through a small RFC 4180 reader. The thesis tables are read by
// tests/support/thesis_csv.h.

#include "cli.h"

#include "perigee/base/problem.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <set>
#include <QRegularExpression>
#include <QString>
#include <QStringList>
#include <QTest>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace clitest {

// Exact unit factors: International Yard and Pound Agreement (1959).
inline constexpr double kFoot = 0.3048;
inline constexpr double kMile = 1609.344;

// The problem perigee-cli solves when no problem option is given: Singleton's Appendix B case
// as its thesis-earth body at the default altitude (the same doubles the CLI builds).
inline perigee::EscapeProblem defaultProblem()
{
    const perigee::CentralBody* body = perigee::findBody("thesis-earth");
    if (!body)
        qFatal("no thesis-earth body");
    return {body->gravitationalParameter, body->radius + body->defaultAltitude, 0.1, 800.0, body->radius};
}

struct Run {
    int code = -1;
    QString out;
    QString err;
};

inline Run run(const QStringList& arguments)
{
    Run result;
    QTextStream out(&result.out);
    QTextStream err(&result.err);
    result.code = perigee::cli::runCli(arguments, out, err);
    out.flush();
    err.flush();
    return result;
}

inline Run run(const QString& commandLine)
{
    return run(commandLine.split(QLatin1Char(' '), Qt::SkipEmptyParts));
}

inline QJsonObject json(const Run& r)
{
    QJsonParseError error{};
    const QJsonDocument document = QJsonDocument::fromJson(r.out.toUtf8(), &error);
    if (error.error != QJsonParseError::NoError || !document.isObject())
        qWarning("not a JSON object (%s): %s", qPrintable(error.errorString()), qPrintable(r.out.left(400)));
    return document.object();
}

// One CSV file: the '#' comment lines, the header, the rows.
struct Csv {
    QStringList comments;
    QStringList header;
    std::vector<QStringList> rows;

    int column(const QString& name) const { return static_cast<int>(header.indexOf(name)); }
    QString at(std::size_t row, const QString& name) const
    {
        const int c = column(name);
        return c < 0 || row >= rows.size() || c >= rows[row].size() ? QString() : rows[row][c];
    }
    double number(std::size_t row, const QString& name) const
    {
        bool ok = false;
        const double value = at(row, name).toDouble(&ok);
        return ok ? value : std::nan("");
    }
    // "key=value" pairs of the comment lines.
    std::map<QString, QString> values() const
    {
        std::map<QString, QString> map;
        for (const auto& line : comments)
            for (const auto& part : line.mid(1).split(QLatin1Char(','))) {
                const auto eq = part.indexOf(QLatin1Char('='));
                if (eq > 0)
                    map[part.left(eq).trimmed().section(QLatin1Char(' '), -1)] = part.mid(eq + 1).trimmed();
            }
        return map;
    }
};

inline QStringList splitCsvLine(const QString& line)
{
    QStringList fields;
    QString field;
    bool quoted = false;
    for (qsizetype i = 0; i < line.size(); ++i) {
        const QChar ch = line[i];
        if (quoted) {
            if (ch == QLatin1Char('"') && i + 1 < line.size() && line[i + 1] == QLatin1Char('"')) {
                field += ch;
                ++i;
            } else if (ch == QLatin1Char('"')) {
                quoted = false;
            } else {
                field += ch;
            }
        } else if (ch == QLatin1Char('"')) {
            quoted = true;
        } else if (ch == QLatin1Char(',')) {
            fields << field;
            field.clear();
        } else {
            field += ch;
        }
    }
    fields << field;
    return fields;
}

inline Csv parseCsv(const QString& text)
{
    Csv csv;
    for (const auto& line : text.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        if (line.startsWith(QLatin1Char('#')))
            csv.comments << line;
        else if (csv.header.isEmpty())
            csv.header = splitCsvLine(line);
        else
            csv.rows.push_back(splitCsvLine(line));
    }
    return csv;
}

// No NaN or infinity, in any spelling, anywhere in the text. "V_inf" and "infeasible" are
// words of their own and do not match.
inline bool hasNonFinite(const QString& text)
{
    static const QRegularExpression pattern(QStringLiteral("\\b(nan|inf|infinity)\\b"),
                                            QRegularExpression::CaseInsensitiveOption);
    return pattern.match(text).hasMatch();
}

// |value - printed| within `units` of the printed number's last digit (`step`).
inline bool nearPrinted(double value, double printed, double step, double units = 1.0)
{
    return std::abs(value - printed) <= units * step;
}

// The key paths of a spec in the notation of perigee::io::jsonKeys, and of a written JSON
// object, for comparing the two.
// "a, b{c, d}, e[f]" -> {a, b, b.c, b.d, e, e[].f}, the notation of io::jsonKeys.
inline void specPaths(const QString& spec, qsizetype& at, const QString& prefix, std::set<QString>& out)
{
    QString name;
    auto flush = [&] {
        if (!name.trimmed().isEmpty())
            out.insert(prefix + name.trimmed());
    };
    while (at < spec.size()) {
        const QChar ch = spec[at++];
        if (ch == QLatin1Char(',')) {
            flush();
            name.clear();
        } else if (ch == QLatin1Char('{') || ch == QLatin1Char('[')) {
            flush();
            specPaths(spec, at, prefix + name.trimmed() + (ch == QLatin1Char('[') ? QStringLiteral("[].") : QStringLiteral(".")), out);
            name.clear();
        } else if (ch == QLatin1Char('}') || ch == QLatin1Char(']')) {
            flush();
            return;
        } else {
            name += ch;
        }
    }
    flush();
}

inline std::set<QString> specPaths(const QString& spec)
{
    std::set<QString> out;
    qsizetype at = 0;
    specPaths(spec, at, QString(), out);
    return out;
}

inline void flatten(const QJsonObject& object, const QString& prefix, std::set<QString>& out)
{
    for (auto it = object.begin(); it != object.end(); ++it) {
        out.insert(prefix + it.key());
        if (it.value().isObject())
            flatten(it.value().toObject(), prefix + it.key() + QLatin1Char('.'), out);
        else if (it.value().isArray())
            for (const auto& element : it.value().toArray())
                if (element.isObject())
                    flatten(element.toObject(), prefix + it.key() + QStringLiteral("[]."), out);
    }
}


} // namespace clitest

// The same number as printed: the JSON carries 12 significant digits (5e-12 relative).
#define CLI_VERIFY_SAME(value, expected) CLI_VERIFY_NEAR(value, expected, 1e-11 * std::max(1e-300, std::abs(double(expected))))

#define CLI_VERIFY_NEAR(value, expected, tolerance)                                                              \
    do {                                                                                                          \
        const double v_ = (value);                                                                                \
        const double e_ = (expected);                                                                             \
        if (!(std::abs(v_ - e_) <= (tolerance)))                                                                  \
            QFAIL(qPrintable(QStringLiteral("%1 = %2, expected %3 within %4")                                     \
                                 .arg(QStringLiteral(#value)).arg(v_, 0, 'g', 12).arg(e_, 0, 'g', 12)              \
                                 .arg(double(tolerance))));                                                       \
    } while (false)
