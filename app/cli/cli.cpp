#include "cli.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"
#include "perigee/design/design.h"
#include "perigee/io/departure_report.h"
#include "perigee/io/design_report.h"
#include "perigee/io/families_report.h"
#include "perigee/io/reason_text.h"
#include "perigee/io/report.h"
#include "perigee/singleton/families.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QRegularExpression>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>

#ifndef PERIGEE_VERSION
#define PERIGEE_VERSION "unknown"
#endif

namespace perigee::cli {

namespace {

constexpr auto kProgram = "perigee-cli";

// A usage error (exit 2): the message names the option and its valid range.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const QString& message) : std::runtime_error(message.toStdString()) {}
};

// Valid, but no answer exists (exit 3): the message says why.
class NoAnswer : public std::runtime_error {
public:
    explicit NoAnswer(const QString& message) : std::runtime_error(message.toStdString()) {}
};

// An output file could not be written (exit 1).
class OutputError : public std::runtime_error {
public:
    explicit OutputError(const QString& message) : std::runtime_error(message.toStdString()) {}
};

// CLI ranges not already fixed by core's perigee::limits (SI).
constexpr int kMaxPoints = 10000;
// tradeoff: points over all curves. A million-point JSON document is gigabytes in memory;
// 50 000 is 40 curves of 1250 points, far more than a figure or a fit needs.
constexpr int kMaxTotalPoints = 50000;
constexpr int kDefaultPoints = 100;
constexpr int kMaxFamilySeries = 20;          // families --vinfs: more series than a figure can tell apart

QString num(double value) { return QString::number(value, 'g', 6); }

// ---- the options ----------------------------------------------------------------------------

QCommandLineOption valueOption(const QString& name, const QString& description, const QString& valueName)
{
    return QCommandLineOption(QStringList{name}, description, valueName);
}

// --max-evaluations: the budget of right-hand-side evaluations per `per` (a steering law, a
// flight, a design), past which `stopping` stops as not converged.
QCommandLineOption evaluationBudgetOption(const QString& per, const QString& stopping, double lo, double hi, double fallback)
{
    return valueOption(QStringLiteral("max-evaluations"),
                       QStringLiteral("Budget of right-hand-side evaluations per %1, %2 to %3. Default %4; past it %5 "
                                      "stops as not converged.")
                           .arg(per, num(lo), num(hi), num(fallback), stopping),
                       QStringLiteral("N"));
}

QString bodyKeys()
{
    QStringList keys;
    for (const auto& body : centralBodies())
        keys << QString::fromStdString(body.key);
    return keys.join(QStringLiteral(", "));
}

QList<QCommandLineOption> globalOptions()
{
    return {
        valueOption(QStringLiteral("units"),
                    QStringLiteral("Unit system: si (m/s, km, lambda in m; default) or thesis (ft/s, statute mi, lambda in ft). "
                                   "Times are always s or h."),
                    QStringLiteral("si|thesis")),
        valueOption(QStringLiteral("format"), QStringLiteral("Output: table (default), json or csv."),
                    QStringLiteral("table|json|csv")),
        valueOption(QStringLiteral("body"),
                    QStringLiteral("Central-body preset: %1. Default thesis-earth (Singleton Appendix B).").arg(bodyKeys()),
                    QStringLiteral("NAME")),
        valueOption(QStringLiteral("mu"),
                    QStringLiteral("Gravitational parameter, m^3/s^2 (si) or ft^3/s^2 (thesis). Default: the body's."),
                    QStringLiteral("X")),
        valueOption(QStringLiteral("altitude"),
                    QStringLiteral("Parking-orbit altitude above the body's radius, km (si) or mi (thesis). "
                                   "Default: the body's preset (100 mi for thesis-earth)."),
                    QStringLiteral("X")),
        valueOption(QStringLiteral("radius"),
                    QStringLiteral("Parking-orbit radius from the body's centre, km (si) or mi (thesis). "
                                   "Excludes --altitude."),
                    QStringLiteral("X")),
        valueOption(QStringLiteral("fw"), QStringLiteral("Thrust-to-weight ratio F/W at ignition. Default 0.1."),
                    QStringLiteral("X")),
        valueOption(QStringLiteral("isp"), QStringLiteral("Specific impulse, s. Default 800."), QStringLiteral("X")),
        QCommandLineOption(QStringList{QStringLiteral("h"), QStringLiteral("help")}, QStringLiteral("Show this help.")),
        QCommandLineOption(QStringList{QStringLiteral("version")}, QStringLiteral("Show the version.")),
    };
}

// The target energy: exactly one of --vinf, --c3, --apogee-altitude.
QList<QCommandLineOption> targetOptions()
{
    return {
        valueOption(QStringLiteral("vinf"),
                    QStringLiteral("Target: hyperbolic excess speed V_inf, m/s (si) or ft/s (thesis); C3 = V_inf^2 >= 0."),
                    QStringLiteral("V")),
        valueOption(QStringLiteral("c3"),
                    QStringLiteral("Target: orbit energy C3 = v^2 - 2 mu/r, km^2/s^2 (si) or ft^2/s^2 (thesis); < 0 is a "
                                   "bound ellipse with perigee at the parking radius (e.g. -1.671 for a lunar transfer)."),
                    QStringLiteral("X")),
        valueOption(QStringLiteral("apogee-altitude"),
                    QStringLiteral("Target: a bound ellipse with perigee at the parking radius and this apogee altitude "
                                   "above the body's radius, km (si) or mi (thesis)."),
                    QStringLiteral("X")),
    };
}
QCommandLineOption burnsOption()
{
    return valueOption(QStringLiteral("burns"), QStringLiteral("Number of burns N."), QStringLiteral("N"));
}
QCommandLineOption burnRangeOption(const QString& defaultText)
{
    return valueOption(QStringLiteral("burns"), QStringLiteral("Range of burn counts, A-B or N. Default: %1.").arg(defaultText),
                       QStringLiteral("A-B"));
}
QCommandLineOption lambdaOption()
{
    return valueOption(QStringLiteral("lambda"),
                       QStringLiteral("Time multiplier lambda of (3.2-19), m (si) or ft (thesis). Default 0: time-open."),
                       QStringLiteral("L"));
}
QCommandLineOption transferTimeOption(const QString& description)
{
    return valueOption(QStringLiteral("transfer-time"), description, QStringLiteral("H"));
}

struct Command {
    QString name;
    QString summary;
    QString description;
    QList<QCommandLineOption> options;
};

// depart: an aimed departure from an inclined parking orbit, J2 bias solved.
Command departCommand()
{
    return {QStringLiteral("depart"), QStringLiteral("aim the departure at an asymptote (C3, RLA, DLA), J2 bias solved"),
            QStringLiteral("Solves the parking orbit's RAAN and burn 1's ignition argument of latitude that put the outgoing "
                           "asymptote on (C3, RLA, DLA) from a circular orbit of the given inclination, flying Singleton's "
                           "time-open schedule (or, with --schedule design, the design engine's burns) with finite burns "
                           "in the point-mass + J2 field, in the body's equatorial "
                           "inertial frame (EME2000 for Earth). Both branches (ascending, descending), with and without J2. "
                           "The target must be hyperbolic (C3 > 0): a bound or parabolic one has no asymptote.\n"
                           "JSON keys (besides the common ones of 'perigee-cli --help'): ") +
                io::departureJsonKeys() +
                QStringLiteral(". windows[] only when asked. Exit 3 when no plane of that inclination reaches the DLA."),
            targetOptions() + QList<QCommandLineOption>{
             valueOption(QStringLiteral("rla"), QStringLiteral("Right ascension of the outgoing asymptote, deg."), QStringLiteral("DEG")),
             valueOption(QStringLiteral("dla"), QStringLiteral("Declination of the outgoing asymptote, -90 to 90 deg."),
                         QStringLiteral("DEG")),
             valueOption(QStringLiteral("inclination"), QStringLiteral("Parking-orbit inclination, 0 to 180 deg."),
                         QStringLiteral("DEG")),
             burnsOption(),
             valueOption(QStringLiteral("schedule"),
                         QStringLiteral("Burn schedule: singleton (default: Singleton's time-open schedule, short burns only) "
                                        "or design (the design engine's burns: their durations, ignition offsets from "
                                        "perigee and pitch programmes; any burn length)."),
                         QStringLiteral("singleton|design")),
             valueOption(QStringLiteral("steering"), QStringLiteral("Steering law: primer (default), tangent or inertial."),
                         QStringLiteral("LAW")),
             valueOption(QStringLiteral("j2"),
                         QStringLiteral("J2: on (default where the body has one), off, or a value (|J2| <= %1).").arg(num(limits::maxAbsJ2)),
                         QStringLiteral("on|off|VALUE")),
             valueOption(QStringLiteral("j2-radius"),
                         QStringLiteral("Reference radius of --j2 VALUE, km (si) or mi (thesis). Default: the body model's."),
                         QStringLiteral("X")),
             valueOption(QStringLiteral("raan-at-epoch"),
                         QStringLiteral("Departure windows: the parking orbit's RAAN at the epoch, deg (with "
                                        "--arg-latitude-at-epoch and --window-h)."),
                         QStringLiteral("DEG")),
             valueOption(QStringLiteral("arg-latitude-at-epoch"),
                         QStringLiteral("Departure windows: the vehicle's argument of latitude at the epoch, deg."), QStringLiteral("DEG")),
             valueOption(QStringLiteral("window-h"),
                         QStringLiteral("Departure windows: search this many hours after the epoch, (0, 100000]."), QStringLiteral("H")),
             valueOption(QStringLiteral("tolerance"),
                         QStringLiteral("Integrator tolerance, %1 to %2. Default %3.")
                             .arg(num(limits::minRelativeTolerance), num(limits::maxRelativeTolerance),
                                  num(DepartureOptions{}.relativeTolerance)),
                         QStringLiteral("X")),
             evaluationBudgetOption(QStringLiteral("flight"), QStringLiteral("the flight"), static_cast<double>(limits::minFunctionEvaluations),
                                    static_cast<double>(limits::maxFunctionEvaluations),
                                    static_cast<double>(DepartureOptions{}.maxFunctionEvaluations))}};
}

const QList<Command>& commands()
{
    static const QList<Command> list = {
        {QStringLiteral("schedule"), QStringLiteral("the optimal N-burn schedule for a required target (V_inf or C3)"),
         QStringLiteral("The optimal N-burn schedule (Singleton 3.2-19) reaching the target: time-open, fixed lambda, or a "
                        "required transfer time T_s (lambda solved)."),
         targetOptions() + QList<QCommandLineOption>{burnsOption(), lambdaOption(),
          transferTimeOption(QStringLiteral("Required total coast time T_s, hours (excludes --lambda)."))}},
        {QStringLiteral("limits"), QStringLiteral("short-burn and escape limits, Table 3.1, family ranges"),
         QStringLiteral("Short-burn and escape limits for the target (Singleton 3.1): Tb_max, dV_Imax, V_inf,max, the approximate "
                        "solution's N limits (Table 3.1), and for each N the V_inf and C3 reach of the time-open family."),
         targetOptions()},
        {QStringLiteral("tradeoff"), QStringLiteral("transfer time against gravity loss, one curve per N"),
         QStringLiteral("Transfer time T_s against gravity loss for the target, one curve per N, with the lower envelope "
                        "(Singleton figures 4.7, 4.9, 4.10)."),
         targetOptions() + QList<QCommandLineOption>{burnRangeOption(QStringLiteral("the approximate solution's smallest N and the six after it")),
          valueOption(QStringLiteral("points"),
                      QStringLiteral("Points per curve, 2 to %1, and at most %2 over all curves. Default %3.")
                          .arg(kMaxPoints)
                          .arg(kMaxTotalPoints)
                          .arg(kDefaultPoints),
                      QStringLiteral("P"))}},
        {QStringLiteral("best"), QStringLiteral("the least-loss N for a required transfer time"),
         QStringLiteral("The least-loss schedule over N for the target and a required transfer time T_s, every burn short "
                        "(Singleton 4.3)."),
         targetOptions() + QList<QCommandLineOption>{transferTimeOption(QStringLiteral("Required total coast time T_s, hours.")),
          burnRangeOption(QStringLiteral("1-%1").arg(limits::defaultMaxBurns))}},
        {QStringLiteral("optimum"), QStringLiteral("the exact first-order conditions and the true optimum"),
         QStringLiteral("The exact first-order conditions (3.2-13, Appendix C.5) and the true optimum of the exact cost, "
                        "with their residuals and their difference from the recursion's schedule."),
         targetOptions() + QList<QCommandLineOption>{burnsOption(),
          transferTimeOption(QStringLiteral("Required total coast time T_s, hours. Default: time-open."))}},
        {QStringLiteral("verify"), QStringLiteral("integrate the finite-burn trajectory of a schedule"),
         QStringLiteral("Integrates the finite-burn trajectory of the schedule and compares its gravity loss with "
                        "Robbins' prediction, per burn and in total."),
         targetOptions() + QList<QCommandLineOption>{burnsOption(), lambdaOption(),
          transferTimeOption(QStringLiteral("Required total coast time T_s, hours (excludes --lambda).")),
          valueOption(QStringLiteral("steering"), QStringLiteral("Steering law: primer (default), tangent, inertial or all."),
                      QStringLiteral("LAW")),
          valueOption(QStringLiteral("tolerance"),
                      QStringLiteral("Integrator relative tolerance, %1 to %2. Default %3.").arg(num(limits::minRelativeTolerance), num(limits::maxRelativeTolerance), num(PropagationOptions{}.relativeTolerance)),
                      QStringLiteral("X")),
          evaluationBudgetOption(QStringLiteral("steering law"),
                                 QStringLiteral("the integration"),
                                 static_cast<double>(limits::minFunctionEvaluations), static_cast<double>(limits::maxFunctionEvaluations),
                                 static_cast<double>(PropagationOptions{}.maxFunctionEvaluations)),
          valueOption(QStringLiteral("trajectory"),
                      QStringLiteral("Write the sampled trajectory as CSV: steering, t, position, velocity, mass, "
                                     "thrusting, in the chosen units."),
                      QStringLiteral("FILE.csv"))}},
        {QStringLiteral("design"), QStringLiteral("the finite-burn optimum for any N and any burn length"),
         QStringLiteral("The least-propellant N-burn departure on the integrated trajectory (no short-burn limit): each "
                        "burn's pitch programme, duration and timing optimised by SLSQP, with the tangent baseline and, "
                        "where Singleton's schedule holds, Robbins' loss and its primer-law integration. --burns A-B gives "
                        "the loss against N. Exits 3 when no N was designed, with each reason."),
         targetOptions() + QList<QCommandLineOption>{burnRangeOption(QStringLiteral("required")),
          valueOption(QStringLiteral("total-time"),
                      QStringLiteral("Required time from burn 1's ignition to the end of the last burn, hours (not T_s). "
                                     "Default: time-open."),
                      QStringLiteral("H")),
          valueOption(QStringLiteral("perigee-floor"),
                      QStringLiteral("Lowest osculating perigee allowed, as an altitude, km (si) or mi (thesis). Default: "
                                     "100 km or half the parking altitude, whichever is lower."),
                      QStringLiteral("X")),
          valueOption(QStringLiteral("steering-order"),
                      QStringLiteral("Degree of each burn's pitch polynomial, 0 to %1. Default %2.")
                          .arg(limits::maxSteeringOrder)
                          .arg(DesignOptions{}.steeringOrder),
                      QStringLiteral("K")),
          evaluationBudgetOption(QStringLiteral("design"), QStringLiteral("the design"), limits::minDesignEvaluations, limits::maxDesignEvaluations,
                                 static_cast<double>(DesignOptions{}.maxFunctionEvaluations))}},
        {QStringLiteral("families"), QStringLiteral("the data behind Singleton's Figures 3.1-4.4"),
         QStringLiteral("The time-open scan of Figures 4.1 and 4.2 (V_inf and T_s against the first impulse, each N-burn "
                        "family) and, for each V_inf of --vinfs, loss and T_s against N of the optimal time-open solution "
                        "(Figures 4.3, 4.4) and of the approximate solution (Figures 3.1, 3.2). The workbench's families "
                        "figures plot this data; --format csv gives it as one table with a figure column."),
         {valueOption(QStringLiteral("max-burns"),
                      QStringLiteral("Largest N, 1 to %1. Default %2 (the thesis shows N < 10).").arg(limits::maxBurns).arg(FamiliesRequest{}.maxBurns),
                      QStringLiteral("N")),
          valueOption(QStringLiteral("vinfs"),
                      QStringLiteral("The V_inf of each series, m/s (si) or ft/s (thesis), comma-separated, at most %1, each 0 "
                                     "to 10 escape speeds. Default: Table 3.1's 0, 5000, 10000, 15000 ft/s.")
                          .arg(kMaxFamilySeries),
                      QStringLiteral("V1,V2,...")),
          valueOption(QStringLiteral("scan-points"),
                      QStringLiteral("First impulses in the scan, 10 to 20000, more near each family's V_inf = 0 end. Default %1.")
                          .arg(FamiliesRequest{}.scanPoints),
                      QStringLiteral("K"))}},
        {QStringLiteral("tgo"), QStringLiteral("Copps's time-to-go and delta-v estimate"),
         QStringLiteral("Copps (1965) time-to-go and delta-v estimate for one burn, against the integrated constant-thrust "
                        "burn: from --vg, --b, --tau and --at, or, with --burn K, from burn K of the N-burn schedule to the "
                        "target (what the workbench's Copps tab shows 'from the vehicle'). Exits 3 when the data is not usable "
                        "(no burn exists)."),
         targetOptions() + QList<QCommandLineOption>{burnsOption(), lambdaOption(),
          transferTimeOption(QStringLiteral("Required total coast time T_s of the schedule, hours (excludes --lambda).")),
          valueOption(QStringLiteral("burn"),
                      QStringLiteral("Take the inputs from this burn (1 to N) of the schedule to the target with --burns N: "
                                     "a_T = F/m at its ignition, tau = m c/F, Vg its impulse along the horizontal, b the turn "
                                     "that makes Copps's loss Robbins' (excludes --vg, --b, --tau, --at)."),
                      QStringLiteral("K")),
          valueOption(QStringLiteral("vg"), QStringLiteral("Velocity to be gained at ignition, m/s (si) or ft/s (thesis)."),
                      QStringLiteral("X,Y,Z")),
          valueOption(QStringLiteral("b"),
                      QStringLiteral("The b vector of dVg/dt = b - a_T u, m/s^2 (si) or ft/s^2 (thesis)."),
                      QStringLiteral("X,Y,Z")),
          valueOption(QStringLiteral("tau"), QStringLiteral("Mass time constant m/|dm/dt| at ignition, s."), QStringLiteral("S")),
          valueOption(QStringLiteral("at"), QStringLiteral("Thrust acceleration at ignition, m/s^2 (si) or ft/s^2 (thesis)."),
                      QStringLiteral("A")),
          valueOption(QStringLiteral("meter"), QStringLiteral("Write the delta-v-remaining meter series as CSV."),
                      QStringLiteral("FILE.csv"))}},
        departCommand(),
    };
    return list;
}

const Command* findCommand(const QString& name)
{
    for (const auto& command : commands())
        if (command.name == name)
            return &command;
    return nullptr;
}

// The option list of QCommandLineParser's help, without its "Usage:" header.
QString optionsText(const QList<QCommandLineOption>& options)
{
    QCommandLineParser parser;
    parser.addOptions(options);
    QString text = parser.helpText();
    const qsizetype at = text.indexOf(QStringLiteral("Options:\n"));
    return at >= 0 ? text.mid(at + 9) : text;
}

QString exitCodesText()
{
    return QStringLiteral("Exit codes: 0 success; 1 an output file could not be written; 2 usage error (bad or missing "
                          "option); 3 no schedule (or no burn) exists for valid inputs, with the reason.\n");
}

QString topHelp()
{
    QString text = QStringLiteral("Usage: %1 [global options] COMMAND [options]\n\n").arg(QString::fromLatin1(kProgram));
    text += QStringLiteral("Optimal N-burn perigee-propulsion escape (Singleton 1971) and Copps time-to-go (1965).\n"
                           "All options are optional unless a command says so; the default case is Singleton's Appendix B "
                           "in the chosen units.\n\nCommands:\n");
    for (const auto& command : commands())
        text += QStringLiteral("  %1  %2\n").arg(command.name.leftJustified(9), command.summary);
    text += QStringLiteral("\nGlobal options:\n") + optionsText(globalOptions());
    text += QStringLiteral("\nJSON keys of every command (tgo: no problem): %1\n").arg(io::commonJsonKeys());
    text += QStringLiteral("\nRun '%1 COMMAND --help' for a command's options and JSON keys.\n").arg(QString::fromLatin1(kProgram));
    text += exitCodesText();
    return text;
}

QString commandHelp(const Command& command)
{
    QString text = QStringLiteral("Usage: %1 [global options] %2 [options]\n\n").arg(QString::fromLatin1(kProgram), command.name);
    text += command.description + QLatin1Char('\n');
    if (const QString keys = io::jsonKeys(command.name); !keys.isEmpty())
        text += QStringLiteral("\nJSON keys (besides the common ones of '%1 --help'): %2\n").arg(QString::fromLatin1(kProgram), keys);
    text += QStringLiteral("\nOptions of %1:\n").arg(command.name);
    text += optionsText(command.options);
    text += QStringLiteral("\nGlobal options:\n") + optionsText(globalOptions());
    text += QLatin1Char('\n') + exitCodesText();
    return text;
}

// ---- option values --------------------------------------------------------------------------

struct Context {
    QCommandLineParser* parser = nullptr;
    UnitSystem units = UnitSystem::SI;
    io::ReportFormat format = io::ReportFormat::Table;
    EscapeProblem problem;

