// OrbitView: the parking circle at R, coast ellipses with perigee R and apogee 2a - R for the
// semimajor axes printed in Figure 4.8, the departure hyperbola from perigee R, equal aspect
// on any size and after a zoom, burn arcs from the integrated trajectory (one per burn),
// and both unit systems on the axes.

#include "plot_fixtures.h"

#include "perigee/singleton/verify.h"
#include "perigee/widgets/orbitview.h"

#include <cmath>
#include <numbers>

using namespace perigee;
using namespace perigee::widgets;

namespace {
void radiusRange(QCPCurve* curve, double& rMin, double& rMax)
{
    rMin = std::numeric_limits<double>::infinity();
    rMax = 0.0;
    for (auto it = curve->data()->constBegin(); it != curve->data()->constEnd(); ++it) {
        if (std::isnan(it->key))
            continue;
        const double r = std::hypot(it->key, it->value);
        rMin = std::min(rMin, r);
        rMax = std::max(rMax, r);
    }
}
} // namespace

class TestOrbitView : public QObject {
    Q_OBJECT
private slots:
    // A zoom is kept while the schedule changes; Home (or a double-click)
    // frames every orbit again, exactly as a fresh view frames the same schedule.
    void zoomKeptAcrossChangesAndHomeResets()
    {
        OrbitView view;
        view.resize(600, 500);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setOrbits(fixtures::appendixB(), fixtures::figure48Schedule(0.0), UnitSystem::Thesis);
        view.plot()->replot();
        QVERIFY(!view.isUserView());
        // Zoom in 4x about the parking orbit, as the wheel does.
        view.plot()->xAxis->scaleRange(0.25, 0.0);
        view.plot()->yAxis->scaleRange(0.25, 0.0);
        view.plot()->replot();
        QVERIFY(view.isUserView());
        const QCPRange zoomedX = view.plot()->xAxis->range(), zoomedY = view.plot()->yAxis->range();
        // A parameter change (the lambda = -5000 ft schedule of Figure 4.8): the view stays.
        const Schedule other = fixtures::figure48Schedule(-5000.0);
        view.setOrbits(fixtures::appendixB(), other, UnitSystem::Thesis);
        view.plot()->replot();
        QCOMPARE(view.plot()->xAxis->range(), zoomedX);
        QCOMPARE(view.plot()->yAxis->range(), zoomedY);
        // Home: the automatic frame, the one a fresh view gives the same schedule.
        OrbitView fresh;
        fresh.resize(600, 500);
        fresh.show();
        QVERIFY(QTest::qWaitForWindowExposed(&fresh));
        fresh.setOrbits(fixtures::appendixB(), other, UnitSystem::Thesis);
        fresh.plot()->replot();
        view.plot()->setFocus();
        QTest::keyClick(view.plot(), Qt::Key_Home);
        view.plot()->replot();
        QVERIFY(!view.isUserView());
        QCOMPARE(view.plot()->xAxis->range(), fresh.plot()->xAxis->range());
        QCOMPARE(view.plot()->yAxis->range(), fresh.plot()->yAxis->range());
        // Zoomed again, a double-click resets too; later changes are framed automatically.
        view.plot()->xAxis->scaleRange(0.5, 0.0);
        view.plot()->replot();
        QVERIFY(view.isUserView());
        const QPoint centre = view.plot()->axisRect()->rect().center();
        QTest::mouseDClick(view.plot(), Qt::LeftButton, Qt::NoModifier, centre);
        view.plot()->replot();
        QVERIFY(!view.isUserView());
        QCOMPARE(view.plot()->xAxis->range(), fresh.plot()->xAxis->range());
    }

    void conicsOfFigure48()
    {
        const Schedule s = fixtures::figure48Schedule(0.0);
        OrbitView view;
        view.setOrbits(fixtures::appendixB(), s, UnitSystem::Thesis);
        QVERIFY(view.parkingCurve());
        QVERIFY(view.hyperbolaCurve());
        QCOMPARE(view.coastCurves().size(), 4);  // N - 1 coasts
        QCOMPARE(view.plot()->plottableCount(), 1 + 4 + 1);
        QVERIFY(view.burnArcCurves().isEmpty());
        double rMin = 0, rMax = 0;
        radiusRange(view.parkingCurve(), rMin, rMax);
        QVERIFY(std::abs(rMin - 4063.2) < 1e-6 && std::abs(rMax - 4063.2) < 1e-6); // Appendix B, mi
        const auto rows = fixtures::readCsv("figure-4.8.csv");
        int k = 0;
        for (const auto& row : rows) {
            if (row.at(QStringLiteral("lambda")) != QLatin1String("0"))
                continue;
            radiusRange(view.coastCurves()[k], rMin, rMax);
            const double a = row.at(QStringLiteral("coast_a_mi")).toDouble();
            QVERIFY(std::abs(rMin - 4063.2) < 1e-6);       // perigee on the parking circle
            QVERIFY2(std::abs(rMax - (2 * a - 4063.2)) < 3.0, qPrintable(QString::number(rMax))); // a printed to 1 mi
            ++k;
        }
        QCOMPARE(k, 4);
        // The hyperbola leaves from perigee (R, 0).
        const auto first = view.hyperbolaCurve()->data()->constBegin();
        QVERIFY(std::abs(first->key - 4063.2) < 1e-6 && std::abs(first->value) < 1e-9);
        QVERIFY(view.plot()->xAxis->label().contains(QStringLiteral("(mi)")));
        view.setUnits(UnitSystem::SI);
        QVERIFY(view.plot()->yAxis->label().contains(QStringLiteral("(km)")));
        radiusRange(view.parkingCurve(), rMin, rMax);
        QVERIFY(std::abs(rMax - 4063.2 * 1.609344) < 1e-6); // statute mile = 1.609344 km exactly
    }

