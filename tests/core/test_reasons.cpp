// Reasons carry their amounts in SI and are rendered in the unit system asked for: one system's
// unit only, never both. Expected texts come from the exact foot (0.3048 m, International
// Yard and Pound Agreement 1959) and the statute mile (1609.344 m), and from Singleton's
// 5000 ft/s target (Table 3.1), not from the code under test.

#include "perigee/base/error.h"
#include "perigee/base/problem.h"
#include "perigee/base/reason.h"
#include "perigee/singleton/solver.h"

#include <QtTest>

#include <cmath>
#include <string>

using namespace perigee;

namespace {
const double foot = 0.3048;
const double mile = 1609.344;

bool has(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }
} // namespace

class TestReasons : public QObject {
    Q_OBJECT
private slots:
    // 5000 ft/s = 1524 m/s exactly; 100 mi = 160.9344 km exactly.
    void amountsInEitherSystem()
    {
        const Reason r = "V_inf = " + Reason(decimals(5000.0 * foot, Quantity::Speed, 1)) + ", floor at " +
                         significant(100.0 * mile, Quantity::Distance, 7);
        QCOMPARE(r.text(UnitSystem::SI), std::string("V_inf = 1524.0 m/s, floor at 160.9344 km"));
        QCOMPARE(r.text(UnitSystem::Thesis), std::string("V_inf = 5000.0 ft/s, floor at 100 mi"));
        // A range's lower end is bare: the unit is said once.
        const Reason range = "from " + Reason(bare(decimals(0.0, Quantity::Speed, 1))) + " to " +
                             decimals(3048.0, Quantity::Speed, 1);
        QCOMPARE(range.text(UnitSystem::Thesis), std::string("from 0.0 to 10000.0 ft/s"));
    }

    // A reason quoting another keeps the other's amounts (and settings), so the composite is
    // still rendered in one system.
    void compositionKeepsAmounts()
    {
        const Reason inner = "burn 2 lost " + Reason(decimals(30.48, Quantity::Speed, 2)) + " (" + Setting::MaxEvaluations + ")";
        Reason outer = "the flight failed: " + inner;
        outer += "; see " + Reason(Setting::SteeringOrder);
        auto names = [](Setting s) { return s == Setting::MaxEvaluations ? std::string("--budget") : std::string("--order"); };
        QCOMPARE(outer.text(UnitSystem::Thesis, names), std::string("the flight failed: burn 2 lost 100.00 ft/s (--budget); see --order"));
        QCOMPARE(outer.text(UnitSystem::SI, names), std::string("the flight failed: burn 2 lost 30.48 m/s (--budget); see --order"));
        QCOMPARE(outer.text(UnitSystem::SI), std::string("the flight failed: burn 2 lost 30.48 m/s (maxFunctionEvaluations); see steeringOrder"));
        QVERIFY(Reason(std::string()).empty());
        QVERIFY(!inner.empty());
        // Built piece by piece or at once, the same reason.
        QCOMPARE(Reason("a") + "b" + "c", Reason("abc"));
    }

