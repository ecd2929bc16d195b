#include "cli.h"
#include "command.h"
#include "commands/schedule.h"
#include "options.h"
#include "output.h"

#include "perigee/base/limits.h"

#include <QStringList>

#include <algorithm>
#include <vector>

namespace perigee::cli {

namespace {

// --steering LAW or all (the three laws in the order of the report); primer by default.
std::vector<SteeringLaw> parseLaws(const Context& context)
{
    if (!context.has("steering"))
        return {SteeringLaw::Primer};
    if (context.text("steering").compare(QLatin1String("all"), Qt::CaseInsensitive) == 0)
        return {SteeringLaw::Primer, SteeringLaw::Tangent, SteeringLaw::Inertial};
    return {parseSteering(context, QStringLiteral("primer, tangent, inertial or all"))};
}

PropagationOptions parsePropagationOptions(const Context& context)
{
    PropagationOptions options;
    parseIntegration(context, options.relativeTolerance, options.maxFunctionEvaluations);
    return options;
}

int runVerify(const Context& context, QTextStream& out, QTextStream& /*err*/)
{
    const QString command = QStringLiteral("verify");
    const Target target = parseTarget(context, command);
    const int burns = parseBurns(context, command);
    const std::vector<SteeringLaw> laws = parseLaws(context);
    PropagationOptions options = parsePropagationOptions(context);
    const bool wantTrajectory = context.has("trajectory");
    if (wantTrajectory && context.text("trajectory").isEmpty())
        throw UsageError(QStringLiteral("--trajectory needs a file name"));

    const ScheduleResult scheduleResult = solveSchedule(context, target, burns);
    const Schedule& schedule = *scheduleResult.schedule;

    std::vector<VerificationResult> results;
    QByteArray trajectory = io::trajectoryCsvHeader(context.units);
    for (SteeringLaw law : laws) {
        options.steering = law;
        TrajectoryObserver observer;
        if (wantTrajectory)
            observer = [&trajectory, law, &context](const TrajectorySample& sample) {
                trajectory += io::trajectoryCsvRow(law, sample, context.units);
            };
        results.push_back(verifySchedule(context.problem, schedule, target, options, observer));
    }
    if (wantTrajectory)
        writeFile(context.text("trajectory"), trajectory, "trajectory");
    print(context, out,
         {[&] { return io::jsonText(io::verifyJson(context.problem, schedule, results, context.units)); },
          [&] { return io::verifyCsvText(context.problem, schedule, results, context.units); },
          [&] { return io::verifyTable(context.problem, schedule, results, context.units); }});
    const bool anyOk = std::any_of(results.begin(), results.end(), [](const VerificationResult& r) { return r.ok(); });
    if (!anyOk) {
        QStringList reasons;
        for (const auto& r : results)
            reasons << QStringLiteral("%1: %2").arg(QString::fromLatin1(steeringLawName(r.steering)), reasonText(context, r.status, r.reason));
        throw NoAnswer(QStringLiteral("no integrated trajectory reached the target: %1").arg(reasons.join(QStringLiteral("; "))));
    }
    return ExitOk;
}

} // namespace

Command verifyCommand()
{
    return {QStringLiteral("verify"), QStringLiteral("integrate the finite-burn trajectory of a schedule"),
            QStringLiteral("Integrates the finite-burn trajectory of the schedule and compares its gravity loss with "
                           "Robbins' prediction, per burn and in total."),
            targetOptions() +
                QList<QCommandLineOption>{
                    burnsOption(), lambdaOption(),
                    transferTimeOption(QStringLiteral("Required total coast time T_s, hours (excludes --lambda).")),
                    steeringOption(QStringLiteral("primer (default), tangent, inertial or all")),
                    toleranceOption(QStringLiteral("Integrator relative tolerance"), PropagationOptions{}.relativeTolerance),
                    evaluationBudgetOption(QStringLiteral("steering law"), QStringLiteral("the integration"),
                                           static_cast<double>(limits::minFunctionEvaluations),
                                           static_cast<double>(limits::maxFunctionEvaluations),
                                           static_cast<double>(PropagationOptions{}.maxFunctionEvaluations)),
                    valueOption(QStringLiteral("trajectory"),
                                QStringLiteral("Write the sampled trajectory as CSV: steering, t, position, velocity, mass, "
                                               "thrusting, in the chosen units."),
                                QStringLiteral("FILE.csv"))},
            &runVerify, {}};
}

} // namespace perigee::cli