    bool has(const char* name) const { return parser->isSet(QString::fromLatin1(name)); }
    QString text(const char* name) const { return parser->value(QString::fromLatin1(name)); }
    QString unit(Quantity q) const { return QString::fromLatin1(unitName(units, q)); }
};

QString optionName(const char* name) { return QStringLiteral("--") + QString::fromLatin1(name); }

double parseNumber(const Context& context, const char* name, const QString& rangeText)
{
    const QString value = context.text(name);
    bool ok = false;
    const double number = value.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(number))
        throw UsageError(QStringLiteral("%1 '%2' is not a finite number: %3").arg(optionName(name), value, rangeText));
    return number;
}

// A value in display units, checked in SI against [lo, hi] (or (lo, hi] when openLow).
// Returns SI.
double parseQuantity(const Context& context, const char* name, const QString& what, Quantity quantity, double lo,
                     double hi, bool openLow = false)
{
    const double factor = unitFactor(context.units, quantity);
    const QString unit = context.unit(quantity);
    const QString unitSuffix = quantity == Quantity::Time ? QStringLiteral(" s") : QLatin1Char(' ') + unit;
    const QString rangeText = QStringLiteral("%1 must be in %2%3, %4]%5")
                                  .arg(what, openLow ? QStringLiteral("(") : QStringLiteral("["), num(lo / factor),
                                       num(hi / factor), unitSuffix);
    const double shown = parseNumber(context, name, rangeText);
    const double si = shown * factor;
    if ((openLow ? si <= lo : si < lo) || si > hi)
        throw UsageError(QStringLiteral("%1 %2%3 is out of range: %4").arg(optionName(name), context.text(name), unitSuffix, rangeText));
    return si;
}

