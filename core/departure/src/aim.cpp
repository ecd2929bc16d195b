#include "common.h"

#include "perigee/base/error.h"
#include "perigee/base/limits.h"
#include "perigee/flight/roots.h"
#include "perigee/singleton/solver.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <utility>
#include <vector>

namespace perigee {

using namespace departure;

namespace {

double angleBetween(const Vector3d& a, const Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

Vector3d unitFromRaDec(double ra, double dec)
{
    return {std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra), std::sin(dec)};
}

// One aim: the schedule or design chosen, the point-mass sweep measured, then each branch's
// ignition point solved (with J2, by a bracket search on DLA at RAAN 0) and flown.
class AimRun {
public:
    AimRun(const EscapeProblem& problem, int burns, const AsymptoteTarget& target, double inclination,
           const DepartureOptions& options)
        : m_problem(problem), m_burns(burns), m_target(target), m_inclination(inclination), m_options(options),
          m_equatorial(std::sin(inclination) < 1e-12), m_targetDirection(unitFromRaDec(target.rightAscension, target.declination))
    {
    }

    DepartureAim run()
    {
        const double dla = m_target.declination;
        m_aim.leastInclination = std::abs(dla);
        const double reach = std::min(m_inclination, pi - m_inclination);
        if (std::abs(dla) > reach + 1e-12 || (m_equatorial && dla != 0.0)) {
            m_aim.status = Status::OutOfRange;
            m_aim.reason = "DLA = " + Reason(degrees(dla)) + " is out of reach of a parking orbit inclined " + degrees(m_inclination) +
                           ": the plane only reaches declinations within +-" + degrees(reach) + "; it needs an inclination of " +
                           degrees(std::abs(dla)) + " to " + degrees(pi - std::abs(dla));
            return m_aim;
        }
        if (!chooseSchedule())
            return m_aim;
        // The point-mass sweep from ignition to asymptote, the same for every plane.
        DepartureOptions pointMass = m_options;
        pointMass.j2 = 0.0;
        const DepartureFlight reference = fly({m_inclination, 0.0, 0.0}, pointMass);
        if (!reference.ok()) {
            m_aim.status = reference.status;
            m_aim.reason = "the point-mass flight failed: " + reference.reason;
            return m_aim;
        }
        const OrbitState p = parkingState(m_problem, {m_inclination, 0.0, 0.0});
        const Vector3d h = p.position.cross(p.velocity).normalized();
        const Vector3d r0 = p.position.normalized();
        m_aim.inPlaneSweep = wrapTwoPi(std::atan2(r0.cross(reference.asymptote).dot(h), r0.dot(reference.asymptote)));
        const std::vector<DepartureBranch> branches = m_equatorial ? std::vector<DepartureBranch>{DepartureBranch::Equatorial}
                                                                   : std::vector<DepartureBranch>{DepartureBranch::Ascending,
                                                                                                  DepartureBranch::Descending};
        for (DepartureBranch branch : branches)
            m_aim.solutions.push_back(aimBranch(branch));
        m_aim.status = Status::NoSolution;
        for (const AimedDeparture& s : m_aim.solutions)
            if (s.ok())
                m_aim.status = Status::Ok;
        if (m_aim.status != Status::Ok)
            m_aim.reason = m_aim.solutions.empty() ? "no solution" : m_aim.solutions.front().reason;
        else if (!m_scheduleNote.empty())
            m_aim.reason = m_scheduleNote; // e.g. Infeasible: the schedule breaks the short-burn limit
        return m_aim;
    }

private:
    DepartureFlight fly(const ParkingOrientation& orientation, const DepartureOptions& o) const
    {
        return m_aim.schedule ? flyDeparture(m_problem, *m_aim.schedule, orientation, o)
                              : flyDesignedDeparture(m_problem, *m_aim.design, orientation, o);
    }

    // Singleton's schedule or the design engine's burns; false (the aim's status and reason
    // set) when there is none to fly.
    bool chooseSchedule()
    {
        m_aim.scheduleKind = m_options.schedule;
        if (m_options.schedule == DepartureSchedule::Singleton) {
            ScheduleResult sr = solveForTarget(m_problem, m_target.energy, m_burns, 0.0);
            m_aim.scheduleStatus = sr.status;
            if (!sr.schedule) {
                m_aim.status = sr.status;
                m_aim.reason = sr.reason;
                return false;
            }
            if (sr.status == Status::Infeasible && !sr.schedule->massOk) {
                // No schedule, his or the design engine's, flies on this little mass.
                m_aim.status = Status::Infeasible;
                m_aim.reason = sr.reason;
                return false;
            }
            if (sr.status == Status::Infeasible) {
                // His schedule assumes short burns (Tb within Tb_max = sqrt(R^3/mu)); flown past
                // that, its losses and timing are no longer his.
                m_aim.status = Status::Infeasible;
                m_aim.reason = "Singleton's schedule breaks his short-burn limit (" + sr.reason +
                               "): fly the design engine's burns instead (" + Reason(Setting::DesignSchedule) + ")";
                return false;
            }
            m_aim.schedule = *sr.schedule;
            if (sr.status != Status::Ok)
                m_scheduleNote = sr.reason;
            return true;
        }
        DesignResult design;
        try {
            design = designDeparture(m_problem, m_target.energy, m_burns, m_options.design);
        } catch (const Error&) {
            throw;
        } catch (const std::exception& error) {
            design.status = Status::NotConverged;
            design.reason = std::string("it could not continue: ") + error.what();
        }
        m_aim.scheduleStatus = design.status;
        if (!design.ok()) {
            m_aim.status = design.status;
            m_aim.reason = "the design engine has no " + Reason(count(m_burns)) + "-burn design: " + design.reason;
            return false;
        }
        m_aim.design = std::move(design);
        return true;
    }

