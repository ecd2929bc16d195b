#include "help.h"

#include "options.h"

#include "perigee/io/report.h"

#include <QCommandLineParser>

namespace perigee::cli {

namespace {

// The option list of QCommandLineParser's help, without its "Usage:" header.
QString optionsText(const QList<QCommandLineOption>& options)
{
    QCommandLineParser parser;
    parser.addOptions(options);
    QString text = parser.helpText();
    const qsizetype at = text.indexOf(QStringLiteral("Options:\n"));
    return at >= 0 ? text.mid(at + 9) : text;
}

QString exitCodesText()
{
    return QStringLiteral("Exit codes: 0 success; 1 an output file could not be written; 2 usage error (bad or missing "
                          "option); 3 no schedule (or no burn) exists for valid inputs, with the reason.\n");
}

} // namespace

QString topHelp()
{
    QString text = QStringLiteral("Usage: %1 [global options] COMMAND [options]\n\n").arg(QString::fromLatin1(kProgram));
    text += QStringLiteral("Optimal N-burn perigee-propulsion escape (Singleton 1971) and Copps time-to-go (1965).\n"
                           "All options are optional unless a command says so; the default case is Singleton's Appendix B "
                           "in the chosen units.\n\nCommands:\n");
    for (const auto& command : commands())
        text += QStringLiteral("  %1  %2\n").arg(command.name.leftJustified(9), command.summary);
    text += QStringLiteral("\nGlobal options:\n") + optionsText(globalOptions());
    text += QStringLiteral("\nJSON keys of every command (tgo: no problem): %1\n").arg(io::commonJsonKeys());
    text += QStringLiteral("\nRun '%1 COMMAND --help' for a command's options and JSON keys.\n").arg(QString::fromLatin1(kProgram));
    text += exitCodesText();
    return text;
}

QString commandHelp(const Command& command)
{
    QString text = QStringLiteral("Usage: %1 [global options] %2 [options]\n\n").arg(QString::fromLatin1(kProgram), command.name);
    text += command.description + QLatin1Char('\n');
    if (const QString keys = io::jsonKeys(command.name); !keys.isEmpty())
        text += QStringLiteral("\nJSON keys (besides the common ones of '%1 --help'): %2\n").arg(QString::fromLatin1(kProgram), keys);
    text += QStringLiteral("\nOptions of %1:\n").arg(command.name);
    text += optionsText(command.options);
    text += QStringLiteral("\nGlobal options:\n") + optionsText(globalOptions());
    text += QLatin1Char('\n') + exitCodesText();
    return text;
}

} // namespace perigee::cli