    void equalAspect()
    {
        OrbitView view;
        view.setOrbits(fixtures::appendixB(), fixtures::figure48Schedule(0.0), UnitSystem::SI);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        for (QSize size : {QSize(900, 400), QSize(400, 900), QSize(640, 641)}) {
            view.resize(size);
            QCoreApplication::processEvents();
            view.plot()->replot();
            QVERIFY2(std::abs(view.xScale() / view.yScale() - 1.0) < 1e-9,
                     qPrintable(QStringLiteral("%1x%2: %3 vs %4").arg(size.width()).arg(size.height()).arg(view.xScale()).arg(view.yScale())));
            // Every curve stays in view after framing: the parking circle's extent fits.
            QVERIFY(view.plot()->xAxis->range().contains(6539.0) || view.plot()->xAxis->range().upper > 6539.0);
        }
        // A zoom that distorts the ratio is squared up on the next replot.
        view.plot()->xAxis->setRange(6000, 7000);
        view.plot()->yAxis->setRange(-100, 100);
        view.plot()->replot();
        QVERIFY(std::abs(view.xScale() / view.yScale() - 1.0) < 1e-9);
        QVERIFY(view.plot()->xAxis->range().contains(6500)); // kept the user's region
    }

    void burnArcsFromSamples()
    {
        // Three thrusting runs on a circle of radius 7000 km, the first centred at 30 degrees:
        // the view rotates the path so that the first burn's centroid lies on +x.
        std::vector<TrajectorySample> samples;
        const double radius = 7.0e6;
        double t = 0.0;
        auto add = [&](double degrees, bool thrusting) {
            TrajectorySample s;
            const double a = degrees * std::numbers::pi / 180.0;
            s.time = t;
            t += 1.0;
            s.position = Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), 0.0);
            s.thrusting = thrusting;
            samples.push_back(s);
        };
        for (int i = 0; i <= 10; ++i) add(25.0 + i, true);     // centroid at 30 deg
        for (int i = 1; i < 20; ++i) add(35.0 + 10.0 * i, false);
        for (int i = 0; i <= 10; ++i) add(25.0 + i, true);
        for (int i = 1; i < 20; ++i) add(35.0 + 10.0 * i, false);
        for (int i = 0; i <= 10; ++i) add(25.0 + i, true);
        OrbitView view;
        view.setOrbits(fixtures::appendixB(), fixtures::figure48Schedule(0.0), UnitSystem::SI);
        view.setTrajectory(samples);
        QCOMPARE(view.burnArcCurves().size(), 3);
        QVERIFY(view.coastPathCurve());
        QCPCurve* arc = view.burnArcCurves().front();
        QCOMPARE(arc->dataCount(), 11);
        const auto mid = arc->data()->at(5);
        QVERIFY(std::abs(mid->value) < 1e-6);                 // on the x axis
        QVERIFY(std::abs(mid->key - 7000.0) < 1e-6);           // km
        QVERIFY(arc->pen().color() != view.coastCurves().front()->pen().color());
        view.setTrajectory({});
        QVERIFY(view.burnArcCurves().isEmpty());
    }

    void integratedTrajectoryHasOneArcPerBurn()
    {
        const EscapeProblem problem = fixtures::appendixB();
        const Schedule s = fixtures::figure48Schedule(0.0);
        std::vector<TrajectorySample> samples;
        const VerificationResult r = verifySchedule(problem, s, {}, [&](const TrajectorySample& x) { samples.push_back(x); });
        QVERIFY2(r.ok(), r.reason.text().c_str());
        OrbitView view;
        view.setOrbits(problem, s, UnitSystem::Thesis);
        view.setTrajectory(samples);
        QCOMPARE(view.burnArcCurves().size(), s.burnCount());
        // Each arc stays near perigee: within the perigee displacements (tens of miles) and the
        // climb of the last burn, well below the smallest coast apogee (2 x 4831 - 4063 mi).
        for (QCPCurve* arc : view.burnArcCurves()) {
            double rMin = 0, rMax = 0;
            radiusRange(arc, rMin, rMax);
            QVERIFY2(rMin > 4000.0 && rMax < 4500.0, qPrintable(QStringLiteral("%1..%2").arg(rMin).arg(rMax)));
        }
    }
};

QTEST_MAIN(TestOrbitView)
#include "test_orbit_view.moc"