double parsePlain(const Context& context, const char* name, const QString& what, double lo, double hi, const QString& unit = {},
                  bool openLow = false)
{
    const QString unitSuffix = unit.isEmpty() ? QString() : QLatin1Char(' ') + unit;
    const QString rangeText = QStringLiteral("%1 must be in %2%3, %4]%5")
                                  .arg(what, openLow ? QStringLiteral("(") : QStringLiteral("["), num(lo), num(hi), unitSuffix);
    const double value = parseNumber(context, name, rangeText);
    if ((openLow ? value <= lo : value < lo) || value > hi)
        throw UsageError(QStringLiteral("%1 %2%3 is out of range: %4").arg(optionName(name), context.text(name), unitSuffix, rangeText));
    return value;
}

// --max-evaluations, a whole budget of right-hand-side evaluations in [lo, hi].
long parseEvaluationBudget(const Context& context, double lo, double hi)
{
    return static_cast<long>(std::llround(parsePlain(context, "max-evaluations", QStringLiteral("the evaluation budget"), lo, hi)));
}

int parseInteger(const Context& context, const char* name, const QString& what, int lo, int hi)
{
    const QString value = context.text(name);
    const QString rangeText = QStringLiteral("%1 must be an integer in [%2, %3]").arg(what).arg(lo).arg(hi);
    bool ok = false;
    const int number = value.trimmed().toInt(&ok);
    if (!ok)
        throw UsageError(QStringLiteral("%1 '%2' is not an integer: %3").arg(optionName(name), value, rangeText));
    if (number < lo || number > hi)
        throw UsageError(QStringLiteral("%1 %2 is out of range: %3").arg(optionName(name), value, rangeText));
    return number;
}

