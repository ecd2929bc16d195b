// Bad input to the propagator: a perigee::Error naming the parameter; outcomes that are not
// errors (an orbit escaping early) come back with a Status and reason.
#include "perigee/base/error.h"
#include "perigee/singleton/verify.h"
#include "thesisschedule.h"

#include <QtTest>

using namespace perigee;

Q_DECLARE_METATYPE(perigee::PropagationOptions)

namespace {
QString messageOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const Error& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}
} // namespace

class TestTruthBadInput : public QObject {
    Q_OBJECT
private slots:
    void options_data()
    {
        QTest::addColumn<PropagationOptions>("options");
        QTest::addColumn<QString>("names");
        PropagationOptions o;
        o.relativeTolerance = 0.0;
        QTest::newRow("tolerance 0") << o << "relativeTolerance";
        o.relativeTolerance = 0.5;
        QTest::newRow("tolerance big") << o << "relativeTolerance";
        o = {};
        o.absoluteTolerance = NAN;
        QTest::newRow("abs NaN") << o << "absoluteTolerance";
        o = {};
        o.samplesPerBurn = -1;
        QTest::newRow("samples") << o << "samplesPerBurn";
        o = {};
        o.samplesPerCoast = 1000000;
        QTest::newRow("coast samples") << o << "samplesPerCoast";
        o = {};
        o.timingOffset = 1e9;
        QTest::newRow("timing") << o << "timingOffset";
    }
    void options()
    {
        QFETCH(PropagationOptions, options);
        QFETCH(QString, names);
        const Schedule schedule = truthtest::thesisFiveBurnSchedule();
        const QString m = messageOf([&] { verifySchedule(appendixBProblem(), schedule, options); });
        QVERIFY2(m.contains(names) && m.contains("range"), qPrintable(m));
    }

    void scheduleAndProblem()
    {
        Schedule empty;
        empty.vinf = 1000.0;
        QVERIFY(messageOf([&] { verifySchedule(appendixBProblem(), empty); }).contains("schedule"));
        EscapeProblem bad = appendixBProblem();
        bad.specificImpulse = -1.0;
        QVERIFY(!messageOf([&] { verifySchedule(bad, truthtest::thesisFiveBurnSchedule()); }).isEmpty());
        QVERIFY(messageOf([] { steeringLawFromString("sideways"); }).contains("steering"));
        QCOMPARE(steeringLawFromString("Tangent"), SteeringLaw::Tangent);
        for (SteeringLaw law : {SteeringLaw::Primer, SteeringLaw::Tangent, SteeringLaw::Inertial})
            QCOMPARE(steeringLawFromString(steeringLawName(law)), law);
    }

    // A schedule whose burns escape before the last one: a status, not an exception or NaN.
    void earlyEscapeIsAnOutcome()
    {
        const EscapeProblem problem = appendixBProblem();
        Schedule s = truthtest::thesisFiveBurnSchedule();
        const std::vector<double> impulses{6000.0, 6000.0}; // m/s: the first alone escapes
        s = evaluateSchedule(problem, impulses);
        const VerificationResult r = verifySchedule(problem, s);
        QVERIFY(!r.ok());
        QVERIFY(!r.reason.empty());
    }
};

QTEST_APPLESS_MAIN(TestTruthBadInput)
#include "test_truth_bad_input.moc"
