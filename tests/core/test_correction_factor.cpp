// Singleton (2.1-3): the moment correction factor f = (6/u)(coth(u/2) - 2/u), u = dV/c.
// Checked against the closed form evaluated in long double (64-bit mantissa: its cancellation
// costs ~1e-19/u^2, below double rounding for u >= 0.05; tolerance 2e-15, ten ulps), against the limit f -> 1 with
// 1 - f ~ u^2/60 (the leading term of coth's Laurent series), and for continuity where the
// implementation switches from series to closed form.

#include "perigee/singleton/model.h"

#include <QtTest>

#include <cmath>

using namespace perigee;

class TestCorrectionFactor : public QObject {
    Q_OBJECT
private slots:
    void matchesLongDoubleClosedForm_data();
    void matchesLongDoubleClosedForm();
    void tendsToOneAsImpulseVanishes();
    void continuousAcrossSeriesSwitch();
};

static long double closedForm(long double u)
{
    return (6.0L / u) * (1.0L / std::tanh(0.5L * u) - 2.0L / u);
}

void TestCorrectionFactor::matchesLongDoubleClosedForm_data()
{
    QTest::addColumn<double>("u");
    for (double u : {0.05, 0.0832, 0.0999, 0.1001, 0.2, 0.5, 0.999, 1.001, 2.0, 5.0})
        QTest::newRow(qPrintable(QString::number(u))) << u;
}

void TestCorrectionFactor::matchesLongDoubleClosedForm()
{
    QFETCH(double, u);
    const double c = 7848.0; // m/s, any exhaust velocity: f depends on dV/c only
    const double f = correctionFactor(u * c, c);
    const auto reference = static_cast<double>(closedForm(static_cast<long double>(u * c) / c));
    QVERIFY2(std::abs(f - reference) <= 2e-15, qPrintable(QStringLiteral("f = %1, long double %2").arg(f, 0, 'g', 17).arg(reference, 0, 'g', 17)));
}

void TestCorrectionFactor::tendsToOneAsImpulseVanishes()
{
    // 1 - f = u^2/60 - u^4/2520 + ..., so (1 - f)/(u^2/60) = 1 - u^2/42 + ...
    for (double u = 0.1; u > 1e-7; u /= 3.0) {
        const double f = correctionFactor(u, 1.0);
        QVERIFY(f < 1.0);
        const double ratio = (1.0 - f) / (u * u / 60.0);
        if (u > 1e-4) // below, 1 - f is within a few ulps of 1 and the ratio is rounding noise
            QVERIFY2(std::abs(ratio - (1.0 - u * u / 42.0)) < 1e-6 + 1e-16 / (u * u / 60.0),
                     qPrintable(QStringLiteral("u = %1: ratio %2").arg(u).arg(ratio, 0, 'g', 12)));
        QVERIFY(std::abs(1.0 - f) <= u * u / 60.0 + 1e-16);
    }
    QCOMPARE(correctionFactor(1e-300, 1.0), 1.0);
}

void TestCorrectionFactor::continuousAcrossSeriesSwitch()
{
    for (double u : {1.0, 0.1, 0.5}) {
        const double below = correctionFactor(std::nextafter(u, 0.0), 1.0); // one ulp apart: the slope (-u/30) adds nothing
        const double above = correctionFactor(std::nextafter(u, 2.0), 1.0);
        QVERIFY2(std::abs(below - above) < 3e-15, qPrintable(QString::number(below - above)));
    }
}

QTEST_APPLESS_MAIN(TestCorrectionFactor)
#include "test_correction_factor.moc"
