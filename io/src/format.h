#pragma once

// Internal to perigee::io: the number formatting, the aligned text table and the CSV line that
// every report (report.cpp and the *_report.cpp files) renders with, so that the
// CLI and the GUI's exports print numbers, nulls and quoting one way.

#include "perigee/base/reason.h"
#include "perigee/base/units.h"

#include <QByteArray>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace perigee::io::format {

// Twelve significant digits: far past anything the model resolves, and enough that a value
// converted into display units and back is not shown as 4999.999999999999.
constexpr int kSignificantDigits = 12;

inline double rounded(double value)
{
    return QString::number(value, 'g', kSignificantDigits).toDouble();
}

inline QJsonValue jnum(double value)
{
    if (!std::isfinite(value))
        return QJsonValue(QJsonValue::Null);
    return QJsonValue(rounded(value));
}

inline QJsonValue joptInt(const std::optional<int>& value)
{
    return value ? QJsonValue(*value) : QJsonValue(QJsonValue::Null);
}

inline QString cnum(double value)
{
    if (!std::isfinite(value))
        return {};
    return QString::number(value, 'g', kSignificantDigits);
}

inline QString cbool(bool value) { return value ? QStringLiteral("true") : QStringLiteral("false"); }

// Fixed-point text for tables; "-" for a value that is not finite. A value that rounds to
// zero reads 0, never "-0.0".
inline QString fixed(double value, int decimals)
{
    if (!std::isfinite(value))
        return QStringLiteral("-");
    QString text = QString::number(value, 'f', decimals);
    if (text.startsWith(QLatin1Char('-')) && std::none_of(text.cbegin(), text.cend(), [](QChar c) { return c >= u'1' && c <= u'9'; }))
        text.remove(0, 1);
    return text;
}

inline QString sig(double value, int digits)
{
    if (!std::isfinite(value))
        return QStringLiteral("-");
    return QString::number(value, 'g', digits);
}

inline QString yesNo(bool value) { return value ? QStringLiteral("yes") : QStringLiteral("no"); }

// A setting as the CLI spells it (its option; each command in app/cli/commands declares its own).
inline std::string cliSettingName(Setting setting)
{
    switch (setting) {
    case Setting::MaxEvaluations: return "--max-evaluations";
    case Setting::SteeringOrder: return "--steering-order";
    case Setting::DesignSchedule: return "--schedule design";
    case Setting::MaxApogee: return "--max-apogee";
    case Setting::MaxTotalTime: return "--max-total-time";
    case Setting::MaxBurnTime: return "--max-burn-time";
    case Setting::TotalTime: return "--total-time";
    case Setting::PerigeeFloor: return "--perigee-floor";
    case Setting::Burns: return "--burns";
    case Setting::ParkingApogee: return "--parking-apogee";
    case Setting::TimeSweep: return "--time-sweep";
    case Setting::SpecificImpulse: return "--isp";
    }
    return settingFieldName(setting);
}

// A symbol as the CLI spells it: ASCII, as core does ("V_inf", "lambda").
inline std::string cliSymbolName(Symbol symbol) { return symbolName(symbol); }

// Every reason a report prints: its amounts in the report's units, its settings as CLI options,
// its symbols in ASCII.
inline QString reasonText(const Reason& reason, UnitSystem units)
{
    return QString::fromStdString(reason.text(units, cliSettingName, cliSymbolName));
}

// An aligned text table: a header row, a rule, right-aligned cells.
class TextTable {
public:
    explicit TextTable(QStringList headers) : m_headers(std::move(headers)) {}
    void addRow(QStringList cells) { m_rows.push_back(std::move(cells)); }
    // Text columns (notes, reasons) read better left-aligned.
    void setLeftAligned(qsizetype column) { m_left.push_back(column); }
    bool empty() const { return m_rows.empty(); }
    QString render(const QString& indent = QStringLiteral("  ")) const
    {
        std::vector<qsizetype> widths(static_cast<std::size_t>(m_headers.size()), 0);
        auto widen = [&](const QStringList& row) {
            for (qsizetype i = 0; i < row.size() && i < m_headers.size(); ++i)
                widths[static_cast<std::size_t>(i)] = std::max(widths[static_cast<std::size_t>(i)], row[i].size());
        };
        widen(m_headers);
        for (const auto& row : m_rows)
            widen(row);
        auto line = [&](const QStringList& row) {
            QStringList cells;
            for (qsizetype i = 0; i < m_headers.size(); ++i) {
                const QString cell = i < row.size() ? row[i] : QString();
                const auto width = widths[static_cast<std::size_t>(i)];
                const bool left = std::find(m_left.begin(), m_left.end(), i) != m_left.end();
                cells << (left ? cell.leftJustified(width) : cell.rightJustified(width));
            }
            QString text = indent + cells.join(QStringLiteral("  "));
            while (text.endsWith(QLatin1Char(' ')))
                text.chop(1);
            return text + QLatin1Char('\n');
        };
        QString text = line(m_headers);
        QStringList rules;
        for (auto width : widths)
            rules << QString(width, QLatin1Char('-'));
        text += indent + rules.join(QStringLiteral("  ")) + QLatin1Char('\n');
        for (const auto& row : m_rows)
            text += line(row);
        return text;
    }

private:
    QStringList m_headers;
    std::vector<QStringList> m_rows;
    std::vector<qsizetype> m_left;
};

inline QByteArray csvLine(const QStringList& fields)
{
    QStringList quoted;
    for (const auto& field : fields) {
        if (field.contains(QLatin1Char(',')) || field.contains(QLatin1Char('"')) || field.contains(QLatin1Char('\n'))) {
            QString escaped = field;
            escaped.replace(QLatin1String("\""), QLatin1String("\"\""));
            quoted << QLatin1Char('"') + escaped + QLatin1Char('"');
        } else {
            quoted << field;
        }
    }
    return quoted.join(QLatin1Char(',')).toUtf8() + '\n';
}

// Suffix for CSV column names: "ft/s" -> "ft_s", "m^3/s^2" -> "m3_s2".
inline QString columnUnit(const QString& unit)
{
    QString text = unit;
    text.remove(QLatin1Char('^'));
    text.replace(QLatin1Char('/'), QLatin1Char('_'));
    return text;
}

} // namespace perigee::io::format
