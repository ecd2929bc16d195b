#include "perigee/model/reasontext.h"

#include "perigee/io/reason_text.h"

#include <QCoreApplication>

namespace perigee::model {

QString reasonText(const Reason& reason, UnitSystem units)
{
    auto name = [](Setting setting) -> std::string {
        switch (setting) {
        case Setting::DesignSchedule:
            return QCoreApplication::translate("perigee::widgets::DeparturePanel", "Schedule: Design engine").toStdString();
        case Setting::MaxEvaluations:
        case Setting::SteeringOrder:
            break;
        }
        return io::reasonText(Reason(setting), UnitSystem::SI).toStdString();
    };
    return QString::fromStdString(reason.text(units, name));
}

} // namespace perigee::model
