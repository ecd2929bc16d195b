#pragma once

// The one reader of the thesis tables in tests/data (PERIGEE_TEST_DATA, defined for every test
// by perigee_add_test): comma-separated, '#' comments, first non-comment line the header.
// Values are kept as printed, so that a test can derive its tolerance from the printed
// precision. Needs Qt Core and Qt Test (every test links both).

#include <QFile>
#include <QString>
#include <QStringList>
#include <QTextStream>
#include <QtTest>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace thesis {

struct Table {
    QStringList header;
    std::vector<std::map<QString, QString>> rows;
    // The rows whose `column` reads as the number `value` ("-5000" and "-5000.0" alike).
    std::vector<std::map<QString, QString>> rowsWhere(const QString& column, double value) const
    {
        std::vector<std::map<QString, QString>> out;
        for (const auto& row : rows) {
            const auto cell = row.find(column);
            if (cell != row.end() && cell->second.toDouble() == value)
                out.push_back(row);
        }
        return out;
    }
};

inline Table readTable(const char* fileName)
{
    Table t;
    QFile file(QStringLiteral(PERIGEE_TEST_DATA "/") + QString::fromLatin1(fileName));
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        qWarning("cannot open %s", qPrintable(file.fileName()));
        return t;
    }
    QTextStream in(&file);
    while (!in.atEnd()) {
        const QString line = in.readLine().trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        const QStringList cells = line.split(QLatin1Char(','));
        if (t.header.isEmpty()) {
            t.header = cells;
            continue;
        }
        std::map<QString, QString> row;
        for (int i = 0; i < t.header.size(); ++i)
            row[t.header[i]] = i < cells.size() ? cells[i].trimmed() : QString();
        t.rows.push_back(row);
    }
    return t;
}

inline double number(const QString& text)
{
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok)
        qWarning("not a number: '%s'", qPrintable(text));
    return v;
}

// One unit in the last printed digit: "837.6" -> 0.1, "2.561e4" -> 10, "10953" -> 1, and an
// integer's trailing zeros are taken as not significant ("25700" -> 100, "20980" -> 10),
// the safe reading of a number printed without its precision.
inline double lastDigitUnit(const QString& printed)
{
    QString mantissa = printed;
    int exponent = 0;
    const auto e = printed.indexOf(QLatin1Char('e'), 0, Qt::CaseInsensitive);
    if (e >= 0) {
        mantissa = printed.left(e);
        exponent = printed.mid(e + 1).toInt();
    }
    const auto dot = mantissa.indexOf(QLatin1Char('.'));
    if (dot >= 0)
        return std::pow(10.0, static_cast<double>(exponent - (mantissa.size() - dot - 1)));
    int zeros = 0;
    for (auto i = mantissa.size() - 1; i > 0 && mantissa[i] == QLatin1Char('0'); --i)
        ++zeros;
    return std::pow(10.0, exponent + zeros);
}

} // namespace thesis

// The thesis prints its numbers rounded or sometimes truncated (22.987 h as 22.98): the value the
// equations give lies within one unit of the last printed digit of the printed value.
#define PERIGEE_COMPARE_PRINTED(computed, printedText)                                                            \
    do {                                                                                                          \
        const double perigeePrinted_ = thesis::number(printedText);                                               \
        const double perigeeUnit_ = thesis::lastDigitUnit(printedText);                                           \
        const double perigeeComputed_ = (computed);                                                               \
        QVERIFY2(std::abs(perigeeComputed_ - perigeePrinted_) <= perigeeUnit_ * (1.0 + 1e-9),                       \
                 qPrintable(QStringLiteral("%1 = %2, printed %3 (tolerance one unit of the last digit, %4)")       \
                                .arg(QStringLiteral(#computed))                                                   \
                                .arg(perigeeComputed_, 0, 'g', 10)                                                \
                                .arg(printedText)                                                                 \
                                .arg(perigeeUnit_)));                                                             \
    } while (false)
