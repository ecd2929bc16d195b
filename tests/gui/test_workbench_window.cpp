// The workbench's views as a user meets them: the opening case, the presets, the banners, the
// dimmed plots that never mix two problems, legends off the data, units, background results.
// What the plots hold is checked against the core's answer and Singleton's Figure 4.8.

#include "gui_harness.h"

#include "perigee/singleton/solver.h"
#include "perigee/widgets/orbitview.h"
#include "perigee/widgets/parameterpanel.h"
#include "perigee/widgets/tradeoffchart.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QComboBox>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStandardPaths>

#include <cmath>

using namespace perigee;
using namespace perigee::model;
using namespace perigee::widgets;
using guitest::burnExtents;
using guitest::compareWithCore;
using guitest::kFoot;
using guitest::selectCombo;
using guitest::typeInto;

class TestWorkbenchWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void opensOnFigure48TimeOpenSchedule()
    {
        auto w = guitest::makeWindow();
        const auto rows = guitest::figure48();
        QVERIFY(!rows.empty());
        const auto extents = burnExtents(w->scheduleChart());
        QCOMPARE(static_cast<int>(extents.size()), 5);
        int checked = 0;
        for (const auto& row : rows) {
            if (row.lambdaFt != 0.0)
                continue;
            // Figure 4.8 prints Delta-V_Ik to 4 figures: agree within 0.2 %.
            const double width = extents[row.k - 1].second - extents[row.k - 1].first;
            QVERIFY2(std::fabs(width - row.impulseFps) < 0.002 * row.impulseFps,
                     qPrintable(QStringLiteral("burn %1: %2 vs %3 ft/s").arg(row.k).arg(width).arg(row.impulseFps)));
            ++checked;
        }
        QCOMPARE(checked, 4);
        QVERIFY(w->scheduleChart()->plot()->xAxis->label().contains(QStringLiteral("(ft/s)")));
        QVERIFY(w->headlineLabel()->text().contains(QStringLiteral("22.9")));  // T_s = 22.98 h (Fig. 4.8)
        QVERIFY(!w->problemLabel()->isVisible());
        QVERIFY(!w->scheduleChart()->isStale());
        QCOMPARE(w->orbitView()->coastCurves().size(), 4); // N - 1 coast ellipses
    }

    void bodyPresetsOpenFeasible()
    {
        auto w = guitest::makeWindow();
        QComboBox* body = w->parameterPanel()->bodyCombo();
        for (int i = 0; i < body->count(); ++i) {
            const CentralBody* preset = findBody(body->itemData(i).toString().toStdString());
            QVERIFY(preset);
            selectCombo(body, i);
            if (body->currentIndex() == 0 && i == 0) // already selected: choose it again
                emit body->activated(0);
            const WorkbenchSettings& s = w->model()->settings();
            QCOMPARE(QString::fromStdString(s.bodyKey), QString::fromStdString(preset->key));
            // Feasible: the core's time-open schedule for these inputs is Ok, and so is the window.
            const ScheduleResult core = solveForTarget(s.problem(), Target::fromVinf(s.vinf), s.burns);
            QVERIFY2(core.ok(), qPrintable(QString::fromStdString(preset->name + ": " + core.reason.text())));
            QVERIFY2(w->model()->results().scheduleOk, qPrintable(w->problemLabel()->text()));
            QVERIFY(!w->problemLabel()->isVisibleTo(w.get()));
            QVERIFY(s.vinf > 0.0);
            QCOMPARE(w->scheduleChart()->burnCount(0), s.burns);
        }
        // Singleton's Earth opens on the Appendix B case itself.
        selectCombo(body, body->findData(QString::fromStdString(io::appendixBSettings().bodyKey)));
        QCOMPARE(w->model()->settings().vinf, 5000.0 * kFoot);
        QCOMPARE(w->model()->settings().burns, 5);
    }

    void sessionPresetsOpenFeasible_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("burns");
        QTest::addColumn<bool>("bound");
        // The presets: Appendix B; a lunar transfer (407 km, F/W 0.11, Isp 900 s,
        // C3 = -1.671 km^2/s^2, N = 4); a Mars departure (F/W 0.2, Isp 900 s, C3 = 14.06, N = 3).
        QTest::newRow("Appendix B") << QStringLiteral("appendix-b") << 5 << false;
        QTest::newRow("lunar transfer") << QStringLiteral("lunar-transfer") << 4 << true;
        QTest::newRow("Mars departure") << QStringLiteral("mars-departure") << 3 << false;
        // The Mars Orbiter Mission from its 248.4 x 23 550 km separation orbit to its last
        // apogee before departure, 192 874 km, in six burns.
        QTest::newRow("Mars Orbiter Mission") << QStringLiteral("mars-orbiter-mission") << 6 << true;
    }

    void sessionPresetsOpenFeasible()
    {
        QFETCH(QString, file);
        QFETCH(int, burns);
        QFETCH(bool, bound);
        auto w = guitest::makeWindow();
        const QString path = QStringLiteral(PERIGEE_TEST_DATA "/../../resources/presets/") + file + QStringLiteral(".perigee");
        QVERIFY2(w->openPreset(path, file).isEmpty(), qPrintable(path));
        const WorkbenchSettings& s = w->model()->settings();
        QCOMPARE(s.burns, burns);
        QCOMPARE(s.target().isBound(), bound);
        const ScheduleResult core = solveForTarget(s.problem(), s.target(), s.burns);
        QVERIFY2(core.ok(), core.reason.text().c_str());
        QVERIFY2(w->model()->results().scheduleOk, qPrintable(w->problemLabel()->text()));
        QCOMPARE(w->scheduleChart()->burnCount(0), burns);
        QVERIFY(w->currentFile().isEmpty()); // Save asks where
        QVERIFY(!w->isWindowModified());
        if (file == QLatin1String("mars-orbiter-mission")) {
            // The parking ellipse to scale (SI: km), perigee on +x: x from -r_a to R, R = 6378.137 +
            // 248.4 km and r_a = 6378.137 + 23 550 km (Earth's radius, the published altitudes).
            QCOMPARE(s.parkingApogeeAltitude, 23550.0e3);
            QCPCurve* parking = w->orbitView()->parkingCurve();
            QVERIFY(parking && !parking->data()->isEmpty());
            double xMin = HUGE_VAL, xMax = -HUGE_VAL;
            for (auto it = parking->data()->constBegin(); it != parking->data()->constEnd(); ++it) {
                xMin = std::min(xMin, it->key);
                xMax = std::max(xMax, it->key);
            }
            QVERIFY2(std::fabs(xMax - (6378.137 + 248.4)) < 1e-6 && std::fabs(xMin + (6378.137 + 23550.0)) < 1e-6,
                     qPrintable(QStringLiteral("x from %1 to %2 km").arg(xMin).arg(xMax)));
        }
        if (file == QLatin1String("lunar-transfer")) {
            // The titles give the target's C3 and apogee; the orbit view draws the final ellipse.
            QVERIFY(w->parameterPanel()->vinf()->spinBox()->suffix().contains(QStringLiteral("km")));
            QVERIFY(w->orbitView()->hyperbolaCurve());
            QVERIFY2(w->orbitView()->hyperbolaCurve()->name().startsWith(QStringLiteral("Final orbit")),
                     qPrintable(w->orbitView()->hyperbolaCurve()->name()));
            auto* title = qobject_cast<QCPTextElement*>(w->scheduleChart()->plot()->plotLayout()->element(0, 0));
            QVERIFY(title);
            QVERIFY2(title->text().contains(QStringLiteral("C3 = -1.671 km\u00B2/s\u00B2")) && title->text().contains(QStringLiteral("apogee")),
                     qPrintable(title->text()));
            QVERIFY2(w->headlineLabel()->text().contains(QStringLiteral("N = 4")), qPrintable(w->headlineLabel()->text()));
        }
    }

    void dimmedPlotsNeverMixTwoProblems()
    {
        auto w = guitest::makeWindow();
        QCOMPARE(w->scheduleChart()->burnCount(0), 5); // the Earth schedule
        WorkbenchSettings moon = w->model()->settings();
        const CentralBody* body = findBody("moon");
        moon.bodyKey = body->key;
        moon.gravitationalParameter = body->gravitationalParameter;
        moon.bodyRadius = body->radius;
        moon.parkingAltitude = body->defaultAltitude;
        moon.burns = 9; // and 5000 ft/s: infeasible, the red banner
        w->applySettings(moon, -1, QStringLiteral("moon"));
        QVERIFY(!w->model()->results().scheduleOk);
        QVERIFY(!w->model()->lastValid()); // the Earth schedule is not the Moon's last valid one
        QCOMPARE(w->scheduleChart()->burnCount(0), 0);
        QVERIFY(w->orbitView()->coastCurves().isEmpty());
    }

    void legendsStayOffTheData_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1600x1000") << QSize(1600, 1000);
        QTest::newRow("minimum") << QSize(0, 0);
    }

    void legendsStayOffTheData()
    {
        QFETCH(QSize, size);
        auto w = guitest::makeWindow(true);
        w->resize(size.isEmpty() ? w->minimumSizeHint().expandedTo(w->minimumSize()) : size);
        QVERIFY(w->model()->waitForBackground(120000)); // every N's curve: the longest legend
        for (QCustomPlot* plot : {w->tradeoffChart()->plot(), w->orbitView()->plot()}) {
            plot->replot();
            QVERIFY(plot->legend->visible());
            const QRect legend = plot->legend->outerRect();
            const QRect data = plot->axisRect()->rect();
            QVERIFY2(!legend.intersects(data), qPrintable(plot->objectName()));
            QVERIFY2(data.width() > 150 && data.height() > 100, qPrintable(plot->objectName())); // the data keep room
        }
    }

    void unitsSwitchRelabelsEverything()
    {
        auto w = guitest::makeWindow();
        QComboBox* units = w->parameterPanel()->unitsCombo();
        selectCombo(units, units->findData(static_cast<int>(UnitSystem::SI)));
        QCOMPARE(w->model()->settings().units, UnitSystem::SI);
        QVERIFY(w->scheduleChart()->plot()->xAxis->label().contains(QStringLiteral("(m/s)")));
        QVERIFY(w->tradeoffChart()->plot()->xAxis->label().contains(QStringLiteral("(m/s)")));
        QVERIFY(w->tradeoffChart()->plot()->yAxis->label().contains(QStringLiteral("(h)")));
        QVERIFY(w->orbitView()->plot()->xAxis->label().contains(QStringLiteral("(km)")));
        QCOMPARE(w->parameterPanel()->vinf()->spinBox()->suffix(), QStringLiteral(" m/s"));
        QCOMPARE(w->parameterPanel()->vinf()->spinBox()->value(), 1524.0); // 5000 ft/s = 1524 m/s exactly
        QCOMPARE(w->parameterPanel()->altitude()->spinBox()->suffix(), QStringLiteral(" km"));
        const ScheduleResult core = solveForTarget(w->model()->settings().problem(), Target::fromVinf(5000.0 * kFoot), 5);
        compareWithCore(w->scheduleChart(), *core.schedule, 1.0);
        QVERIFY(w->headlineLabel()->text().contains(QStringLiteral("m/s")));
        QVERIFY(!w->headlineLabel()->text().contains(QStringLiteral("ft/s")));
    }

    void infeasibleInputsExplainAndDim()
    {
        auto w = guitest::makeWindow();
        typeInto(w->parameterPanel()->burns()->spinBox(), QStringLiteral("2"));
        QCOMPARE(w->model()->settings().burns, 2);
        // Two burns of ~5.5 km/s each last far longer than Tb_max = 837.6 s (Table 3.1: N >= 4).
        QVERIFY(w->problemLabel()->isVisibleTo(w.get()));
        const QString text = w->problemLabel()->text();
        QVERIFY2(text.contains(QStringLiteral("short-burn")) && text.contains(QStringLiteral("over")), qPrintable(text));
        QVERIFY(!text.contains(QStringLiteral("nan"), Qt::CaseInsensitive));
        QVERIFY(w->scheduleChart()->isStale());
        QVERIFY(w->orbitView()->isStale());
        QCOMPARE(w->scheduleChart()->burnCount(0), 5); // the last valid schedule stays visible
        QVERIFY(!w->headlineLabel()->text().contains(QStringLiteral("nan"), Qt::CaseInsensitive));

        typeInto(w->parameterPanel()->burns()->spinBox(), QStringLiteral("6"));
        QVERIFY(!w->scheduleChart()->isStale());
        QCOMPARE(w->scheduleChart()->burnCount(0), 6);
        QVERIFY(!w->problemLabel()->isVisibleTo(w.get()));
    }

    void bannersArePlainEnglishInTheChosenUnits_data()
    {
        QTest::addColumn<double>("vinfFps");
        QTest::addColumn<int>("burns");
        QTest::addColumn<int>("mode");
        QTest::addColumn<double>("lambdaFt");
        QTest::addColumn<double>("transferTimeH");
        QTest::addColumn<double>("thrustToWeight");
        QTest::addColumn<QString>("says");
        QTest::newRow("above the 5-burn reach") << 16000.0 << 5 << int(ScheduleMode::TimeOpen) << 0.0 << 20.0 << 0.1
                                                << QStringLiteral("15467 ft/s"); // the 5-burn family's reach (limits)
        QTest::newRow("long burns") << 5000.0 << 2 << int(ScheduleMode::TimeOpen) << 0.0 << 20.0 << 0.1
                                    << QStringLiteral("2 of the 2 burns");
        QTest::newRow("one long burn") << 5000.0 << 1 << int(ScheduleMode::TimeOpen) << 0.0 << 20.0 << 0.1
                                       << QStringLiteral("burn 1 lasts");
        QTest::newRow("fixed lambda past the fold") << 5000.0 << 5 << int(ScheduleMode::FixedLambda) << -20000.0 << 20.0 << 0.1
                                                    << QStringLiteral("\u03BB = -20000 ft");
        QTest::newRow("T_s too short") << 5000.0 << 5 << int(ScheduleMode::FixedTransferTime) << 0.0 << 5.0 << 0.1
                                       << QStringLiteral("T_s = 5 h");
        QTest::newRow("weak engine") << 5000.0 << 40 << int(ScheduleMode::TimeOpen) << 0.0 << 20.0 << 0.001
                                     << QStringLiteral("ft/s");
    }

    void bannersArePlainEnglishInTheChosenUnits()
    {
        QFETCH(double, vinfFps);
        QFETCH(int, burns);
        QFETCH(int, mode);
        QFETCH(double, lambdaFt);
        QFETCH(double, transferTimeH);
        QFETCH(double, thrustToWeight);
        QFETCH(QString, says);
        auto w = guitest::makeWindow();
        WorkbenchSettings s = w->model()->settings();
        s.vinf = vinfFps * kFoot;
        s.burns = burns;
        s.mode = static_cast<ScheduleMode>(mode);
        s.lambda = lambdaFt * kFoot;
        s.transferTime = transferTimeH * 3600.0;
        s.thrustToWeight = thrustToWeight;
        w->applySettings(s, -1, QStringLiteral("test"));
        QVERIFY(!w->model()->results().scheduleOk);
        const QString text = w->problemLabel()->text();
        QVERIFY2(text.contains(says), qPrintable(text));
        for (const char* garble : {"V_inf", "lambda", " m/s", "1 of 1 ", "gives exactly", "reaches no"})
            QVERIFY2(!text.contains(QLatin1String(garble)), qPrintable(text));
        for (const QString& other : {w->parameterPanel()->burnsInfo()->text(), w->headlineLabel()->text()})
            QVERIFY2(!other.contains(QLatin1String("V_inf")) && !other.contains(QLatin1String(" m/s")), qPrintable(other));
    }

    void unreachableInputsNeverShowNaN_data()
    {
        QTest::addColumn<double>("vinfFps");
        QTest::addColumn<double>("thrustToWeight");
        QTest::addColumn<int>("burns");
        QTest::newRow("fast departure") << 49000.0 << 0.1 << 5;
        QTest::newRow("weak engine") << 5000.0 << 0.001 << 40;
        QTest::newRow("parabolic") << 0.0 << 0.1 << 5;
        QTest::newRow("strong engine one burn") << 5000.0 << 10.0 << 1;
    }

    void unreachableInputsNeverShowNaN()
    {
        QFETCH(double, vinfFps);
        QFETCH(double, thrustToWeight);
        QFETCH(int, burns);
        // "nan" or "inf" as a word (not V_inf).
        static const QRegularExpression notANumber(QStringLiteral("(?<![_A-Za-z])(nan|inf)(?![A-Za-z])"),
                                                   QRegularExpression::CaseInsensitiveOption);
        auto w = guitest::makeWindow();
        WorkbenchSettings s = w->model()->settings();
        s.vinf = vinfFps * kFoot;
        s.thrustToWeight = thrustToWeight;
        s.burns = burns;
        w->applySettings(s, -1, QStringLiteral("test"));
        const ScheduleResult core = solveForTarget(s.problem(), Target::fromVinf(s.vinf), burns);
        QCOMPARE(w->model()->results().scheduleOk, core.ok());
        QCOMPARE(w->scheduleChart()->isStale(), !core.ok());
        for (const QString& text : {w->headlineLabel()->text(), w->problemLabel()->text(), w->parameterPanel()->burnsInfo()->text()})
            QVERIFY2(!text.contains(notANumber), qPrintable(text));
        if (!core.ok())
            QVERIFY(!w->problemLabel()->text().isEmpty());
    }

    // At the minimum window size no legend covers a plotted point, in any
    // figure (a geometric check of each legend's rectangle against every point drawn inside an
    // axis rect), with every N on the tradeoff plot.
    void legendsCoverNoDataPointAtTheMinimumSize()
    {
        auto w = guitest::makeWindow(true);
        w->resize(w->minimumSizeHint().expandedTo(w->minimumSize()));
        QVERIFY(w->model()->waitForBackground(120000));
        QApplication::processEvents();
        int checked = 0;
        for (const auto& [name, plot] : w->figures()) {
            plot->replot();
            if (!plot->legend->visible())
                continue;
            const QRect legend = plot->legend->outerRect();
            for (int i = 0; i < plot->plottableCount(); ++i) {
                QCPAbstractPlottable* item = plot->plottable(i);
                QCPAxis* keyAxis = item->keyAxis();
                QCPAxis* valueAxis = item->valueAxis();
                const QRect area = keyAxis->axisRect()->rect();
                auto check = [&](double key, double value) {
                    if (!std::isfinite(key) || !std::isfinite(value))
                        return;
                    const QPointF px(keyAxis->coordToPixel(key), valueAxis->coordToPixel(value));
                    if (!area.contains(px.toPoint()))
                        return; // clipped, not drawn
                    ++checked;
                    QVERIFY2(!legend.contains(px.toPoint()),
                             qPrintable(QStringLiteral("%1: the legend covers a point of %2").arg(name, item->name())));
                };
                if (auto* graph = qobject_cast<QCPGraph*>(item))
                    for (auto it = graph->data()->constBegin(); it != graph->data()->constEnd(); ++it)
                        check(it->key, it->value);
                else if (auto* curve = qobject_cast<QCPCurve*>(item))
                    for (auto it = curve->data()->constBegin(); it != curve->data()->constEnd(); ++it)
                        check(it->key, it->value);
            }
        }
        QVERIFY(checked > 1000);
        // The tradeoff legend (every N drawn, labelled on the curves) leaves the plot most of its room.
        QCustomPlot* tradeoff = w->tradeoffChart()->plot();
        QVERIFY(tradeoff->legend->outerRect().height() < tradeoff->height() / 5);
        QVERIFY(tradeoff->axisRect()->rect().width() > tradeoff->width() * 3 / 4);
    }

    void backgroundResultsArriveForTheLatestInputsOnly()
    {
        auto w = guitest::makeWindow(true);
        w->model()->setBackgroundDelay(0);
        QSignalSpy delivered(w->model(), &WorkbenchModel::backgroundResultsChanged);
        // Several changes in a row: only the last may deliver.
        for (const char* n : {"6", "7", "8"})
            typeInto(w->parameterPanel()->burns()->spinBox(), QString::fromLatin1(n));
        QVERIFY(w->model()->waitForBackground(120000));
        QVERIFY(delivered.count() >= 1);
        const WorkbenchResults& r = w->model()->results();
        QCOMPARE(r.settings.burns, 8);
        QVERIFY(r.verificationDone);
        QCOMPARE(static_cast<int>(r.verification.size()), 3);
        QVERIFY(r.tradeoffFine);
        for (const auto& v : r.verification)
            if (v.ok())
                QCOMPARE(static_cast<int>(v.burns.size()), 8);
        QVERIFY(!w->orbitView()->burnArcCurves().isEmpty());
    }
};

QTEST_MAIN(TestWorkbenchWindow)
#include "test_workbench_window.moc"