std::pair<int, int> parseBurnRange(const Context& context, int lo, int hi)
{
    const QString value = context.text("burns").trimmed();
    const QString rangeText =
        QStringLiteral("the burn range must be A-B or N with integers %1 <= A <= B <= %2").arg(lo).arg(hi);
    static const QRegularExpression pattern(QStringLiteral("^(\\d+)(?:\\s*-\\s*(\\d+))?$"));
    const auto match = pattern.match(value);
    if (!match.hasMatch())
        throw UsageError(QStringLiteral("--burns '%1' is not a burn range: %2").arg(value, rangeText));
    bool okA = false;
    bool okB = true;
    const int a = match.captured(1).toInt(&okA);
    const int b = match.captured(2).isEmpty() ? a : match.captured(2).toInt(&okB);
    if (!okA || !okB || a < lo || b > hi || a > b)
        throw UsageError(QStringLiteral("--burns %1 is out of range: %2").arg(value, rangeText));
    return {a, b};
}

Eigen::Vector3d parseVector(const Context& context, const char* name, const QString& what, Quantity quantity)
{
    const QString value = context.text(name);
    const QString rangeText = QStringLiteral("%1 must be three finite numbers X,Y,Z in %2").arg(what, context.unit(quantity));
    const QStringList parts = value.split(QLatin1Char(','));
    if (parts.size() != 3)
        throw UsageError(QStringLiteral("%1 '%2' is not a vector: %3").arg(optionName(name), value, rangeText));
    Eigen::Vector3d vector;
    for (int i = 0; i < 3; ++i) {
        bool ok = false;
        const double component = parts[i].trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(component))
            throw UsageError(QStringLiteral("%1 '%2' is not a vector: %3").arg(optionName(name), value, rangeText));
        vector[i] = component * unitFactor(context.units, quantity);
    }
    return vector;
}

void requireOption(const Context& context, const char* name, const QString& command)
{
    if (!context.has(name))
        throw UsageError(QStringLiteral("%1 needs %2 (see '%3 %1 --help')").arg(command, optionName(name), QString::fromLatin1(kProgram)));
}

void parseGlobals(Context& context)
{
    if (context.has("units")) {
        const QString value = context.text("units");
        if (value != QLatin1String("si") && value != QLatin1String("thesis"))
            throw UsageError(QStringLiteral("--units '%1' is not a unit system: use si or thesis").arg(value));
        context.units = unitSystemFromString(value.toStdString());
    }
    if (context.has("format")) {
        const QString value = context.text("format");
        const auto format = io::reportFormatFromString(value);
        if (!format)
            throw UsageError(QStringLiteral("--format '%1' is not a format: use table, json or csv").arg(value));
        context.format = *format;
    }

    const CentralBody* body = findBody("thesis-earth");
    if (context.has("body")) {
        body = findBody(context.text("body").toStdString());
        if (!body)
            throw UsageError(QStringLiteral("--body '%1' is not a preset: use one of %2").arg(context.text("body"), bodyKeys()));
    }
    if (context.has("altitude") && context.has("radius"))
        throw UsageError(QStringLiteral("--altitude and --radius exclude each other: give one"));

    EscapeProblem problem;
    problem.gravitationalParameter = body->gravitationalParameter;
    if (context.has("mu"))
        problem.gravitationalParameter =
            parseQuantity(context, "mu", QStringLiteral("the gravitational parameter"), Quantity::GravitationalParameter,
                          limits::minGravitationalParameter, limits::maxGravitationalParameter);

    const bool bodyInUse = context.has("body") || !context.has("mu");
    const QString bodyKey = QString::fromStdString(body->key);
    if (context.has("radius")) {
        const double lo = bodyInUse ? body->radius : limits::minParkingRadius;
        const QString what = bodyInUse ? QStringLiteral("the parking radius, above the surface of %1,").arg(bodyKey)
                                       : QStringLiteral("the parking radius");
        problem.parkingRadius = parseQuantity(context, "radius", what, Quantity::Distance, lo, limits::maxParkingRadius, bodyInUse);
    } else if (context.has("altitude")) {
        const double altitude = parseQuantity(context, "altitude", QStringLiteral("the parking altitude above %1").arg(bodyKey),
                                              Quantity::Distance, 0.0, limits::maxParkingRadius - body->radius, true);
        problem.parkingRadius = body->radius + altitude;
    } else {
        problem.parkingRadius = body->radius + body->defaultAltitude;
    }
    problem.thrustToWeight = constants::appendixB::thrustToWeight;
    if (context.has("fw"))
        problem.thrustToWeight = parsePlain(context, "fw", QStringLiteral("the thrust-to-weight ratio F/W"),
                                            limits::minThrustToWeight, limits::maxThrustToWeight);
    problem.specificImpulse = constants::appendixB::specificImpulse;
    if (context.has("isp"))
        problem.specificImpulse = parsePlain(context, "isp", QStringLiteral("the specific impulse"), limits::minSpecificImpulse,
                                             limits::maxSpecificImpulse, QStringLiteral("s"));
    if (bodyInUse)
        problem.bodyRadius = body->radius;
    problem.validate();
    context.problem = problem;
}

