#pragma once

#include "perigee/base/units.h"

#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace perigee {

// A user-settable option that a reason points the user at. Core does not spell it: each edge
// names it its own way (the CLI by its option, the GUI by its control).
enum class Setting {
    MaxEvaluations, // the integration's budget of right-hand-side evaluations
    SteeringOrder,  // the degree of the design's pitch polynomials
    DesignSchedule, // a departure flown on the design engine's burns
    MaxApogee,      // the design's cap on the apogee between burns
    MaxTotalTime,   // the design's upper bound on the total time
    MaxBurnTime,    // the design's cap on each burn's duration
    TotalTime,      // the design's required total time
    PerigeeFloor,   // the design's lowest osculating perigee
    Burns,          // the burn count N
    ParkingApogee,  // the elliptic parking orbit's apogee
    TimeSweep,      // the total times a design tradeoff sweeps
    SpecificImpulse, // the engine's specific impulse Isp
};

// Core's own name of a setting: its options field, e.g. "maxFunctionEvaluations".
const char* settingFieldName(Setting setting);

// A quantity's symbol quoted in a reason or a range message. Core spells it in ASCII; each edge
// writes it its own way (the CLI as core does, the GUI in Unicode: V∞, λ).
enum class Symbol {
    Vinf,   // the hyperbolic excess speed V_inf
    Lambda, // Singleton's time multiplier lambda (3.2-19)
};

// Core's ASCII spelling: "V_inf", "lambda".
const char* symbolName(Symbol symbol);

// A physical amount quoted in a reason: its SI value, what it measures, and its precision in
// either unit system (the same count, so the two systems show the same resolution relative to
// the value).
struct Amount {
    enum class Notation { Decimals, Significant };
    double si = 0.0;
    Quantity quantity = Quantity::Speed;
    Notation notation = Notation::Decimals;
    int digits = 1;
    bool withUnit = true; // false for the lower end of a range, "from 100.0 to 200.0 m/s"
    bool operator==(const Amount&) const = default;
};

// "1524.0 m/s" | "5000.0 ft/s"
inline Amount decimals(double si, Quantity quantity, int digits) { return {si, quantity, Amount::Notation::Decimals, digits}; }
// "-1.671 km^2/s^2" | "-1.799e+07 ft^2/s^2"
inline Amount significant(double si, Quantity quantity, int digits)
{
    return {si, quantity, Amount::Notation::Significant, digits};
}
// A count or a ratio, no unit: "%.0f" of a whole number is the number.
inline Amount count(long long n) { return {static_cast<double>(n), Quantity::Dimensionless, Amount::Notation::Decimals, 0, false}; }
// "%.*g" of a pure number (a residual, a ratio).
inline Amount ratio(double value, int digits)
{
    return {value, Quantity::Dimensionless, Amount::Notation::Significant, digits, false};
}
// The amount's number alone.
inline Amount bare(Amount amount)
{
    amount.withUnit = false;
    return amount;
}

// The plain-English explanation of an outcome (infeasible, out of range, not converged): text
// in pieces, some of them amounts in SI and settings, so the edge renders it in the user's
// units and names settings as the user knows them. Pieces rather than a template with
// placeholders: a reason quoting another (or an exception's text, which may hold any character)
// composes by concatenation and keeps the other's amounts.
class Reason {
public:
    using Part = std::variant<std::string, Amount, Setting, Symbol>;
    using SettingNames = std::function<std::string(Setting)>;
    using SymbolNames = std::function<std::string(Symbol)>;

    Reason() = default;
    Reason(std::string text); // NOLINT(google-explicit-constructor): most reasons are plain text
    Reason(const char* text); // NOLINT(google-explicit-constructor)
    Reason(Amount amount);    // NOLINT(google-explicit-constructor)
    Reason(Setting setting);  // NOLINT(google-explicit-constructor)
    Reason(Symbol symbol);    // NOLINT(google-explicit-constructor)

    bool empty() const { return m_parts.empty(); }
    void clear() { m_parts.clear(); }
    const std::vector<Part>& parts() const { return m_parts; }

    Reason& operator+=(const Reason& other);
    friend Reason operator+(Reason a, const Reason& b)
    {
        a += b;
        return a;
    }
    bool operator==(const Reason&) const = default;

    // The text with each amount in `units`, each setting as `names` calls it and each symbol as
    // `symbols` writes it (core's ASCII, symbolName, when none is given).
    std::string text(UnitSystem units, const SettingNames& names, const SymbolNames& symbols = {}) const;
    // Settings by their core field names (settingFieldName): for core's own use and tests.
    std::string text(UnitSystem units = UnitSystem::SI) const;

private:
    std::vector<Part> m_parts;
};

// An amount as text in `units`, with its unit name unless it is bare or has none.
std::string amountText(const Amount& amount, UnitSystem units);

// The one reason for a run stopped by its evaluation budget: "<spender> used its budget of
// <maxEvaluations> right-hand-side evaluations (<Setting::MaxEvaluations>)", where spender is
// "the integration" or "the design"; without the setting when the caller names it itself.
Reason evaluationBudgetReason(const char* spender, long long maxEvaluations, bool namesSetting = true);

} // namespace perigee
