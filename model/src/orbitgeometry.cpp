#include "perigee/model/orbitgeometry.h"

#include <cmath>
#include <numbers>

namespace perigee::model {

PerigeeConic parkingConic(const EscapeProblem& problem)
{
    const double rp = problem.parkingRadius;
    if (!problem.ellipticParking())
        return {rp, 0.0};
    const double ra = problem.parkingApogeeRadius;
    const double e = (ra - rp) / (ra + rp);
    return {rp * (1.0 + e), e};
}

QVector<QPointF> conicPoints(const PerigeeConic& conic, double thetaFrom, double thetaTo, int count)
{
    const double p = conic.semiLatusRectum, e = conic.eccentricity;
    const bool closed = e < 1.0 && thetaTo - thetaFrom >= 2.0 * std::numbers::pi - 1e-12;
    const double a = closed ? p / (1.0 - e * e) : 0.0;
    const double b = closed ? a * std::sqrt(1.0 - e * e) : 0.0;
    QVector<QPointF> points(count);
    for (int i = 0; i < count; ++i) {
        const double u = count > 1 ? thetaFrom + (thetaTo - thetaFrom) * i / (count - 1) : thetaFrom;
        if (closed) {
            points[i] = QPointF(a * (std::cos(u) - e), b * std::sin(u));
        } else {
            const double r = p / (1.0 + e * std::cos(u));
            points[i] = QPointF(r * std::cos(u), r * std::sin(u));
        }
    }
    return points;
}

} // namespace perigee::model