Target parseTarget(const Context& context, const QString& command)
{
    const int given = int(context.has("vinf")) + int(context.has("c3")) + int(context.has("apogee-altitude"));
    if (given != 1)
        throw UsageError(QStringLiteral("%1 needs exactly one target: --vinf, --c3 or --apogee-altitude (see '%2 %1 --help')")
                             .arg(command, QString::fromLatin1(kProgram)));
    const EscapeProblem& p = context.problem;
    if (context.has("vinf"))
        return Target::fromVinf(parseQuantity(context, "vinf",
                                              QStringLiteral("V_inf (up to %1 escape speeds)").arg(limits::maxVinfOverEscapeSpeed),
                                              Quantity::Speed, 0.0, limits::maxVinfOverEscapeSpeed * p.escapeSpeed()));
    if (context.has("c3"))
        return Target::fromC3(parseQuantity(context, "c3",
                                            QStringLiteral("C3 (above the parking circle's -mu/R, up to (%1 VE)^2)")
                                                .arg(limits::maxVinfOverEscapeSpeed),
                                            Quantity::C3, minTargetC3(p), maxTargetC3(p), true));
    if (!(p.bodyRadius > 0.0))
        throw UsageError(QStringLiteral("--apogee-altitude needs a body to measure the altitude from (--body); with a custom "
                                        "--mu give the target as --c3"));
    // Apogee at or above the parking radius; C3 = -mu/a stays below 0 for any finite apogee.
    const double altitude = parseQuantity(context, "apogee-altitude",
                                          QStringLiteral("the apogee altitude (above the parking altitude)"),
                                          Quantity::Distance, p.parkingRadius - p.bodyRadius, limits::maxApogeeRadius - p.bodyRadius, true);
    return Target::fromApogeeRadius(p, p.bodyRadius + altitude);
}

int parseBurns(const Context& context, const QString& command)
{
    requireOption(context, "burns", command);
    return parseInteger(context, "burns", QStringLiteral("the number of burns N"), 1, limits::maxBurns);
}

double parseTransferTime(const Context& context)
{
    return parseQuantity(context, "transfer-time", QStringLiteral("the transfer time T_s"), Quantity::Hours, 0.0,
                         limits::maxTransferTime, true);
}

double parseLambda(const Context& context)
{
    return parseQuantity(context, "lambda", QStringLiteral("lambda"), Quantity::Lambda, -limits::maxLambdaMagnitude,
                         limits::maxLambdaMagnitude);
}

// ---- output ---------------------------------------------------------------------------------

void writeFile(const QString& path, const QByteArray& data, const char* what)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(data) != data.size() || !file.commit())
        throw OutputError(QStringLiteral("cannot write the %1 file '%2': %3").arg(QString::fromLatin1(what), path, file.errorString()));
}

struct Renderers {
    std::function<QByteArray()> json;
    std::function<QByteArray()> csv;
    std::function<QString()> table;
};

void print(const Context& context, QTextStream& out, const Renderers& renderers)
{
    switch (context.format) {
    case io::ReportFormat::Json: out << QString::fromUtf8(renderers.json()); break;
    case io::ReportFormat::Csv: out << QString::fromUtf8(renderers.csv()); break;
    case io::ReportFormat::Table: out << renderers.table(); break;
    }
    out.flush();
}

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

QString reasonText(const Context& context, Status status, const Reason& reason)
{
    return reason.empty() ? statusWord(status) : io::reasonText(reason, context.units);
}

// ---- commands -------------------------------------------------------------------------------

// The schedule that schedule and verify act on.
ScheduleResult solveSchedule(const Context& context, const Target& target, int burns)
{
    if (context.has("lambda") && context.has("transfer-time"))
        throw UsageError(QStringLiteral("--lambda and --transfer-time exclude each other: give one (neither: time-open)"));
    ScheduleResult result = context.has("transfer-time")
                                ? solveForTransferTime(context.problem, target, burns, parseTransferTime(context))
                                : solveForTarget(context.problem, target, burns, context.has("lambda") ? parseLambda(context) : 0.0);
    if (!result.ok() || !result.schedule)
        throw NoAnswer(QStringLiteral("no %1-burn schedule: %2").arg(burns).arg(reasonText(context, result.status, result.reason)));
    return result;
}

int runSchedule(const Context& context, QTextStream& out)
{
    const QString command = QStringLiteral("schedule");
    const Target target = parseTarget(context, command);
    const int burns = parseBurns(context, command);
    const ScheduleResult result = solveSchedule(context, target, burns);
    const Schedule& schedule = *result.schedule;
    print(context, out,
         {[&] { return io::scheduleJsonText(context.problem, schedule, context.units); },
          [&] { return io::scheduleCsvText(context.problem, schedule, context.units); },
          [&] {
              return io::scheduleTable(context.problem, schedule, context.units) +
                     io::scheduleSolutionsTable(result, context.units);
          }});
    return ExitOk;
}

int runLimits(const Context& context, QTextStream& out)
{
    const Target target = parseTarget(context, QStringLiteral("limits"));
    io::LimitsReport report;
    report.target = target;
    report.approximate = approximateLimits(context.problem, target);
    // N = 1 up to one past the approximate escape limit (or limits::defaultMaxBurns when unbounded), and at least
    // two past the short-burn limit.
    int bound = report.approximate.maxBurns ? *report.approximate.maxBurns + 1 : limits::defaultMaxBurns;
    if (report.approximate.minBurns)
        bound = std::max(bound, *report.approximate.minBurns + 2);
    bound = std::clamp(bound, 1, limits::maxBurns);
    for (int n = 1; n <= bound; ++n)
        report.families.push_back(familyRange(context.problem, n, 0.0));
    print(context, out,
         {[&] { return io::jsonText(io::limitsJson(context.problem, report, context.units)); },
          [&] { return io::limitsCsvText(context.problem, report, context.units); },
          [&] { return io::limitsTable(context.problem, report, context.units); }});
    return ExitOk;
}

int runTradeoff(const Context& context, QTextStream& out)
{
    const Target target = parseTarget(context, QStringLiteral("tradeoff"));
    int minBurns = 0;
    int maxBurns = 0;
    if (context.has("burns")) {
        std::tie(minBurns, maxBurns) = parseBurnRange(context, 1, limits::maxBurns);
    } else {
        const auto approximate = approximateLimits(context.problem, target);
        minBurns = approximate.minBurns.value_or(1);
        maxBurns = std::min(minBurns + 6, approximate.maxBurns.value_or(minBurns + 6));
        maxBurns = std::clamp(maxBurns, minBurns, limits::maxBurns);
    }
    const int points = context.has("points")
                           ? parseInteger(context, "points", QStringLiteral("the points per curve"), 2, kMaxPoints)
                           : kDefaultPoints;
    const int curves = maxBurns - minBurns + 1;
    if (static_cast<long long>(curves) * points > kMaxTotalPoints)
        throw UsageError(QStringLiteral("--points %1 for the %2 curves of N = %3-%4 asks for %5 points: at most %6 in all "
                                        "(lower --points or narrow --burns)")
                             .arg(points)
                             .arg(curves)
                             .arg(minBurns)
                             .arg(maxBurns)
                             .arg(static_cast<long long>(curves) * points)
                             .arg(kMaxTotalPoints));
    const TradeoffFamily family = traceTradeoff(context.problem, target, minBurns, maxBurns, points);
    const bool any = std::any_of(family.curves.begin(), family.curves.end(), [](const TradeoffCurve& c) { return !c.points.empty(); });
    if (!any) {
        QStringList reasons;
        for (const auto& curve : family.curves)
            reasons << QStringLiteral("N = %1: %2").arg(curve.burns).arg(reasonText(context, curve.status, curve.reason));
        throw NoAnswer(QStringLiteral("no tradeoff curve for N = %1-%2: %3").arg(minBurns).arg(maxBurns).arg(reasons.join(QStringLiteral("; "))));
    }
    print(context, out,
         {[&] { return io::jsonText(io::tradeoffJson(context.problem, family, context.units)); },
          [&] { return io::tradeoffCsvText(context.problem, family, context.units); },
          [&] { return io::tradeoffTable(context.problem, family, context.units); }});
    return ExitOk;
}

