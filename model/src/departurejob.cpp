#include "perigee/model/departurejob.h"

#include "perigee/error.h"
#include "perigee/gravity.h"

#include <QObject>

namespace perigee::model {

DepartureAnswer aimForSettings(const EscapeProblem& problem, const std::string& bodyKey, const DepartureSettings& s)
{
    DepartureAnswer answer;
    DepartureOptions options;
    options.schedule = s.schedule;
    const Oblateness* model = findOblateness(bodyKey);
    if (s.j2 && model) {
        options.j2 = model->j2;
        options.j2ReferenceRadius = model->referenceRadius;
        answer.j2Text = QObject::tr("J2 = %1 (%2)").arg(model->j2, 0, 'g', 9).arg(QString::fromStdString(model->source));
    } else {
        answer.j2Text = s.j2 ? QObject::tr("this body has no J2 model: point mass") : QObject::tr("J2 off: point mass");
    }
    try {
        answer.aim = aimDeparture(problem, s.burns, {s.c3, s.rightAscension, s.declination}, s.inclination, options);
    } catch (const Error& e) {
        answer.error = QString::fromStdString(e.what());
    }
    return answer;
}

} // namespace perigee::model
