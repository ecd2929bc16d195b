#include "perigee/model/trajectoryexport.h"

#include "perigee/base/error.h"
#include "perigee/departure/ephemeris.h"
#include "perigee/design/ephemeris.h"

#include <QObject>

namespace perigee::model {

namespace {

const char* const kCustomBody = "custom";

} // namespace

QDateTime defaultOemEpoch() { return *io::parseUtcEpoch(QString::fromLatin1(io::defaultOemEpoch)); }

QString designOemProblem(const std::string& bodyKey, const DesignResult* design)
{
    if (bodyKey == kCustomBody)
        return QObject::tr("A custom body has no CCSDS centre name: choose a body to export the trajectory.");
    if (!design)
        return QObject::tr("No design of the shown N yet: design it in Loss against N.");
    if (!design->ok())
        return QObject::tr("The shown N has no design to export.");
    return {};
}

io::OemMessage designOem(const EscapeProblem& problem, const std::string& bodyKey, const DesignResult& design,
                         const DesignOptions& options, const QDateTime& epoch)
{
    if (const QString why = designOemProblem(bodyKey, &design); !why.isEmpty())
        throw Error(why.toStdString());
    return io::oemMessage(QStringLiteral("DESIGN"), design.burnCount, {}, *io::oemFrame(bodyKey, true), epoch,
                          designedSegments(problem, design, options));
}

QString departureOemProblem(const DepartureAnswer* answer)
{
    if (!answer)
        return QObject::tr("The departure is not aimed yet.");
    if (!io::oemFrame(answer->bodyKey, false))
        return QObject::tr("This body's equatorial frame has no CCSDS name: a departure is exported about Earth or Mars.");
    if (!answer->error.empty() || !cheapestSolution(answer->aim))
        return QObject::tr("The departure has no flown solution to export.");
    return {};
}

io::OemMessage departureOem(const DepartureAnswer& answer, const QDateTime& epoch)
{
    if (const QString why = departureOemProblem(&answer); !why.isEmpty())
        throw Error(why.toStdString());
    const AimedDeparture& chosen = *cheapestSolution(answer.aim);
    const QString branch = QString::fromLatin1(departureBranchName(chosen.branch)).toUpper();
    return io::oemMessage(QStringLiteral("DEPART"), static_cast<int>(chosen.flight.burns.size()), branch,
                          *io::oemFrame(answer.bodyKey, false), epoch,
                          departureSegments(answer.problem, answer.aim, chosen, answer.options));
}

} // namespace perigee::model
