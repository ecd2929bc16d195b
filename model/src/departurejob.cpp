#include "perigee/model/departurejob.h"

#include "perigee/base/error.h"
#include "perigee/io/j2_model.h"

#include <QObject>

namespace perigee::model {

DepartureAnswer aimForSettings(const EscapeProblem& problem, const std::string& bodyKey, const Target& target, int burns,
                               const DepartureSettings& s)
{
    DepartureAnswer answer;
    DepartureOptions options;
    options.schedule = s.schedule;
    const io::J2Model j2 = io::resolveJ2(bodyKey, s.j2 ? io::J2Choice::bodyModel() : io::J2Choice::off());
    options.j2 = j2.j2;
    options.j2ReferenceRadius = j2.referenceRadius;
    if (j2.source == io::J2Source::BodyModel) {
        answer.j2Text = QObject::tr("J2 = %1 (%2)").arg(j2.j2, 0, 'g', 9).arg(QString::fromStdString(j2.bodyModel->source));
    } else {
        answer.j2Text = s.j2 ? QObject::tr("this body has no J2 model: point mass") : QObject::tr("J2 off: point mass");
    }
    answer.problem = problem;
    answer.bodyKey = bodyKey;
    answer.options = options;
    try {
        answer.aim = aimDeparture(problem, burns, {target, s.rightAscension, s.declination}, s.inclination, options);
    } catch (const Error& e) {
        answer.error = e.message();
    }
    return answer;
}

double departureDeltaV(const DepartureFlight& flight)
{
    double sum = 0.0;
    for (const DepartureBurn& b : flight.burns)
        sum += b.impulse;
    return sum;
}

std::optional<BranchSaving> branchSaving(const DepartureAim& aim)
{
    const AimedDeparture* cheapest = cheapestSolution(aim);
    if (!cheapest)
        return std::nullopt;
    for (const AimedDeparture& other : aim.solutions)
        if (&other != cheapest && other.ok())
            return BranchSaving{cheapest->branch, other.branch, other.flight.integratedLoss - cheapest->flight.integratedLoss};
    return std::nullopt;
}

} // namespace perigee::model
