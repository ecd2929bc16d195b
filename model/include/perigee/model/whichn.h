#pragma once

#include "perigee/io/which_n_report.h"
#include "perigee/model/designsweep.h"
#include "perigee/model/workbenchmodel.h"

#include <map>

namespace perigee::model {

// The "which N" table of the workbench's current case: one row per N from minBurns to
// maxBurns (the Loss against N range). Each row's Singleton schedule (time-open) and design
// come from the sweep's point for that N (`points`: the current case's, empty while it is
// being designed); in Required-T_s mode its loss at T_s and the best N come from the results'
// bestForTransferTime, the question perigee-cli best answers. Nothing is computed here but
// the rows' maxima and the flags: an apogee beyond the body's sphere of influence (where a
// coast's period is no two-body time) or above the design's apogee cap.
io::WhichNTable whichNTable(const WorkbenchResults& results, const std::map<int, DesignSweepPoint>& points, int minBurns,
                            int maxBurns);

} // namespace perigee::model
