// QBENCHMARK median of the loss-against-total-time view's computation (model::
// computeDesignTradeoff, what its background job runs): the Mars case, Earth 407 km, F/W 0.15,
// Isp 900 s, C3 10 km^2/s^2, N = 1..6 at 12 allowed times from 4 h to 48 h with each time-open
// design, then the best N within 24 h. Target <= 2 s on the project's 2-core machine. Prints
// the designs' right-hand-side evaluations.
#include "perigee/model/designtradeoff.h"

#include <QtTest>

using namespace perigee;

namespace {

model::DesignTradeoffRequest marsView()
{
    model::DesignTradeoffRequest r;
    const CentralBody* earth = findBody("earth");
    r.problem = {earth->gravitationalParameter, earth->radius + 407.0e3, 0.15, 900.0, earth->radius};
    r.problem.sphereOfInfluence = earth->sphereOfInfluence;
    r.problem.defaultMaxApogeeAltitude = earth->defaultMaxApogeeAltitude;
    r.target = perigee::Target::fromC3(10.0e6);
    r.minBurns = 1;
    r.maxBurns = 6;
    r.sweepTime = 48.0 * 3600.0;
    r.times = 12;
    r.requiredTime = 24.0 * 3600.0;
    return r;
}

} // namespace

class BenchTimeSweep : public QObject {
    Q_OBJECT
private slots:
    void marsOneToSixAtTwelveTimes()
    {
        model::DesignTradeoffResult r;
        QBENCHMARK { r = model::computeDesignTradeoff(marsView()); }
        long evaluations = 0;
        int designs = 0;
        for (const DesignTimeSweep& n : r.sweep) {
            evaluations += n.open.functionEvaluations;
            for (const DesignResult& d : n.designs)
                evaluations += d.functionEvaluations;
            designs += static_cast<int>(n.designs.size()) + 1;
        }
        QVERIFY(r.choice.best);
        qInfo("%d swept points (copies of the time-open design included), about %ld RHS evaluations; best N within 24 h: %d",
              designs, evaluations, r.choice.best->burns);
    }
};

QTEST_GUILESS_MAIN(BenchTimeSweep)
#include "bench_timesweep.moc"