int runBest(const Context& context, QTextStream& out)
{
    const QString command = QStringLiteral("best");
    const Target target = parseTarget(context, command);
    requireOption(context, "transfer-time", command);
    const double transferTime = parseTransferTime(context);
    int minBurns = 1;
    int maxBurns = limits::defaultMaxBurns;
    if (context.has("burns"))
        std::tie(minBurns, maxBurns) = parseBurnRange(context, 1, limits::maxBurns);
    const BestResult result = bestForTransferTime(context.problem, target, transferTime, minBurns, maxBurns);
    if (!result.ok() || !result.best.schedule) {
        QStringList reasons;
        for (const auto& candidate : result.candidates)
            reasons << QStringLiteral("N = %1: %2").arg(candidate.burns).arg(reasonText(context, candidate.status, candidate.reason));
        QString message = QStringLiteral("no schedule for T_s = %1 h: %2")
                              .arg(num(transferTime / constants::hour), reasonText(context, result.status, result.reason));
        if (!reasons.isEmpty())
            message += QStringLiteral("\n  ") + reasons.join(QStringLiteral("\n  "));
        throw NoAnswer(message);
    }
    print(context, out,
         {[&] { return io::jsonText(io::bestJson(context.problem, result, transferTime, context.units)); },
          [&] { return io::bestCsvText(context.problem, result, transferTime, context.units); },
          [&] { return io::bestTable(context.problem, result, transferTime, context.units); }});
    return ExitOk;
}

int runOptimum(const Context& context, QTextStream& out)
{
    const QString command = QStringLiteral("optimum");
    const Target target = parseTarget(context, command);
    const int burns = parseBurns(context, command);
    std::optional<double> transferTime;
    if (context.has("transfer-time"))
        transferTime = parseTransferTime(context);
    const OptimumReport report = solveOptimum(context.problem, target, burns, transferTime);
    if (!report.recursion.ok() || !report.recursion.schedule)
        throw NoAnswer(QStringLiteral("no %1-burn schedule: %2").arg(burns).arg(reasonText(context, report.recursion.status, report.recursion.reason)));
    print(context, out,
         {[&] { return io::jsonText(io::optimumJson(context.problem, report, target, transferTime, context.units)); },
          [&] { return io::optimumCsvText(context.problem, report, target, transferTime, context.units); },
          [&] { return io::optimumTable(context.problem, report, target, transferTime, context.units); }});
    return ExitOk;
}