    // The point-mass orientation of a branch, by spherical trigonometry (see the header).
    ParkingOrientation pointMassOrientation(DepartureBranch branch) const
    {
        const double sweep = m_aim.inPlaneSweep;
        const double rla = m_target.rightAscension;
        if (m_equatorial) {
            // RAAN 0; the asymptote's RA is +-(u_inf), + prograde, - retrograde.
            return {m_inclination, 0.0, wrapTwoPi(retrograde() * rla - sweep)};
        }
        const double sinU = std::clamp(std::sin(m_target.declination) / std::sin(m_inclination), -1.0, 1.0);
        const double uInf = branch == DepartureBranch::Ascending ? std::asin(sinU) : pi - std::asin(sinU);
        const double raan = rla - std::atan2(std::cos(m_inclination) * std::sin(uInf), std::cos(uInf));
        return {m_inclination, wrapTwoPi(raan), wrapTwoPi(uInf - sweep)};
    }

    double retrograde() const { return std::cos(m_inclination) < 0.0 ? -1.0 : 1.0; }

    AimedDeparture aimBranch(DepartureBranch branch) const
    {
        AimedDeparture s;
        s.branch = branch;
        s.noJ2 = pointMassOrientation(branch);
        s.orientation = s.noJ2;
        s.asymptoteIfJ2Ignored = m_targetDirection;
        if (m_options.j2 != 0.0 && !aimWithJ2(s))
            return s;
        s.raanBias = m_equatorial ? 0.0 : wrapPi(s.orientation.raan - s.noJ2.raan);
        s.ignitionBias = wrapPi(s.orientation.ignitionArgumentOfLatitude - s.noJ2.ignitionArgumentOfLatitude);
        s.flight = fly(s.orientation, m_options);
        s.status = s.flight.status;
        s.reason = s.flight.reason;
        if (s.flight.ok())
            checkAimed(s);
        return s;
    }

    // With J2: DLA depends on the ignition point only; solve it at RAAN 0, then RAAN = RLA - RA.
    // False (s's status and reason set) when no ignition point is found.
    bool aimWithJ2(AimedDeparture& s) const
    {
        double u = s.noJ2.ignitionArgumentOfLatitude;
        if (!m_equatorial && !solveIgnition(s, u))
            return false;
        const DepartureFlight atZero = fly({m_inclination, 0.0, u}, m_options);
        if (!atZero.ok()) {
            s.status = atZero.status;
            s.reason = atZero.reason;
            return false;
        }
        const double rla = m_target.rightAscension;
        if (m_equatorial) {
            // RA = RA(0) +- u (prograde/retrograde): u = +-(RLA - RA(0)) + u.
            s.orientation = {m_inclination, 0.0, wrapTwoPi(u + retrograde() * wrapPi(rla - atZero.rightAscension))};
        } else {
            s.orientation = {m_inclination, wrapTwoPi(rla - atZero.rightAscension), wrapTwoPi(u)};
        }
        const DepartureFlight ignored = fly(s.noJ2, m_options);
        if (ignored.ok()) {
            s.missIfJ2Ignored = angleBetween(ignored.asymptote, m_targetDirection);
            s.asymptoteIfJ2Ignored = ignored.asymptote;
        } else
            s.missIfJ2Ignored = std::numeric_limits<double>::quiet_NaN();
        return true;
    }

