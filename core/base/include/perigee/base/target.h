#pragma once

#include "perigee/base/limits.h"

#include "perigee/base/problem.h"

#include <optional>
#include <string>

// The target orbit's energy: C3 = v^2 - 2 mu/r, twice the specific orbital energy (m^2/s^2).
// C3 = V_inf^2 > 0 is an escape hyperbola, C3 = 0 the parabola, C3 < 0 a bound ellipse whose
// perigee is the parking radius. Singleton's model carries over once V_inf^2 reads C3: the
// final perigee speed is V_P = sqrt(VE^2 + C3) (2.3-4), which enters (2.3-7) and (3.1-3).
namespace perigee {


class Target {
public:
    // V_inf [m/s] >= 0: C3 = V_inf^2.
    static Target fromVinf(double vinf) { return Target(vinf * vinf); }
    // C3 [m^2/s^2].
    static Target fromC3(double c3) { return Target(c3); }
    // A bound ellipse with perigee at the parking radius R and apogee radius [m] >= R:
    // C3 = -mu/a, a = (R + r_a)/2 (vis-viva).
    static Target fromApogeeRadius(const EscapeProblem& problem, double apogeeRadius);

    // The energy of the target orbit with its perigee at R: the impulsive reference (one
    // tangential impulse at R reaches it) and, for a C3 or V_inf target, the flown cut-off.
    double c3() const { return m_c3; }
    bool isBound() const { return m_c3 < 0.0; }
    // sqrt(C3) for C3 >= 0; empty for a bound target.
    std::optional<double> vinf() const;
    // The apogee radius [m] of a target given as one (fromApogeeRadius), else empty. A flight to
    // it cuts its last burn off when the osculating apogee reaches this radius: the finite burns
    // raise the perigee above R, so the flown orbit ends above c3() with the apogee asked for.
    std::optional<double> apogeeRadius() const { return m_apogeeRadius; }
    bool operator==(const Target&) const = default;

private:
    explicit Target(double c3, std::optional<double> apogeeRadius = std::nullopt) : m_c3(c3), m_apogeeRadius(apogeeRadius) {}
    double m_c3 = 0.0;
    std::optional<double> m_apogeeRadius;
};

// Range of the target energy: above the parking circle's own energy, -mu/R (where
// Delta-V_I = 0), up to the V_inf input limit, (limits::maxVinfOverEscapeSpeed VE)^2 = 200 mu/R.
double minTargetC3(const EscapeProblem& problem); // exclusive, m^2/s^2
double maxTargetC3(const EscapeProblem& problem); // inclusive, m^2/s^2
// Throws perigee::Error naming "C3" and its range unless the target is in range and finite.
void validateTarget(const EscapeProblem& problem, const Target& target);
// A V_inf input as a target, Target::fromVinf(vinf), once the problem is valid and 0 <= V_inf <=
// limits::maxVinfOverEscapeSpeed VE; throws perigee::Error naming "V_inf" and its range otherwise.
Target vinfTarget(const EscapeProblem& problem, double vinf);

// A bound final orbit: the target's ellipse (perigee at R, finalOrbit below) or the
// osculating ellipse of a flown state (kepler::boundOrbitOf), whose perigee the finite burns
// raised above R. Empty for C3 >= 0 (no final ellipse).
struct FinalOrbit {
    double semiMajorAxis = 0.0; // m, -mu/C3
    double perigeeRadius = 0.0; // m: R for the target's ellipse
    double apogeeRadius = 0.0;  // m, 2a - r_p
    double period = 0.0;        // s, 2 pi sqrt(a^3/mu)
};
std::optional<FinalOrbit> finalOrbit(const EscapeProblem& problem, const Target& target);

// C3 reached when the perigee speed at R is V0 + totalImpulse [m/s]: (V0 + x)^2 - VE^2, V0 the
// parking orbit's speed at R (EscapeProblem::parkingPerigeeSpeed).
double c3FromTotalImpulse(const EscapeProblem& problem, double totalImpulse);

} // namespace perigee