    // Counts and ratios have no unit and read the same in either system; a symbol is core's
    // ASCII unless the edge writes it its own way.
    void countsRatiosAndSymbols()
    {
        const Reason r = "burn " + Reason(count(12)) + " of " + count(10'000'000'000LL) + ", residual " + ratio(1.2345e-9, 3) +
                         " at " + Symbol::Lambda + " for " + Symbol::Vinf;
        const std::string ascii = "burn 12 of 10000000000, residual 1.23e-09 at lambda for V_inf";
        QCOMPARE(r.text(UnitSystem::SI), ascii);
        QCOMPARE(r.text(UnitSystem::Thesis), ascii);
        auto noSettings = [](Setting) { return std::string(); };
        auto greek = [](Symbol s) { return std::string(s == Symbol::Lambda ? "L" : "V8"); };
        QCOMPARE(r.text(UnitSystem::SI, noSettings, greek), std::string("burn 12 of 10000000000, residual 1.23e-09 at L for V8"));
    }

    // An angle is SI in rad and shown in degrees in either system: pi/4 rad is 45 deg exactly.
    void anglesInDegrees()
    {
        const Reason r = "DLA = " + Reason(decimals(std::atan(1.0), Quantity::Angle, 4));
        QCOMPARE(r.text(UnitSystem::SI), std::string("DLA = 45.0000 deg"));
        QCOMPARE(r.text(UnitSystem::Thesis), std::string("DLA = 45.0000 deg"));
    }

    // The budget reason names the setting as a piece, so each edge names its own option.
    void oneEvaluationBudgetReason()
    {
        const Reason r = evaluationBudgetReason("the integration", 5'000'000);
        QCOMPARE(r.text(UnitSystem::Thesis),
                 std::string("the integration used its budget of 5000000 right-hand-side evaluations (maxFunctionEvaluations)"));
        auto cli = [](Setting) { return std::string("--max-evaluations"); };
        QCOMPARE(r.text(UnitSystem::SI, cli),
                 std::string("the integration used its budget of 5000000 right-hand-side evaluations (--max-evaluations)"));
        QCOMPARE(evaluationBudgetReason("the design", 1000, false).text(),
                 std::string("the design used its budget of 1000 right-hand-side evaluations"));
    }

    // A range error keeps its parameter's symbol as a piece; what() is core's ASCII in SI. The
    // numbers are amounts (6 significant digits) of the parameter's quantity, so an edge writes
    // them in its units: 2e12 m / 0.3048 m/ft = 6.56168e12 ft, 1e12 m = 3.28084e12 ft.
    void rangeErrorKeepsItsSymbol()
    {
        try {
            requireInRange("recursion " + Reason(Symbol::Lambda), 2.0e12, -1.0e12, 1.0e12, Quantity::Lambda);
            QFAIL("no error thrown");
        } catch (const Error& e) {
            QCOMPARE(std::string(e.what()), std::string("recursion lambda = 2e+12 m is out of range: it must be >= -1e+12 and <= 1e+12 m"));
            auto noSettings = [](Setting) { return std::string(); };
            auto greek = [](Symbol) { return std::string("L"); };
            QCOMPARE(e.message().text(UnitSystem::SI, noSettings, greek),
                     std::string("recursion L = 2e+12 m is out of range: it must be >= -1e+12 and <= 1e+12 m"));
            QCOMPARE(e.message().text(UnitSystem::Thesis, noSettings, greek),
                     std::string("recursion L = 6.56168e+12 ft is out of range: it must be >= -3.28084e+12 and <= 3.28084e+12 ft"));
        }
        QVERIFY_THROWS_EXCEPTION(Error, requirePositive("transfer time", 0.0, 1.0, Quantity::Time));
        requirePositive("transfer time", 1.0, 1.0, Quantity::Time);
    }

    // A range on a setting names it as the edge does: 30 h is 108000 s, over a 100000 s bound.
    void rangeErrorNamesItsSetting()
    {
        try {
            requireAbove(Setting::MaxTotalTime, 108000.0, 0.0, 100000.0, Quantity::Hours);
            QFAIL("no error thrown");
        } catch (const Error& e) {
            auto cli = [](Setting s) { return std::string(s == Setting::MaxTotalTime ? "--max-total-time" : "?"); };
            QCOMPARE(e.message().text(UnitSystem::SI, cli),
                     std::string("--max-total-time = 30 h is out of range: it must be > 0 and <= 27.7778 h"));
        }
    }

    // Core's own reason: no 5-burn schedule with lambda = -6200 ft reaches 5000 ft/s
    // (test_solver_properties shows the family's reach falls below it). -6200 ft = -1889.76 m.
    void scheduleReasonInTheUnitsAsked()
    {
        const ScheduleResult r = solveForTarget(appendixBProblem(), Target::fromVinf(5000.0 * foot), 5, -6200.0 * foot);
        QCOMPARE(r.status, Status::OutOfRange);
        const std::string si = r.reason.text(UnitSystem::SI);
        const std::string thesis = r.reason.text(UnitSystem::Thesis);
        QVERIFY2(has(si, "lambda = -1889.76 m reaches V_inf = 1524.0 m/s"), si.c_str());
        QVERIFY2(has(si, "m/s") && !has(si, "ft"), si.c_str());
        QVERIFY2(has(thesis, "lambda = -6200 ft reaches V_inf = 5000.0 ft/s"), thesis.c_str());
        // The symbols are pieces an edge may write its own way.
        auto noSettings = [](Setting) { return std::string(); };
        auto greek = [](Symbol s) { return std::string(s == Symbol::Lambda ? "L" : "V8"); };
        const std::string own = r.reason.text(UnitSystem::Thesis, noSettings, greek);
        QVERIFY2(has(own, "L = -6200 ft reaches V8 = 5000.0 ft/s"), own.c_str());
        QVERIFY2(has(thesis, "ft/s") && !has(thesis, "m/s"), thesis.c_str());
        // The family's reach is quoted in the same unit: its upper end is below the target.
        QVERIFY2(has(thesis, "V_inf from ") && has(thesis, " ft/s; "), thesis.c_str());
    }
};

QTEST_GUILESS_MAIN(TestReasons)
#include "test_reasons.moc"
