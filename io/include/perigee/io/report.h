#pragma once

#include "perigee/base/problem.h"
#include "perigee/base/units.h"
#include "perigee/copps/copps.h"
#include "perigee/singleton/approximate.h"
#include "perigee/singleton/model.h"
#include "perigee/singleton/optimum.h"
#include "perigee/singleton/solver.h"
#include "perigee/singleton/tradeoff.h"
#include "perigee/singleton/verify.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

// Reports of core results at the edges: the JSON, CSV and table text that perigee-cli prints
// and that the GUI exports. One function renders each report, so the CLI's output and the
// GUI's exports are byte-identical by construction. Core results are SI; every function here
// converts to the chosen UnitSystem (speeds m/s | ft/s, distances km | mi, lambda m | ft,
// times always s or h as the key says). Non-finite numbers are never written: JSON gets
// null, CSV an empty field, tables "-". Numbers carry 12 significant digits.
// CSV: '#' comment lines first (key=value pairs of the totals), then a header whose column
// names are the JSON keys with the unit appended where the unit system decides it
// ("dv_ft_s", "radial_displacement_mi", "lambda_m"), then the rows.
namespace perigee::io {

enum class ReportFormat { Table, Json, Csv };

// "table" | "json" | "csv"
const char* reportFormatName(ReportFormat format);
// Empty when `text` names no format.
std::optional<ReportFormat> reportFormatFromString(const QString& text);

// ---- schedule -----------------------------------------------------------------------------

// The schedule contract (docs/cli.md): top-level keys units, unit_system, vinf, n_burns, lambda,
// dv1, total_impulse, gravity_loss, transfer_time_h, short_burn_ok, max_burn_time_s,
// longest_burn_time_s, escape_constraint_ok, problem; `burns` (k, dv, burn_time_s,
// start_mass_fraction, correction_factor, radial_displacement, gravity_loss, short_burn_ok)
// and `coasts` (k, sma, period_h).
QJsonObject scheduleJson(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units);
// Exactly the bytes `perigee-cli schedule --format json` prints (indented, newline-terminated).
QByteArray scheduleJsonText(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units);
// Exactly the bytes `perigee-cli schedule --format csv` prints: '#' comment lines with the
// totals, then one row per burn (k, dv_<u>, burn_time_s, start_mass_fraction,
// correction_factor, radial_displacement_<u>, gravity_loss_<u>, short_burn_ok) with the coast
// that follows it (coast_sma_<u>, coast_period_h; empty after the last burn).
QByteArray scheduleCsvText(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units);
// Tab-separated burn table (header with units, one row per burn), for the clipboard.
QByteArray scheduleTsvText(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units);
// Aligned human-readable text, units in the headers (`schedule --format table`).
QString scheduleTable(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units);
// Every solution the solver found for the request, the returned one marked, with its note;
// empty when there was only one.
QString scheduleSolutionsTable(const ScheduleResult& result, UnitSystem units);

// ---- limits -------------------------------------------------------------------------------

struct LimitsReport {
    Target target = Target::fromVinf(0.0); // the target energy the families are checked against
    ApproximateLimits approximate;        // Table 3.1 / section 3.1
    std::vector<FamilyRange> families;    // time-open families, N = 1..bound
};

// Keys: units, unit_system, vinf, total_impulse, circular_speed, escape_speed,
// exhaust_velocity, circular_period_s, tb_max_s, dv_imax, vinf_max_approx, approx_min_burns,
// approx_max_burns (null when unbounded), approx_feasible, families (n, exists, dv1_min,
// dv1_max, vinf_min, vinf_max, short_burn_vinf_min, short_burn_vinf_max, reaches_vinf,
// short_burn_ok).
QJsonObject limitsJson(const EscapeProblem& problem, const LimitsReport& report, UnitSystem units);
QByteArray limitsCsvText(const EscapeProblem& problem, const LimitsReport& report, UnitSystem units);
QString limitsTable(const EscapeProblem& problem, const LimitsReport& report, UnitSystem units);

// ---- tradeoff -----------------------------------------------------------------------------

// Keys: units, unit_system, vinf, curves (n, status, reason, points), points: one row per
// curve point with n, lambda, dv1, transfer_time_h, gravity_loss, longest_burn_time_s,
// short_burn_ok, on_envelope.
QJsonObject tradeoffJson(const EscapeProblem& problem, const TradeoffFamily& family, UnitSystem units);
QByteArray tradeoffCsvText(const EscapeProblem& problem, const TradeoffFamily& family, UnitSystem units);
QString tradeoffTable(const EscapeProblem& problem, const TradeoffFamily& family, UnitSystem units);

// ---- best ---------------------------------------------------------------------------------

// The schedule JSON of the best N plus required_transfer_time_h and `candidates` (n, status,
// gravity_loss, lambda, reason). `result` must hold a schedule (result.best.schedule).
QJsonObject bestJson(const EscapeProblem& problem, const BestResult& result, double requiredTransferTime, UnitSystem units);
QByteArray bestCsvText(const EscapeProblem& problem, const BestResult& result, double requiredTransferTime, UnitSystem units);
QString bestTable(const EscapeProblem& problem, const BestResult& result, double requiredTransferTime, UnitSystem units);

// ---- optimum ------------------------------------------------------------------------------

// Keys: units, unit_system, vinf, n_burns, required_transfer_time_h (null when time-open),
// recursion (schedule JSON), first_order and true_optimum (status, reason, residual,
// iterations, impulses, gravity_loss, total_impulse, transfer_time_h,
// max_impulse_difference, gravity_loss_difference). `report.recursion.schedule` must be set.
QJsonObject optimumJson(const EscapeProblem& problem, const OptimumReport& report, const Target& target,
                        std::optional<double> transferTime, UnitSystem units);
QByteArray optimumCsvText(const EscapeProblem& problem, const OptimumReport& report, const Target& target,
                          std::optional<double> transferTime, UnitSystem units);
QString optimumTable(const EscapeProblem& problem, const OptimumReport& report, const Target& target,
                     std::optional<double> transferTime, UnitSystem units);

// ---- verify -------------------------------------------------------------------------------

// Keys: units, unit_system, vinf, n_burns, lambda, predicted_loss, total_impulse, steering: a
// map from law name to (status, reason, integrated_loss, predicted_loss, final_vinf,
// propellant_fraction, function_evaluations, burns: k, burn_time_s, integrated_loss,
// predicted_loss, perigee_displacement, predicted_displacement, perigee_drift_deg).
QJsonObject verifyJson(const EscapeProblem& problem, const Schedule& schedule,
                       const std::vector<VerificationResult>& results, UnitSystem units);
QByteArray verifyCsvText(const EscapeProblem& problem, const Schedule& schedule,
                         const std::vector<VerificationResult>& results, UnitSystem units);
QString verifyTable(const EscapeProblem& problem, const Schedule& schedule,
                    const std::vector<VerificationResult>& results, UnitSystem units);

// Trajectory CSV header and rows: steering, t_s, x_<u>, y_<u>, z_<u> (distance unit),
// vx_<u>, vy_<u>, vz_<u> (speed unit), mass_fraction, thrusting (0|1).
QByteArray trajectoryCsvHeader(UnitSystem units);
QByteArray trajectoryCsvRow(SteeringLaw law, const TrajectorySample& sample, UnitSystem units);

// ---- tgo (Copps) --------------------------------------------------------------------------

// Keys: units, unit_system, burn_time_s, delta_v, usable, reason (when not usable),
// integrated (burn_time_s, delta_v, completed, reason when not completed).
QJsonObject tgoJson(const CoppsInput& input, const CoppsEstimate& estimate, const CoppsIntegrated& integrated, UnitSystem units);
QByteArray tgoCsvText(const CoppsInput& input, const CoppsEstimate& estimate, const CoppsIntegrated& integrated, UnitSystem units);
QString tgoTable(const CoppsInput& input, const CoppsEstimate& estimate, const CoppsIntegrated& integrated, UnitSystem units);
// Meter CSV: time_s, estimated_time_to_go_s, true_time_to_go_s, estimated_delta_v_<u>,
// true_delta_v_<u>, velocity_to_be_gained_<u> (speed unit).
QByteArray meterCsvText(const std::vector<MeterSample>& samples, UnitSystem units);

// ---- shared -------------------------------------------------------------------------------

// The JSON document text every report uses: indented, newline-terminated.
QByteArray jsonText(const QJsonObject& object);

// The JSON keys each command writes, the one list that --help prints and that docs/cli.md and
// the written JSON are checked against (tests/cli/test_cli_keys.cpp). Grammar: "a, b{c, d},
// e[f, g]": b an object with keys c and d, e an array of objects with keys f and g. Keys
// appear only where they apply (final_orbit for a bound target, reason on a failure).
// commonJsonKeys: written by every command (tgo has no problem).
QString commonJsonKeys();
// "schedule", "limits", "tradeoff", "best", "optimum", "verify", "design", "depart", "tgo"; empty
// for others.
QString jsonKeys(const QString& command);
// "mu = ..., R = ..., F/W = ..., Isp = ... s": the problem in a table's heading.
QString problemLine(const EscapeProblem& problem, UnitSystem units);
// The "problem" object of every report's JSON: mu, parking_radius, fw, isp_s, exhaust_velocity,
// circular_speed, escape_speed, in the system's units.
QJsonObject problemJson(const EscapeProblem& problem, UnitSystem units);
// The CSV comment line "# mu=...,parking_radius=...,fw=...,isp_s=...\n" every report's CSV has.
QByteArray problemCsvComment(const EscapeProblem& problem, UnitSystem units);
// {"speed": "ft/s", "distance": "mi", ...} for the system.
QJsonObject unitsJson(UnitSystem units);

} // namespace perigee::io