    // The ignition argument of latitude u at RAAN 0 whose J2 flight ends at the target DLA:
    // bracketed outward from the point-mass answer, no further than the branch's own half
    // (u_inf within +-90 deg of its crest), in steps doubling from 0.01 rad, then TOMS 748.
    bool solveIgnition(AimedDeparture& s, double& u) const
    {
        Reason failure;
        Status failureStatus = Status::NoSolution;
        const DepartureBranch branch = s.branch;
        const double direction = branch == DepartureBranch::Ascending ? 1.0 : -1.0; // sign of dDec/du
        const double centre = (branch == DepartureBranch::Ascending ? 0.0 : pi) - m_aim.inPlaneSweep;
        auto gap = [&](double offset) {
            const DepartureFlight f = fly({m_inclination, 0.0, centre + offset}, m_options);
            if (!f.ok()) {
                failure = f.reason;
                failureStatus = f.status;
                return std::numeric_limits<double>::quiet_NaN();
            }
            return direction * (f.declination - m_target.declination);
        };
        const double crest = pi / 2.0;
        const detail::Bracket b = detail::expandBracket(gap, wrapPi(u - centre), -crest, crest, 0.01, 2.0);
        auto failed = [&](Status status, Reason reason) {
            s.status = status;
            s.reason = std::move(reason);
            return false;
        };
        if (!b.finite())
            return failed(failureStatus, "a flight in the ignition-point search failed: " + failure);
        if (b.glo == 0.0) {
            u = centre + b.lo;
            return true;
        }
        if (!b.found)
            return failed(Status::NoSolution, "with J2 the " + Reason(departureBranchName(branch)) +
                                                  " branch does not reach DLA = " + degrees(m_target.declination) +
                                                  " from an orbit inclined " + degrees(m_inclination) +
                                                  " (J2 moves the reachable band); raise the inclination");
        std::pair<double, double> root{b.lo, b.hi};
        int evaluations = 0;
        try {
            root = detail::refineBracket(gap, b.lo, b.hi, b.glo, b.ghi, evaluations, 44, 60);
        } catch (const std::exception& error) {
            // A declination that rounding or a loose tolerance made inconsistent.
            failure = error.what();
            failureStatus = Status::NotConverged;
        }
        if (!failure.empty())
            return failed(failureStatus, "a flight in the ignition-point search failed: " + failure);
        u = centre + 0.5 * (root.first + root.second);
        return true;
    }

    // Measured on the flight returned, as the fuzz harness does.
    void checkAimed(AimedDeparture& s) const
    {
        const double miss = angleBetween(s.flight.asymptote, m_targetDirection);
        const double c3Miss = std::abs(s.flight.c3 / m_target.energy.c3() - 1.0);
        if (!(miss <= limits::departureAimTolerance)) {
            s.status = Status::NotConverged;
            s.reason = "the aimed flight's asymptote is " + Reason(degrees(miss, 7)) + " from the target (more than " +
                       degrees(limits::departureAimTolerance, 7) + "); a tighter integrator tolerance may help";
        } else if (!(c3Miss <= limits::departureC3Tolerance)) {
            s.status = Status::NotConverged;
            s.reason = "the aimed flight ends at C3 " + Reason(ratio(c3Miss, 6)) + " relative from the target (more than " +
                       ratio(limits::departureC3Tolerance, 6) + ")";
        }
    }

    const EscapeProblem& m_problem;
    const int m_burns;
    const AsymptoteTarget& m_target;
    const double m_inclination;
    const DepartureOptions& m_options;
    const bool m_equatorial;
    const Vector3d m_targetDirection;
    Reason m_scheduleNote; // a caveat of an ok schedule, reported with an ok aim
    DepartureAim m_aim;
};

} // namespace

DepartureAim aimDeparture(const EscapeProblem& problem, int burns, const AsymptoteTarget& target, double inclination,
                          const DepartureOptions& options)
{
    problem.validate();
    checkOptions(options, problem);
    const double maxVinf = limits::maxVinfOverEscapeSpeed * problem.escapeSpeed();
    requirePositive("C3", target.energy.c3(), maxVinf * maxVinf, Quantity::C3);
    requireInRange("RLA", target.rightAscension, -limits::maxUnreducedAngle, limits::maxUnreducedAngle, Quantity::Angle);
    requireInRange("DLA", target.declination, -limits::maxDeclination, limits::maxDeclination, Quantity::Angle);
    requireInRange("inclination", inclination, limits::minInclination, limits::maxInclination, Quantity::Angle);
    requireInRange("burns", burns, limits::minBurns, limits::maxBurns);
    if (problem.ellipticParking()) {
        // The aim turns burn 1's ignition point about the circle; an ellipse's perigee is fixed
        // in its orbit, so there the aim is its RAAN and argument of perigee: another problem.
        DepartureAim refused;
        refused.status = Status::NoSolution;
        refused.reason = Reason("the aimed departure solves for burn 1's ignition point on a circular parking orbit; from an "
                                "ellipse it would solve for the RAAN and the argument of perigee instead, which it does not: "
                                "make the parking orbit circular (") + Setting::ParkingApogee + ")";
        return refused;
    }
    return AimRun(problem, burns, target, inclination, options).run();
}

const AimedDeparture* cheapestSolution(const DepartureAim& aim, std::optional<DepartureBranch> branch)
{
    if (!aim.ok())
        return nullptr;
    const AimedDeparture* chosen = nullptr;
    for (const AimedDeparture& s : aim.solutions) {
        if (!s.ok() || (branch && s.branch != *branch))
            continue;
        if (!chosen || s.flight.integratedLoss < chosen->flight.integratedLoss)
            chosen = &s;
    }
    return chosen;
}

} // namespace perigee
