#include "cli.h"

#include "arguments.h"
#include "command.h"
#include "help.h"
#include "options.h"

#include "perigee/base/error.h"
#include "perigee/io/reason_text.h"

#include <QCommandLineParser>

#ifndef PERIGEE_VERSION
#define PERIGEE_VERSION "unknown"
#endif

namespace perigee::cli {

namespace {

int fail(QTextStream& err, int code, const QString& message)
{
    err << kProgram << ": " << message << '\n';
    err.flush();
    return code;
}

int printText(QTextStream& out, const QString& text)
{
    out << text;
    out.flush();
    return ExitOk;
}

QString versionText() { return QStringLiteral("%1 %2\n").arg(QString::fromLatin1(kProgram), QStringLiteral(PERIGEE_VERSION)); }

QString parserError(const QCommandLineParser& parser)
{
    QString text = parser.errorText();
    while (text.endsWith(QLatin1Char('.')))
        text.chop(1);
    return text;
}

void configure(QCommandLineParser& parser)
{
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    parser.setOptionsAfterPositionalArgumentsMode(QCommandLineParser::ParseAsOptions);
}

// Every option any command knows, once: the first pass, which finds the command word.
void addEveryOption(QCommandLineParser& parser)
{
    parser.addOptions(globalOptions());
    QStringList known;
    for (const auto& command : commands())
        for (const auto& option : command.options)
            if (!known.contains(option.names().constFirst())) {
                known << option.names().constFirst();
                parser.addOption(option);
            }
}

// The command on its parsed options; every failure becomes its exit code and message.
int runCommand(const Command& command, QCommandLineParser& parser, QTextStream& out, QTextStream& err)
{
    Context context;
    context.parser = &parser;
    try {
        parseGlobals(context);
        if (context.problem.ellipticParking() && !command.ellipticRefusal.isEmpty())
            throw UsageError(QStringLiteral("%1 does not take --parking-apogee: %2").arg(command.name, command.ellipticRefusal));
        return command.handler(context, out, err);
    } catch (const UsageError& error) {
        return fail(err, ExitUsage, QString::fromStdString(error.what()));
    } catch (const NoAnswer& error) {
        return fail(err, ExitNoSchedule, QString::fromStdString(error.what()));
    } catch (const OutputError& error) {
        return fail(err, ExitFailure, QString::fromStdString(error.what()));
    } catch (const perigee::Error& error) {
        // A precondition core checks that the CLI did not: still the user's input, in the user's units.
        return fail(err, ExitUsage, io::reasonText(error.message(), context.units));
    } catch (const std::exception& error) {
        return fail(err, ExitFailure, QStringLiteral("internal error: %1").arg(QString::fromStdString(error.what())));
    }
}

// The first option given more than once ("--fw"), or empty: QCommandLineParser keeps the last
// value silently. optionNames() lists each occurrence under the name used.
QString repeatedOption(const QCommandLineParser& parser, const QList<QCommandLineOption>& options)
{
    const QStringList given = parser.optionNames();
    for (const QCommandLineOption& option : options) {
        qsizetype times = 0;
        for (const QString& name : option.names())
            times += given.count(name);
        if (times > 1)
            return (option.names().constLast().size() > 1 ? QStringLiteral("--") : QStringLiteral("-")) + option.names().constLast();
    }
    return {};
}

} // namespace

int runCli(const QStringList& arguments, QTextStream& out, QTextStream& err)
{
    const QString program = QString::fromLatin1(kProgram);
    const QStringList argv = QStringList{program} + arguments;

    QCommandLineParser first;
    configure(first);
    addEveryOption(first);
    if (!first.parse(argv))
        return fail(err, ExitUsage, parserError(first) + QStringLiteral(" (see '%1 --help')").arg(program));
    const QStringList positional = first.positionalArguments();
    if (positional.isEmpty()) {
        if (first.isSet(QStringLiteral("version")))
            return printText(out, versionText());
        if (first.isSet(QStringLiteral("help")))
            return printText(out, topHelp());
        return fail(err, ExitUsage, QStringLiteral("no command given: use one of %1 (see '%2 --help')").arg(commandNames(), program));
    }
    const Command* command = findCommand(positional.constFirst());
    if (!command)
        return fail(err, ExitUsage, QStringLiteral("'%1' is not a command: use one of %2").arg(positional.constFirst(), commandNames()));

    // Second pass: the global options and this command's own.
    QCommandLineParser parser;
    configure(parser);
    parser.setApplicationDescription(command->description);
    parser.addOptions(globalOptions());
    parser.addOptions(command->options);
    if (!parser.parse(argv))
        return fail(err, ExitUsage, parserError(parser) + QStringLiteral(" for %1 (see '%2 %1 --help')").arg(command->name, program));
    if (parser.isSet(QStringLiteral("help")))
        return printText(out, commandHelp(*command));
    if (parser.isSet(QStringLiteral("version")))
        return printText(out, versionText());
    if (parser.positionalArguments().size() > 1)
        return fail(err, ExitUsage,
                    QStringLiteral("unexpected argument '%1' after '%2'").arg(parser.positionalArguments().at(1), command->name));
    if (const QString repeated = repeatedOption(parser, globalOptions() + command->options); !repeated.isEmpty())
        return fail(err, ExitUsage, QStringLiteral("%1 given twice: give it once (see '%2 %3 --help')").arg(repeated, program, command->name));
    return runCommand(*command, parser, out, err);
}

} // namespace perigee::cli
