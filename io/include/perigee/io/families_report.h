#pragma once

#include "perigee/base/problem.h"
#include "perigee/base/units.h"
#include "perigee/singleton/families.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

// The `families` report (perigee-cli families, and the workbench's families figures' data): the
// time-open scan of Figures 4.1/4.2 and the per-N series of Figures 3.1/3.2 (approximate) and
// 4.3/4.4 (optimal). Rendered as JSON, CSV and an aligned table from one description of its
// columns (families_report.cpp).
namespace perigee::io {

// Keys: units, unit_system, problem, max_burn_time_s, scan[n, points[dv1, vinf, transfer_time_h,
// gravity_loss, short_burn_ok]], by_burns[vinf, optimal[n, status, gravity_loss, transfer_time_h,
// short_burn_ok], approximate[...the same]].
QJsonObject familiesJson(const EscapeProblem& problem, const FamiliesData& data, UnitSystem units);
// '#' comment lines (problem, Tb_max), then one tidy table: a row per scan point (figure "scan",
// Figures 4.1/4.2) and per N of each V_inf series (figure "optimal", Figures 4.3/4.4, or
// "approximate", Figures 3.1/3.2), with the columns figure, n, vinf, dv1 (scan only),
// transfer_time_h, gravity_loss, short_burn_ok, status (series only).
// `figures` keeps only the scan rows or only the series rows (the data of one figure pair).
enum class FamiliesFigures { All, Scan, ByBurns };
QByteArray familiesCsvText(const EscapeProblem& problem, const FamiliesData& data, UnitSystem units,
                           FamiliesFigures figures = FamiliesFigures::All);
// Each family's extent in the scan, then loss and T_s against N for each V_inf.
QString familiesTable(const EscapeProblem& problem, const FamiliesData& data, UnitSystem units);

} // namespace perigee::io
