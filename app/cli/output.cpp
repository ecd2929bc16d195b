#include "output.h"

#include "cli.h"
#include "options.h"

#include "perigee/io/reason_text.h"

#include <QSaveFile>

namespace perigee::cli {

namespace {

QString statusWord(Status status)
{
    switch (status) {
    case Status::OutOfRange: return QStringLiteral("out of range");
    case Status::Infeasible: return QStringLiteral("infeasible");
    case Status::NotConverged: return QStringLiteral("not converged");
    case Status::NoSolution: return QStringLiteral("no solution");
    case Status::Ok: return QStringLiteral("ok");
    }
    return {};
}

} // namespace

void print(const Context& context, QTextStream& out, const Renderers& renderers)
{
    switch (context.format) {
    case io::ReportFormat::Json: out << QString::fromUtf8(renderers.json()); break;
    case io::ReportFormat::Csv: out << QString::fromUtf8(renderers.csv()); break;
    case io::ReportFormat::Table: out << renderers.table(); break;
    }
    out.flush();
}

QString reasonText(const Context& context, Status status, const Reason& reason)
{
    return reason.empty() ? statusWord(status) : io::reasonText(reason, context.units);
}

int reportNoAnswer(const Context& context, QTextStream& err, const QString& command, Status status, const Reason& reason)
{
    err << kProgram << ": " << command << ": " << reasonText(context, status, reason) << '\n';
    err.flush();
    return ExitNoSchedule;
}

void writeFile(const QString& path, const QByteArray& data, const char* what)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(data) != data.size() || !file.commit())
        throw OutputError(QStringLiteral("cannot write the %1 file '%2': %3").arg(QString::fromLatin1(what), path, file.errorString()));
}

} // namespace perigee::cli