int runVerify(const Context& context, QTextStream& out)
{
    const QString command = QStringLiteral("verify");
    const Target target = parseTarget(context, command);
    const int burns = parseBurns(context, command);
    std::vector<SteeringLaw> laws{SteeringLaw::Primer};
    if (context.has("steering")) {
        const QString value = context.text("steering");
        if (value == QLatin1String("all"))
            laws = {SteeringLaw::Primer, SteeringLaw::Tangent, SteeringLaw::Inertial};
        else if (value == QLatin1String("primer") || value == QLatin1String("tangent") || value == QLatin1String("inertial"))
            laws = {steeringLawFromString(value.toStdString())};
        else
            throw UsageError(QStringLiteral("--steering '%1' is not a steering law: use primer, tangent, inertial or all").arg(value));
    }
    PropagationOptions options;
    if (context.has("tolerance"))
        options.relativeTolerance =
            parsePlain(context, "tolerance", QStringLiteral("the relative tolerance"), limits::minRelativeTolerance, limits::maxRelativeTolerance);
    if (context.has("max-evaluations"))
        options.maxFunctionEvaluations = parseEvaluationBudget(context, static_cast<double>(limits::minFunctionEvaluations),
                                                               static_cast<double>(limits::maxFunctionEvaluations));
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
        results.push_back(verifySchedule(context.problem, schedule, options, observer));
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

int runDesign(const Context& context, QTextStream& out)
{
    const QString command = QStringLiteral("design");
    const double c3 = parseTarget(context, command).c3();
    requireOption(context, "burns", command);
    const auto [minBurns, maxBurns] = parseBurnRange(context, 1, limits::maxBurns);
    DesignOptions options;
    if (context.has("perigee-floor"))
        options.perigeeFloorAltitude = parseQuantity(context, "perigee-floor", QStringLiteral("the perigee floor altitude"),
                                                     Quantity::Distance, 0.0, context.problem.parkingRadius - context.problem.bodyRadius);
    if (context.has("total-time"))
        options.totalTime = parseQuantity(context, "total-time", QStringLiteral("the total time"), Quantity::Hours, 0.0, 1.0e9, true);
    if (context.has("steering-order"))
        options.steeringOrder = parseInteger(context, "steering-order", QStringLiteral("the steering order"), 0, limits::maxSteeringOrder);
    if (context.has("max-evaluations"))
        options.maxFunctionEvaluations = parseEvaluationBudget(context, limits::minDesignEvaluations, limits::maxDesignEvaluations);
    io::DesignReport report;
    report.c3 = c3;
    report.totalTime = options.totalTime;
    for (int n = minBurns; n <= maxBurns; ++n)
        report.designs.push_back(designDeparture(context.problem, c3, n, options));
    print(context, out,
         {[&] { return io::jsonText(io::designJson(context.problem, report, context.units)); },
          [&] { return io::designCsvText(context.problem, report, context.units); },
          [&] { return io::designTable(context.problem, report, context.units); }});
    const bool anyOk = std::any_of(report.designs.begin(), report.designs.end(), [](const DesignResult& d) { return d.ok(); });
    if (!anyOk) {
        QStringList reasons;
        for (const auto& d : report.designs)
            reasons << QStringLiteral("N = %1: %2").arg(d.burnCount).arg(reasonText(context, d.status, d.reason));
        throw NoAnswer(QStringLiteral("no design: %1").arg(reasons.join(QStringLiteral("; "))));
    }
    return ExitOk;
}

int runFamilies(const Context& context, QTextStream& out)
{
    FamiliesRequest request;
    request.vinfs = thesisFamilyVinfs();
    if (context.has("max-burns"))
        request.maxBurns = parseInteger(context, "max-burns", QStringLiteral("the largest N"), 1, limits::maxBurns);
    if (context.has("scan-points"))
        request.scanPoints = parseInteger(context, "scan-points", QStringLiteral("the number of scan points"), 10, 20000);
    if (context.has("vinfs")) {
        const double factor = unitFactor(context.units, Quantity::Speed);
        const double top = limits::maxVinfOverEscapeSpeed * context.problem.escapeSpeed();
        const QString rangeText = QStringLiteral("each V_inf must be a number in [0, %1] %2, comma-separated")
                                      .arg(num(top / factor), context.unit(Quantity::Speed));
        request.vinfs.clear();
        const QStringList parts = context.text("vinfs").split(QLatin1Char(','));
        if (parts.size() > kMaxFamilySeries)
            throw UsageError(QStringLiteral("--vinfs lists %1 values: at most %2 series").arg(parts.size()).arg(kMaxFamilySeries));
        for (const QString& part : parts) {
            bool ok = false;
            const double shown = part.trimmed().toDouble(&ok);
            if (!ok || !std::isfinite(shown) || shown < 0.0 || shown * factor > top)
                throw UsageError(QStringLiteral("--vinfs '%1' is out of range: %2").arg(context.text("vinfs"), rangeText));
            request.vinfs.push_back(shown * factor);
        }
    }
    const FamiliesData data = computeFamiliesData(context.problem, request);
    print(context, out,
         {[&] { return io::jsonText(io::familiesJson(context.problem, data, context.units)); },
          [&] { return io::familiesCsvText(context.problem, data, context.units); },
          [&] { return io::familiesTable(context.problem, data, context.units); }});
    return ExitOk;
}

// Copps's inputs from --vg, --b, --tau and --at, each checked against core's range.
CoppsInput parseCoppsInput(const Context& context, const QString& command)
{
    for (const char* name : {"vg", "b", "tau", "at"})
        requireOption(context, name, command);
    CoppsInput input;
    input.velocityToBeGained = parseVector(context, "vg", QStringLiteral("the velocity to be gained Vg"), Quantity::Speed);
    const double vgNorm = input.velocityToBeGained.norm();
    if (vgNorm < limits::minCoppsSpeed || vgNorm > limits::maxCoppsSpeed)
        throw UsageError(QStringLiteral("--vg %1 is out of range: |Vg| must be in [%2, %3] %4")
                             .arg(context.text("vg"), num(limits::minCoppsSpeed / unitFactor(context.units, Quantity::Speed)),
                                  num(limits::maxCoppsSpeed / unitFactor(context.units, Quantity::Speed)), context.unit(Quantity::Speed)));
    input.bVector = parseVector(context, "b", QStringLiteral("the b vector"), Quantity::Acceleration);
    if (input.bVector.norm() > limits::maxCoppsB)
        throw UsageError(QStringLiteral("--b %1 is out of range: |b| must be in [0, %2] %3")
                             .arg(context.text("b"), num(limits::maxCoppsB / unitFactor(context.units, Quantity::Acceleration)),
                                  context.unit(Quantity::Acceleration)));
    input.massTimeConstant = parseQuantity(context, "tau", QStringLiteral("the mass time constant tau"), Quantity::Time, limits::minMassTimeConstant, limits::maxMassTimeConstant);
    input.thrustAcceleration = parseQuantity(context, "at", QStringLiteral("the thrust acceleration a_T"), Quantity::Acceleration,
                                             limits::minThrustAcceleration, limits::maxThrustAcceleration);
    input.validate();
    return input;
}

int runTgo(const Context& context, QTextStream& out, QTextStream& err)
{
    const QString command = QStringLiteral("tgo");
    const bool wantMeter = context.has("meter");
    if (wantMeter && context.text("meter").isEmpty())
        throw UsageError(QStringLiteral("--meter needs a file name"));
    CoppsInput input;
    if (context.has("burn")) {
        for (const char* name : {"vg", "b", "tau", "at"})
            if (context.has(name))
                throw UsageError(QStringLiteral("--burn takes the inputs from the schedule: it excludes %1").arg(optionName(name)));
        const Target target = parseTarget(context, command);
        const int burns = parseBurns(context, command);
        const int k = parseInteger(context, "burn", QStringLiteral("the burn number"), 1, burns);
        input = coppsInputForBurn(context.problem, *solveSchedule(context, target, burns).schedule, k);
    } else {
        for (const char* name : {"vinf", "c3", "apogee-altitude", "burns", "lambda", "transfer-time"})
            if (context.has(name))
                throw UsageError(QStringLiteral("%1 needs --burn K: the schedule's burn K gives Copps's inputs").arg(optionName(name)));
        input = parseCoppsInput(context, command);
    }
    const CoppsEstimate estimate = estimateTimeToGo(input);
    const CoppsIntegrated integrated = integrateCoppsBurn(input);
    if (wantMeter)
        writeFile(context.text("meter"), io::meterCsvText(deltaVRemainingMeter(input), context.units), "meter");
    print(context, out,
         {[&] { return io::jsonText(io::tgoJson(input, estimate, integrated, context.units)); },
          [&] { return io::tgoCsvText(input, estimate, integrated, context.units); },
          [&] { return io::tgoTable(input, estimate, integrated, context.units); }});
    if (!estimate.usable) {
        err << kProgram << ": tgo: " << reasonText(context, Status::NoSolution, estimate.reason) << '\n';
        err.flush();
        return ExitNoSchedule;
    }
    return ExitOk;
}

// The departure target through the common parseTarget; only C3 > 0 has an asymptote.
double parseDepartureC3(const Context& context)
{
    const Target target = parseTarget(context, QStringLiteral("depart"));
    if (!(target.c3() > 0.0))
        throw UsageError(QStringLiteral("depart needs a hyperbolic target, C3 > 0 (--c3 > 0 or --vinf > 0): a bound or "
                                        "parabolic target has no asymptote"));
    return target.c3();
}

int runDepart(const Context& context, QTextStream& out, QTextStream& err)
{
    const QString command = QStringLiteral("depart");
    constexpr double degree = constants::pi / 180.0;
    io::DepartureRequest request;
    request.target.c3 = parseDepartureC3(context);
    for (const char* name : {"rla", "dla", "inclination"})
        requireOption(context, name, command);
    request.target.rightAscension = parsePlain(context, "rla", QStringLiteral("RLA"), -360.0, 360.0, QStringLiteral("deg")) * degree;
    request.target.declination = parsePlain(context, "dla", QStringLiteral("DLA"), -90.0, 90.0, QStringLiteral("deg")) * degree;
    request.inclination = parsePlain(context, "inclination", QStringLiteral("the inclination"), 0.0, 180.0, QStringLiteral("deg")) * degree;
    request.burns = parseBurns(context, command);
    DepartureOptions options;
    if (context.has("schedule")) {
        const QString value = context.text("schedule");
        if (value == QLatin1String("design"))
            options.schedule = DepartureSchedule::Design;
        else if (value != QLatin1String("singleton"))
            throw UsageError(QStringLiteral("--schedule '%1' is not a schedule: use singleton or design").arg(value));
    }
    if (options.schedule == DepartureSchedule::Design && context.has("steering"))
        throw UsageError(QStringLiteral("--steering goes with --schedule singleton only: the design engine's burns fly their own "
                                        "pitch programmes"));
    if (context.has("steering")) {
        const QString value = context.text("steering");
        if (value != QLatin1String("primer") && value != QLatin1String("tangent") && value != QLatin1String("inertial"))
            throw UsageError(QStringLiteral("--steering '%1' is not a steering law: use primer, tangent or inertial").arg(value));
        options.steering = steeringLawFromString(value.toStdString());
    }
    request.steering = options.steering;
    if (context.has("tolerance"))
        options.relativeTolerance = parsePlain(context, "tolerance", QStringLiteral("the tolerance"), limits::minRelativeTolerance,
                                               limits::maxRelativeTolerance);
    if (context.has("max-evaluations"))
        options.maxFunctionEvaluations = parseEvaluationBudget(context, static_cast<double>(limits::minFunctionEvaluations),
                                                               static_cast<double>(limits::maxFunctionEvaluations));
    // J2: the body's model unless --mu replaced the body; --j2 VALUE needs a radius then.
    const bool bodyInUse = context.has("body") || !context.has("mu");
    const std::string bodyKey = context.has("body") ? context.text("body").toStdString() : std::string("thesis-earth");
    const Oblateness* model = bodyInUse ? findOblateness(bodyKey) : nullptr;
    const QString j2Value = context.has("j2") ? context.text("j2") : QStringLiteral("on");
    const QString who = bodyInUse ? QStringLiteral("body '%1'").arg(QString::fromStdString(bodyKey)) : QStringLiteral("a custom --mu");
    if (j2Value == QLatin1String("on")) {
        if (model) {
            request.j2 = model->j2;
            request.j2ReferenceRadius = model->referenceRadius;
            request.j2Source = QString::fromStdString(model->source);
        } else if (context.has("j2")) {
            throw UsageError(QStringLiteral("--j2 on: %1 has no J2 model; give --j2 VALUE --j2-radius X, or --j2 off").arg(who));
        } else {
            request.j2Source = QStringLiteral("none: %1 has no J2 model").arg(who);
        }
    } else if (j2Value == QLatin1String("off")) {
        request.j2Source = QStringLiteral("off");
    } else {
        request.j2 = parsePlain(context, "j2", QStringLiteral("J2 (on, off or a number)"), -limits::maxAbsJ2, limits::maxAbsJ2);
        request.j2Source = QStringLiteral("custom");
        if (context.has("j2-radius"))
            request.j2ReferenceRadius = parseQuantity(context, "j2-radius", QStringLiteral("the J2 reference radius"),
                                                      Quantity::Distance, limits::minJ2ReferenceRadius, limits::maxJ2ReferenceRadius);
        else if (model)
            request.j2ReferenceRadius = model->referenceRadius;
        else if (request.j2 != 0.0)
            throw UsageError(QStringLiteral("--j2 %1 needs --j2-radius X (%2 has no J2 model to take it from)").arg(j2Value, who));
    }
    if (context.has("j2-radius") && (j2Value == QLatin1String("on") || j2Value == QLatin1String("off")))
        throw UsageError(QStringLiteral("--j2-radius goes with --j2 VALUE only"));
    options.j2 = request.j2;
    options.j2ReferenceRadius = request.j2ReferenceRadius;

    const int windowOptions = int(context.has("raan-at-epoch")) + int(context.has("arg-latitude-at-epoch")) + int(context.has("window-h"));
    if (windowOptions != 0 && windowOptions != 3)
        throw UsageError(QStringLiteral("departure windows need all of --raan-at-epoch, --arg-latitude-at-epoch and --window-h"));
    if (windowOptions == 3) {
        request.windowsAsked = true;
        request.epoch.raan = parsePlain(context, "raan-at-epoch", QStringLiteral("the RAAN at the epoch"), -360.0, 360.0,
                                        QStringLiteral("deg")) * degree;
        request.epoch.argumentOfLatitude = parsePlain(context, "arg-latitude-at-epoch", QStringLiteral("the argument of latitude at the epoch"),
                                                      -360.0, 360.0, QStringLiteral("deg")) * degree;
        request.windowLength = parseQuantity(context, "window-h", QStringLiteral("the window"), Quantity::Hours, 0.0, 1.0e5 * constants::hour, true);
    }

    const DepartureAim aim = aimDeparture(context.problem, request.burns, request.target, request.inclination, options);
    if (request.windowsAsked && aim.ok())
        request.windows = departureWindows(context.problem, aim, request.inclination, request.epoch, request.windowLength, options);
    if (!aim.planned() && aim.status != Status::OutOfRange)
        throw NoAnswer(QStringLiteral("no %1-burn schedule: %2").arg(request.burns).arg(reasonText(context, aim.status, aim.reason)));
    print(context, out,
         {[&] { return io::jsonText(io::departureJson(context.problem, request, aim, context.units)); },
          [&] { return io::departureCsvText(context.problem, request, aim, context.units); },
          [&] { return io::departureTable(context.problem, request, aim, context.units); }});
    if (!aim.ok()) {
        err << kProgram << ": depart: " << reasonText(context, aim.status, aim.reason) << '\n';
        err.flush();
        return ExitNoSchedule;
    }
    return ExitOk;
}

int dispatch(const Command& command, const Context& context, QTextStream& out, QTextStream& err)
{
    if (command.name == QLatin1String("schedule"))
        return runSchedule(context, out);
    if (command.name == QLatin1String("limits"))
        return runLimits(context, out);
    if (command.name == QLatin1String("tradeoff"))
        return runTradeoff(context, out);
    if (command.name == QLatin1String("best"))
        return runBest(context, out);
    if (command.name == QLatin1String("optimum"))
        return runOptimum(context, out);
    if (command.name == QLatin1String("verify"))
        return runVerify(context, out);
    if (command.name == QLatin1String("design"))
        return runDesign(context, out);
    if (command.name == QLatin1String("depart"))
        return runDepart(context, out, err);
    if (command.name == QLatin1String("families"))
        return runFamilies(context, out);
    return runTgo(context, out, err);
}

QString parserError(const QCommandLineParser& parser)
{
    QString text = parser.errorText();
    while (text.endsWith(QLatin1Char('.')))
        text.chop(1);
    return text;
}

void configure(QCommandLineParser& parser)
{
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    parser.setOptionsAfterPositionalArgumentsMode(QCommandLineParser::ParseAsOptions);
}

} // namespace

