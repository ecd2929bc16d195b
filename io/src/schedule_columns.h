#pragma once
// Internal to perigee::io: the schedule's columns, shared by the schedule report (JSON, CSV,
// table, TSV), best (which repeats them) and ScheduleTableModel (the GUI's table).

#include "perigee/singleton/model.h"

#include "columns.h"

#include <vector>

namespace perigee::io::schedule {

// One line of the burn table: burn k and the coast after it (none after the last burn).
struct BurnRow {
    const Burn* burn = nullptr;
    const Coast* coast = nullptr;
};

std::vector<BurnRow> burnRows(const Schedule& schedule);

// The totals of a schedule (top-level JSON keys, CSV comment pairs).
const columns::Columns<Schedule>& totalColumns();
// burns[...] of the JSON.
const columns::Columns<Burn>& burnColumns();
// coasts[...] of the JSON.
const columns::Columns<Coast>& coastColumns();
// The burn table (CSV body, aligned table, TSV, GUI): the burn's columns, then its coast's
// prefixed coast_.
const columns::Columns<BurnRow>& burnTableColumns();

} // namespace perigee::io::schedule
