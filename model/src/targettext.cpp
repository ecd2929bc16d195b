#include "perigee/model/targettext.h"

#include <cmath>

namespace perigee::model {

namespace {
QString number(double value, int precision)
{
    if (!std::isfinite(value))
        return QStringLiteral("-");
    if (std::fabs(value) >= 1000.0 && std::fabs(value) < 1.0e12)
        return QString::number(value, 'f', 0);
    return QString::number(value, 'g', precision);
}

QString distance(double si, UnitSystem units)
{
    return number(toDisplay(units, Quantity::Distance, si), 5) + QLatin1Char(' ') + QString::fromLatin1(unitName(units, Quantity::Distance));
}
} // namespace

QString c3UnitText(UnitSystem units)
{
    return units == UnitSystem::SI ? QStringLiteral("km\u00B2/s\u00B2") : QStringLiteral("ft\u00B2/s\u00B2");
}

QString targetValueText(const EscapeProblem& problem, const Target& target, io::TargetKind kind, UnitSystem units)
{
    switch (kind) {
    case io::TargetKind::Vinf:
        return number(toDisplay(units, Quantity::Speed, target.vinf().value_or(0.0)), 5) + QLatin1Char(' ')
            + QString::fromLatin1(unitName(units, Quantity::Speed));
    case io::TargetKind::C3:
        return number(toDisplay(units, Quantity::C3, target.c3()), 4) + QLatin1Char(' ') + c3UnitText(units);
    case io::TargetKind::Apogee:
        if (const auto orbit = finalOrbit(problem, target))
            return distance(orbit->apogeeRadius - problem.bodyRadius, units);
        return QStringLiteral("escape");
    }
    return {};
}

QString targetDescription(const EscapeProblem& problem, const Target& target, io::TargetKind kind, UnitSystem units)
{
    const QString value = targetValueText(problem, target, kind, units);
    switch (kind) {
    case io::TargetKind::Vinf: return QStringLiteral("V\u221E = ") + value;
    case io::TargetKind::C3: return QStringLiteral("C3 = ") + value;
    case io::TargetKind::Apogee: return QStringLiteral("apogee ") + value;
    }
    return value;
}

QString targetTitle(const EscapeProblem& problem, double c3, UnitSystem units)
{
    const Target target = Target::fromC3(c3);
    if (!target.isBound())
        return targetDescription(problem, target, io::TargetKind::Vinf, units);
    return targetDescription(problem, target, io::TargetKind::C3, units) + QStringLiteral(", ")
        + targetDescription(problem, target, io::TargetKind::Apogee, units);
}

} // namespace perigee::model