int runCli(const QStringList& arguments, QTextStream& out, QTextStream& err)
{
    auto fail = [&](int code, const QString& message) {
        err << kProgram << ": " << message << '\n';
        err.flush();
        return code;
    };
    const QStringList argv = QStringList{QString::fromLatin1(kProgram)} + arguments;

    // First pass: every option any command knows, to find the command word.
    QCommandLineParser first;
    configure(first);
    first.addOptions(globalOptions());
    QStringList known;
    for (const auto& command : commands())
        for (const auto& option : command.options)
            if (!known.contains(option.names().constFirst())) {
                known << option.names().constFirst();
                first.addOption(option);
            }
    if (!first.parse(argv))
        return fail(ExitUsage, parserError(first) + QStringLiteral(" (see '%1 --help')").arg(QString::fromLatin1(kProgram)));
    const QStringList positional = first.positionalArguments();
    if (positional.isEmpty()) {
        if (first.isSet(QStringLiteral("version"))) {
            out << kProgram << ' ' << PERIGEE_VERSION << '\n';
            out.flush();
            return ExitOk;
        }
        if (first.isSet(QStringLiteral("help"))) {
            out << topHelp();
            out.flush();
            return ExitOk;
        }
        return fail(ExitUsage, QStringLiteral("no command given: use one of schedule, limits, tradeoff, best, optimum, verify, design, tgo, depart "
                                              "(see '%1 --help')").arg(QString::fromLatin1(kProgram)));
    }
    const Command* command = findCommand(positional.constFirst());
    if (!command)
        return fail(ExitUsage, QStringLiteral("'%1' is not a command: use one of schedule, limits, tradeoff, best, optimum, verify, design, tgo, depart")
                                   .arg(positional.constFirst()));

    // Second pass: the global options and this command's own.
    QCommandLineParser parser;
    configure(parser);
    parser.setApplicationDescription(command->description);
    parser.addOptions(globalOptions());
    parser.addOptions(command->options);
    if (!parser.parse(argv))
        return fail(ExitUsage, parserError(parser) + QStringLiteral(" for %1 (see '%2 %1 --help')").arg(command->name, QString::fromLatin1(kProgram)));
    if (parser.isSet(QStringLiteral("help"))) {
        out << commandHelp(*command);
        out.flush();
        return ExitOk;
    }
    if (parser.isSet(QStringLiteral("version"))) {
        out << kProgram << ' ' << PERIGEE_VERSION << '\n';
        out.flush();
        return ExitOk;
    }
    if (parser.positionalArguments().size() > 1)
        return fail(ExitUsage, QStringLiteral("unexpected argument '%1' after '%2'").arg(parser.positionalArguments().at(1), command->name));

    Context context;
    context.parser = &parser;
    try {
        parseGlobals(context);
        return dispatch(*command, context, out, err);
    } catch (const UsageError& error) {
        return fail(ExitUsage, QString::fromStdString(error.what()));
    } catch (const NoAnswer& error) {
        return fail(ExitNoSchedule, QString::fromStdString(error.what()));
    } catch (const OutputError& error) {
        return fail(ExitFailure, QString::fromStdString(error.what()));
    } catch (const perigee::Error& error) {
        // A precondition core checks that the CLI did not: still the user's input.
        return fail(ExitUsage, QString::fromStdString(error.what()));
    } catch (const std::exception& error) {
        return fail(ExitFailure, QStringLiteral("internal error: %1").arg(QString::fromStdString(error.what())));
    }
}

} // namespace perigee::cli
