#pragma once

#include <QStringList>
#include <QTextStream>

// perigee-cli as a library: the executable's main() and the tests both call runCli, so the
// whole command line is exercised in-process.
namespace perigee::cli {

// Exit codes of perigee-cli.
enum ExitCode : int {
    ExitOk = 0,
    ExitFailure = 1,     // an output file could not be written, or an internal error
    ExitUsage = 2,       // bad or missing option: the message names it and its valid range
    ExitNoSchedule = 3,  // the request is valid but no schedule (or burn) exists: the reason
};

// Runs one command line. `arguments` excludes the program name, e.g.
// {"--units", "thesis", "schedule", "--vinf", "5000", "--burns", "5"}. Results go to `out`,
// messages to `err`. Returns the exit code.
int runCli(const QStringList& arguments, QTextStream& out, QTextStream& err);

} // namespace perigee::cli
