#include "perigee/base/reason.h"

#include <cmath>
#include <cstdio>

namespace perigee {

const char* settingFieldName(Setting setting)
{
    switch (setting) {
    case Setting::MaxEvaluations: return "maxFunctionEvaluations";
    case Setting::SteeringOrder: return "steeringOrder";
    case Setting::DesignSchedule: return "schedule = Design";
    case Setting::MaxApogee: return "maxApogeeAltitude";
    case Setting::MaxTotalTime: return "maxTotalTime";
    case Setting::MaxBurnTime: return "maxBurnTime";
    case Setting::TotalTime: return "totalTime";
    case Setting::PerigeeFloor: return "perigeeFloorAltitude";
    case Setting::Burns: return "burns";
    case Setting::ParkingApogee: return "parkingApogeeRadius";
    case Setting::TimeSweep: return "times";
    case Setting::SpecificImpulse: return "specificImpulse";
    }
    return "";
}

const char* symbolName(Symbol symbol)
{
    switch (symbol) {
    case Symbol::Vinf: return "V_inf";
    case Symbol::Lambda: return "lambda";
    }
    return "";
}

Reason::Reason(std::string text)
{
    if (!text.empty())
        m_parts.emplace_back(std::move(text));
}

Reason::Reason(const char* text) : Reason(std::string(text)) {}

Reason::Reason(Amount amount) { m_parts.emplace_back(amount); }

Reason::Reason(Setting setting) { m_parts.emplace_back(setting); }

Reason::Reason(Symbol symbol) { m_parts.emplace_back(symbol); }

Reason& Reason::operator+=(const Reason& other)
{
    for (const Part& part : other.m_parts) {
        // Adjacent texts are joined, so a reason built piece by piece equals one built at once.
        if (!m_parts.empty() && std::holds_alternative<std::string>(m_parts.back()) && std::holds_alternative<std::string>(part))
            std::get<std::string>(m_parts.back()) += std::get<std::string>(part);
        else
            m_parts.push_back(part);
    }
    return *this;
}

std::string amountText(const Amount& amount, UnitSystem units)
{
    const double shown = toDisplay(units, amount.quantity, amount.si);
    char buf[64];
    std::snprintf(buf, sizeof buf, amount.notation == Amount::Notation::Decimals ? "%.*f" : "%.*g", amount.digits, shown);
    std::string text = buf;
    if (const char* unit = unitName(units, amount.quantity); amount.withUnit && *unit)
        text += std::string(" ") + unit;
    return text;
}

std::string Reason::text(UnitSystem units, const SettingNames& names, const SymbolNames& symbols) const
{
    std::string out;
    for (const Part& part : m_parts) {
        if (const auto* s = std::get_if<std::string>(&part))
            out += *s;
        else if (const auto* a = std::get_if<Amount>(&part))
            out += amountText(*a, units);
        else if (const auto* setting = std::get_if<Setting>(&part))
            out += names(*setting);
        else
            out += symbols ? symbols(std::get<Symbol>(part)) : symbolName(std::get<Symbol>(part));
    }
    return out;
}

std::string Reason::text(UnitSystem units) const
{
    return text(units, [](Setting s) { return std::string(settingFieldName(s)); });
}

Reason evaluationBudgetReason(const char* spender, long long maxEvaluations, bool namesSetting)
{
    Reason reason = spender + Reason(" used its budget of ") + count(maxEvaluations) + " right-hand-side evaluations";
    if (namesSetting)
        reason += " (" + Reason(Setting::MaxEvaluations) + ")";
    return reason;
}

} // namespace perigee
