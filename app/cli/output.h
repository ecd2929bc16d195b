#pragma once

// What a command prints: one report in the chosen format, a reason in the user's units, an
// extra file written atomically.

#include "arguments.h"

#include "perigee/base/outcome.h"
#include "perigee/base/reason.h"

#include <QByteArray>
#include <QString>
#include <QTextStream>

#include <functional>

namespace perigee::cli {

// One report, rendered only in the format asked for.
struct Renderers {
    std::function<QByteArray()> json;
    std::function<QByteArray()> csv;
    std::function<QString()> table;
};

void print(const Context& context, QTextStream& out, const Renderers& renderers);

// The reason in the user's units, or the status's word when core gave none.
QString reasonText(const Context& context, Status status, const Reason& reason);

// "perigee-cli: COMMAND: reason" on err; returns ExitNoSchedule.
int reportNoAnswer(const Context& context, QTextStream& err, const QString& command, Status status, const Reason& reason);

// Writes `data` to `path` atomically (QSaveFile); OutputError names `what` and the path.
void writeFile(const QString& path, const QByteArray& data, const char* what);

} // namespace perigee::cli
