#pragma once

#include "perigee/base/problem.h"

#include <QPointF>
#include <QVector>

namespace perigee::model {

// A conic with its focus at the origin and its perigee on +x: r = p / (1 + e cos(theta)),
// Singleton Fig. 1.1. Any length unit (the points are in p's).
struct PerigeeConic {
    double semiLatusRectum = 0.0; // p
    double eccentricity = 0.0;    // e
};

// The parking orbit: the circle of radius R (e = 0, p = R), or the ellipse from R to r_a,
// e = (r_a - R)/(r_a + R), p = R (1 + e), its perigee (where every burn is centred) on +x.
PerigeeConic parkingConic(const EscapeProblem& problem);

// `count` points of the conic from true anomaly thetaFrom to thetaTo (rad), motion
// counter-clockwise. A whole ellipse (e < 1, thetaTo - thetaFrom >= 2 pi) is sampled uniformly
// in eccentric anomaly from perigee (x = a (cos E - e), y = b sin E), which spaces points
// evenly along both ends of a long ellipse; an odd count puts a point on the apogee. Any other
// arc (an open branch) is sampled uniformly in true anomaly.
QVector<QPointF> conicPoints(const PerigeeConic& conic, double thetaFrom, double thetaTo, int count);

} // namespace perigee::model
