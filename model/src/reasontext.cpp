#include "perigee/model/reasontext.h"

#include "perigee/io/reason_text.h"

#include <QCoreApplication>

namespace perigee::model {

namespace {

std::string settingName(Setting setting)
{
    switch (setting) {
    case Setting::DesignSchedule:
        return QCoreApplication::translate("perigee::widgets::DeparturePanel", "Schedule: Design engine").toStdString();
    case Setting::ParkingApogee:
        return QCoreApplication::translate("perigee::widgets::ParameterPanel", "Parking apogee altitude").toStdString();
    case Setting::Burns:
        return QCoreApplication::translate("perigee::widgets::ParameterPanel", "Burns N").toStdString();
    case Setting::SpecificImpulse:
        return QCoreApplication::translate("perigee::widgets::ParameterPanel", "Specific impulse Isp").toStdString();
    case Setting::MaxEvaluations:
    case Setting::SteeringOrder:
    case Setting::MaxApogee:
    case Setting::MaxTotalTime:
    case Setting::MaxBurnTime:
    case Setting::TotalTime:
    case Setting::PerigeeFloor:
    case Setting::TimeSweep:
        break;
    }
    return io::reasonText(Reason(setting), UnitSystem::SI).toStdString();
}

std::string symbolText(Symbol symbol)
{
    switch (symbol) {
    case Symbol::Vinf: return "V\u221E";
    case Symbol::Lambda: return "\u03BB";
    }
    return symbolName(symbol);
}

} // namespace

QString reasonText(const Reason& reason, UnitSystem units)
{
    return QString::fromStdString(reason.text(units, settingName, symbolText));
}

QString reasonTextWithinTransferTime(const Reason& reason, UnitSystem units)
{
    const auto name = [](Setting setting) {
        if (setting == Setting::MaxTotalTime)
            return QCoreApplication::translate("perigee::widgets::ParameterPanel", "Required transfer time T_s").toStdString();
        return settingName(setting);
    };
    return QString::fromStdString(reason.text(units, name, symbolText));
}

} // namespace perigee::model
