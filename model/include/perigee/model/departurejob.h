#pragma once

#include "perigee/base/problem.h"
#include "perigee/departure/departure.h"
#include "perigee/io/session.h"

#include <QString>

#include <optional>
#include <string>

namespace perigee::model {

// What the departure panel asks besides the workbench's target and N: part of the workbench
// settings (saved in the session, edited through the undo stack).
using io::DepartureSettings;

// One aimed departure as the panel shows it.
struct DepartureAnswer {
    DepartureAim aim;
    // What was aimed: the flight is flown again from these (departureSegments).
    EscapeProblem problem;
    std::string bodyKey;
    DepartureOptions options;
    Reason error;     // a broken precondition, as perigee::Error said it
    QString j2Text;   // the gravity model flown: "J2 = 0.00108262668 (source)", or why point mass
};

// aimDeparture to the workbench's target (an escape: C3 > 0) on its N burns, for the settings,
// from the problem's parking orbit, in the J2 field of the body `bodyKey` (findOblateness) when
// settings.j2 asks for it and the body has a model. Runs for seconds: the panel calls it on a
// BackgroundJob.
DepartureAnswer aimForSettings(const EscapeProblem& problem, const std::string& bodyKey, const Target& target, int burns,
                               const DepartureSettings& settings);

// The flown branch's Δv: the sum of its burns' impulses c ln(m_start/m_end), m/s.
double departureDeltaV(const DepartureFlight& flight);

// Which flown branch costs less (least gravity loss, core's cheapestSolution) and by how much
// less loss than the other flown branch; none unless two branches flew.
struct BranchSaving {
    DepartureBranch cheaper = DepartureBranch::Ascending;
    DepartureBranch dearer = DepartureBranch::Descending;
    double lossSaved = 0.0; // m/s, >= 0
};
std::optional<BranchSaving> branchSaving(const DepartureAim& aim);

} // namespace perigee::model
