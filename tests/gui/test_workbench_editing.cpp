// The workbench's controls driven like a user: values typed and committed, sliders dragged and
// stepped, undo and redo. What the plots hold after each edit is checked against the core.

#include "gui_harness.h"

#include "perigee/singleton/solver.h"
#include "perigee/widgets/departurepanel.h"
#include "perigee/widgets/designchart.h"
#include "perigee/widgets/parameterpanel.h"
#include "perigee/widgets/whichnpanel.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSlider>
#include <QStyle>
#include <QHeaderView>
#include <QSortFilterProxyModel>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableView>
#include <QUndoStack>

#include <algorithm>
#include <cmath>

using namespace perigee;
using namespace perigee::model;
using namespace perigee::widgets;
using guitest::compareWithCore;
using guitest::kFoot;
using guitest::selectCombo;
using guitest::typeInto;

namespace {
// The slider dragged with the mouse from one end of its groove by `pixels`.
void dragSlider(QSlider* slider, int fromX, int pixels)
{
    const int y = slider->height() / 2;
    QTest::mousePress(slider, Qt::LeftButton, Qt::NoModifier, QPoint(fromX, y));
    for (int i = 1; i <= 4; ++i) {
        QMouseEvent move(QEvent::MouseMove, QPointF(fromX + pixels * i / 4, y), slider->mapToGlobal(QPointF(fromX + pixels * i / 4, y)),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(slider, &move);
    }
    QTest::mouseRelease(slider, Qt::LeftButton, Qt::NoModifier, QPoint(fromX + pixels, y));
}
} // namespace

class TestWorkbenchEditing : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void typedValuesCommitOnlyOnEnterOrFocusOut()
    {
        auto w = guitest::makeWindow();
        QDoubleSpinBox* vinf = w->parameterPanel()->vinf()->spinBox();
        QSignalSpy changes(w->model(), &WorkbenchModel::settingsChanged);
        vinf->setFocus();
        QTest::keyClick(vinf, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(vinf, QStringLiteral("16000"));
        // Nothing typed so far is a setting: not 1, 16, 160 or 1600 ft/s.
        QCOMPARE(changes.count(), 0);
        QCOMPARE(w->model()->settings().vinf, 5000.0 * kFoot);
        QTest::keyClick(vinf, Qt::Key_Return);
        QCOMPARE(changes.count(), 1);
        QCOMPARE(w->model()->settings().vinf, 16000.0 * kFoot);
        // 16000 ft/s has no 5-burn schedule (the 5-burn family ends at 15467 ft/s): the dimmed
        // plots keep the last committed valid value, 5000 ft/s, not a value passed while typing.
        QVERIFY(!w->model()->results().scheduleOk);
        QVERIFY(w->model()->lastValid());
        QCOMPARE(w->model()->lastValid()->settings.vinf, 5000.0 * kFoot);

        // Focus-out commits too.
        QComboBox* mode = w->parameterPanel()->modeCombo();
        selectCombo(mode, mode->findData(static_cast<int>(ScheduleMode::FixedLambda)));
        QDoubleSpinBox* lambda = w->parameterPanel()->lambda()->spinBox();
        changes.clear();
        lambda->setFocus();
        QTest::keyClick(lambda, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(lambda, QStringLiteral("-6200"));
        QCOMPARE(changes.count(), 0);
        w->parameterPanel()->burns()->spinBox()->setFocus();
        QCOMPARE(changes.count(), 1);
        QCOMPARE(w->model()->settings().lambda, -6200.0 * kFoot);
        QCOMPARE(w->undoStack()->count(), 3); // V_inf, mode, lambda: one step each
    }

    void parkingApogeeMakesTheEllipseAndItsMinimumTheCircle()
    {
        // Appendix B (thesis units, mi): the control opens on the circle, at the parking altitude.
        auto w = guitest::makeWindow();
        LinkedParameter* apogee = w->parameterPanel()->parkingApogee();
        QCOMPARE(apogee->spinBox()->text(), QStringLiteral("circular"));
        typeInto(apogee->spinBox(), QStringLiteral("20000"));
        const double mile = 1609.344;
        QCOMPARE(w->model()->settings().parkingApogeeAltitude, 20000.0 * mile);
        QCOMPARE(w->model()->results().problem.parkingApogeeRadius, w->model()->settings().bodyRadius + 20000.0 * mile);
        QCOMPARE(w->undoStack()->count(), 1);
        // The slider's left end is the circle again, one more undo step.
        apogee->slider()->setFocus();
        QTest::keyClick(apogee->slider(), Qt::Key_Home);
        QCOMPARE(w->model()->settings().parkingApogeeAltitude, 0.0);
        QVERIFY(!w->model()->results().problem.ellipticParking());
        QCOMPARE(w->undoStack()->count(), 2);
        w->undoStack()->undo();
        QCOMPARE(w->model()->settings().parkingApogeeAltitude, 20000.0 * mile);
        // A parking altitude above the apogee is no orbit: the banner names the control.
        typeInto(w->parameterPanel()->altitude()->spinBox(), QStringLiteral("25000"));
        QVERIFY(!w->model()->results().inputsValid);
        QVERIFY2(w->model()->problemText().contains(QStringLiteral("parking apogee altitude")), qPrintable(w->model()->problemText()));
    }

    void typingIntoSpinBoxRecomputes()
    {
        auto w = guitest::makeWindow();
        QSignalSpy changes(w->model(), &WorkbenchModel::settingsChanged);
        typeInto(w->parameterPanel()->vinf()->spinBox(), QStringLiteral("6000"));
        QVERIFY(changes.count() >= 1);
        QCOMPARE(w->model()->settings().vinf, 6000.0 * kFoot);
        const ScheduleResult core = solveForTarget(w->model()->settings().problem(), Target::fromVinf(6000.0 * kFoot), 5);
        QVERIFY(core.ok());
        compareWithCore(w->scheduleChart(), *core.schedule, kFoot);
        QCOMPARE(w->parameterPanel()->vinf()->slider()->value() > 0, true);
    }

    // The Departure tab's controls edit the workbench settings: one undo step per edit, a
    // dragged inclination one step, no schedule recomputed, and undo puts the control back.
    void departureEditsAreUndoSteps()
    {
        auto w = guitest::makeWindow();
        DeparturePanel* panel = w->departurePanel();
        QSignalSpy results(w->model(), &WorkbenchModel::resultsChanged);
        auto* rla = panel->findChild<QDoubleSpinBox*>(QStringLiteral("departureRla"));
        auto* j2 = panel->findChild<QCheckBox*>(QStringLiteral("departureJ2"));
        auto* slider = panel->findChild<QSlider*>(QStringLiteral("departureInclinationSlider"));
        QVERIFY(rla && j2 && slider);
        rla->setValue(75.0);
        QCOMPARE(w->undoStack()->count(), 1);
        QCOMPARE(w->model()->settings().departure.rightAscension, 75.0 * constants::pi / 180.0);
        j2->setChecked(false);
        QCOMPARE(w->undoStack()->count(), 2);
        QVERIFY(!w->model()->settings().departure.j2);
        for (int tenths : {300, 310, 320})
            slider->setValue(tenths);
        QCOMPARE(w->undoStack()->count(), 3); // the drag is one step
        QCOMPARE(w->model()->settings().departure.inclination, 32.0 * constants::pi / 180.0);
        QCOMPARE(results.count(), 0); // nothing but the departure depends on these
        w->undoStack()->undo();
        w->undoStack()->undo();
        QVERIFY(w->model()->settings().departure.j2 && j2->isChecked());
        QCOMPARE(panel->settings(), w->model()->settings().departure);
        w->undoStack()->undo();
        QCOMPARE(w->model()->settings().departure, io::DepartureSettings{});
        QCOMPARE(rla->value(), 40.0);
        QVERIFY(panel->waitForResults());
    }

    void sliderRecomputesOnEveryStepAndMergesUndo()
    {
        auto w = guitest::makeWindow();
        QSlider* slider = w->parameterPanel()->vinf()->slider();
        QSignalSpy changes(w->model(), &WorkbenchModel::settingsChanged);
        slider->setFocus();
        for (int i = 0; i < 4; ++i)
            QTest::keyClick(slider, Qt::Key_Right);
        QCOMPARE(changes.count(), 4);                  // every step, not on release
        QCOMPARE(w->undoStack()->count(), 1);          // one undo step for the drag
        const double vinf = w->model()->settings().vinf;
        QCOMPARE(w->parameterPanel()->vinf()->spinBox()->value(), std::round(vinf / kFoot * 10.0) / 10.0);
        const ScheduleResult core = solveForTarget(w->model()->settings().problem(), Target::fromVinf(vinf), 5);
        QVERIFY(core.ok());
        compareWithCore(w->scheduleChart(), *core.schedule, kFoot);
        w->undoStack()->undo();
        QCOMPARE(w->model()->settings().vinf, 5000.0 * kFoot);
        QCOMPARE(w->parameterPanel()->vinf()->spinBox()->value(), 5000.0);
    }

    void oneUndoStepPerDrag()
    {
        auto w = guitest::makeWindow();
        QSlider* slider = w->parameterPanel()->vinf()->slider();
        const double start = w->model()->settings().vinf;
        const int x = QStyle::sliderPositionFromValue(slider->minimum(), slider->maximum(), slider->value(), slider->width());
        dragSlider(slider, x, 12);
        const double afterFirst = w->model()->settings().vinf;
        QVERIFY(afterFirst > start);
        QTest::qWait(50);
        const int x2 = QStyle::sliderPositionFromValue(slider->minimum(), slider->maximum(), slider->value(), slider->width());
        dragSlider(slider, x2, 12);
        QVERIFY(w->model()->settings().vinf > afterFirst);
        QCOMPARE(w->undoStack()->count(), 2); // two drags, two steps
        // Undo from a focused spin box undoes the workbench, not the spin box's text.
        QDoubleSpinBox* spin = w->parameterPanel()->thrustToWeight()->spinBox();
        spin->setFocus();
        QTest::keySequence(spin, QKeySequence::Undo);
        QCOMPARE(w->model()->settings().vinf, afterFirst);
        QTest::keySequence(spin, QKeySequence::Undo);
        QCOMPARE(w->model()->settings().vinf, start);
        QTest::keySequence(spin, QKeySequence::Redo);
        QCOMPARE(w->model()->settings().vinf, afterFirst);
    }

    void undoAndRedoParameterChanges()
    {
        auto w = guitest::makeWindow();
        const WorkbenchSettings start = w->model()->settings();
        typeInto(w->parameterPanel()->burns()->spinBox(), QStringLiteral("7"));
        typeInto(w->parameterPanel()->thrustToWeight()->spinBox(), QStringLiteral("0.2"));
        QCOMPARE(w->model()->settings().thrustToWeight, 0.2);
        QCOMPARE(w->undoStack()->count(), 2);
        QVERIFY(w->isModified());
        QVERIFY(w->isWindowModified());
        w->scheduleChart()->setFocus(); // a spin box with focus would take Ctrl+Z for its own text
        QTest::keySequence(w.get(), QKeySequence::Undo);
        QCOMPARE(w->model()->settings().thrustToWeight, start.thrustToWeight);
        QCOMPARE(w->model()->settings().burns, 7);
        QCOMPARE(w->parameterPanel()->thrustToWeight()->spinBox()->value(), 0.1);
        w->undoStack()->undo();
        QVERIFY(w->model()->settings() == start);
        QCOMPARE(w->scheduleChart()->burnCount(0), 5);
        QVERIFY(!w->isModified());
        QTest::keySequence(w.get(), QKeySequence::Redo);
        QCOMPARE(w->model()->settings().burns, 7);
        QCOMPARE(w->scheduleChart()->burnCount(0), 7);
    }

    // In fixed-lambda mode the lambda slider spans the lambda at which N = 5
    // reaches V_inf = 5000 ft/s. Its left end is the fold, checked against core's familyRange
    // (reached just inside, not just outside) and against docs/solvers.md's -6077 ft (found
    // there by an independent scan: two schedules for -6077 ft < lambda < 0, none below); the
    // slider's position 0 is that lambda exactly, and it has a schedule.
    void lambdaSliderSpansTheFamilyDomainWithTheFold()
    {
        auto w = guitest::makeWindow();
        QComboBox* mode = w->parameterPanel()->modeCombo();
        selectCombo(mode, mode->findData(static_cast<int>(ScheduleMode::FixedLambda)));
        QCOMPARE(w->model()->settings().mode, ScheduleMode::FixedLambda);
        LinkedParameter* lambda = w->parameterPanel()->lambda();
        const EscapeProblem p = w->model()->settings().problem();
        const Target target = Target::fromVinf(5000.0 * kFoot);
        const double lo = lambda->sliderMinimum() * kFoot, hi = lambda->sliderMaximum() * kFoot; // thesis units: ft
        QVERIFY2(std::fabs(lo / kFoot + 6077.0) < 1.0, qPrintable(QString::number(lo / kFoot)));
        QVERIFY(reachesTarget(familyRange(p, 5, lo * (1.0 - 1e-4)), target));
        QVERIFY(!reachesTarget(familyRange(p, 5, lo * (1.0 + 1e-4)), target));
        QVERIFY(hi > 0.0);
        QVERIFY(reachesTarget(familyRange(p, 5, hi), target));
        // The fold by dragging: the slider's left end is the fold's lambda, with a schedule.
        QSlider* slider = lambda->slider();
        slider->setFocus();
        QTest::keyClick(slider, Qt::Key_Home);
        // The spin box shows lambda to 1 ft: the model gets the fold rounded toward its inside,
        // and the handle sits at that value's position, a few positions from the end.
        const double shown = std::round(lo / kFoot) * kFoot;
        QCOMPARE(w->model()->settings().lambda, shown >= lo ? shown : shown + kFoot);
        QCOMPARE(slider->value(), lambda->positionOfValue(lambda->spinBox()->value()));
        QVERIFY(slider->value() - slider->minimum() < slider->singleStep() * 5);
        QVERIFY2(w->model()->results().scheduleOk, qPrintable(w->model()->problemText()));
        // lambda = 0 (time-open) and the fold are slider positions, so both are exact.
        const int zero = lambda->positionOfValue(0.0);
        QCOMPARE(lambda->valueAtPosition(zero), 0.0);
        QCOMPARE(lambda->valueAtPosition(slider->minimum()), lambda->sliderMinimum());
        // Finer near the fold than in the middle of its piece: one position moves lambda less.
        const double nearFold = lambda->valueAtPosition(1) - lambda->valueAtPosition(0);
        const double middle = lambda->valueAtPosition(zero / 2 + 1) - lambda->valueAtPosition(zero / 2);
        QVERIFY(nearFold > 0.0 && nearFold < 0.01 * middle);
    }

    // Fine steps as the tooltip says: Shift+arrow moves the slider a tenth of an arrow step,
    // Shift+Up a tenth of the spin box's step, a Shift+drag a tenth of the mouse's motion.
    void fineStepsMoveByTheStatedFraction()
    {
        auto w = guitest::makeWindow();
        LinkedParameter* vinf = w->parameterPanel()->vinf();
        QSlider* slider = vinf->slider();
        slider->setFocus();
        const int start = slider->value();
        QTest::keyClick(slider, Qt::Key_Right);
        QCOMPARE(slider->value() - start, slider->singleStep());
        QTest::keyClick(slider, Qt::Key_Right, Qt::ShiftModifier);
        QCOMPARE(slider->value() - start, slider->singleStep() + slider->singleStep() / int(LinkedParameter::fineFactor));
        QCOMPARE(w->model()->settings().vinf, fromDisplay(UnitSystem::Thesis, Quantity::Speed, vinf->spinBox()->value()));
        QDoubleSpinBox* spin = vinf->spinBox();
        spin->setFocus();
        const double before = spin->value();
        QTest::keyClick(spin, Qt::Key_Up, Qt::ShiftModifier);
        QVERIFY(std::fabs(spin->value() - (before + spin->singleStep() / LinkedParameter::fineFactor)) < 0.051); // 1 decimal
        QVERIFY(std::fabs(w->model()->settings().vinf / kFoot - spin->value()) < 1e-6);
        // A Shift+drag of 100 px from the handle moves it 10 px worth of positions.
        const int handle = slider->style()->pixelMetric(QStyle::PM_SliderLength, nullptr, slider);
        const double perPixel = (slider->maximum() - slider->minimum()) / double(slider->width() - handle);
        const int from = slider->value();
        const int x = QStyle::sliderPositionFromValue(slider->minimum(), slider->maximum(), from, slider->width() - handle) + handle / 2;
        const int y = slider->height() / 2;
        QTest::mousePress(slider, Qt::LeftButton, Qt::ShiftModifier, QPoint(x, y));
        for (int i = 1; i <= 4; ++i) {
            QMouseEvent move(QEvent::MouseMove, QPointF(x + 25 * i, y), slider->mapToGlobal(QPointF(x + 25 * i, y)), Qt::NoButton,
                             Qt::LeftButton, Qt::ShiftModifier);
            QApplication::sendEvent(slider, &move);
        }
        QTest::mouseRelease(slider, Qt::LeftButton, Qt::ShiftModifier, QPoint(x + 100, y));
        QVERIFY2(std::abs(slider->value() - from - 100.0 * perPixel / LinkedParameter::fineFactor) <= 1.0 + 0.01 * perPixel,
                 qPrintable(QStringLiteral("%1 positions for %2 expected").arg(slider->value() - from).arg(10.0 * perPixel)));
    }

    // The N spin box takes any N from 1 to 40, also ones beyond the offered N (the banner then
    // says why): a typed 40 is 40, not 4. The slider has one position per N, so its handle sits
    // where the spin box says.
    void burnsSpinBoxAcceptsFortyAndTheHandleFollows()
    {
        auto w = guitest::makeWindow();
        LinkedParameter* burns = w->parameterPanel()->burns();
        typeInto(burns->spinBox(), QStringLiteral("40"));
        QCOMPARE(w->model()->settings().burns, 40);
        QCOMPARE(burns->spinBox()->value(), 40.0);
        QCOMPARE(burns->slider()->value(), burns->slider()->maximum());
        for (int n : {4, 7, 12, 36}) {
            typeInto(burns->spinBox(), QString::number(n));
            QCOMPARE(w->model()->settings().burns, n);
            QCOMPARE(burns->valueAtPosition(burns->slider()->value()), double(n));
            QCOMPARE(burns->slider()->maximum() - burns->slider()->minimum(),
                     int(burns->sliderMaximum() - burns->sliderMinimum())); // one position per N
        }
        burns->slider()->setFocus();
        QTest::keyClick(burns->slider(), Qt::Key_Right);
        QCOMPARE(w->model()->settings().burns, 37 <= burns->sliderMaximum() ? 37 : 36);
    }

    // The Which N table sorts on its numbers and a click on a row makes its N the workbench's,
    // one undo step, the Loss against N tab following.
    void whichNSortsAndAClickSelectsN()
    {
        auto w = guitest::makeWindow();
        w->designChart()->setRange(4, 6);   // the case's N = 5 inside: three designs
        QVERIFY(w->designChart()->waitForSweep());
        w->findChild<QTabWidget*>(QStringLiteral("plotTabs"))->setCurrentWidget(w->whichNPanel());
        QTableView* view = w->whichNPanel()->view();
        const QAbstractItemModel* shown = view->model();
        QCOMPARE(shown->rowCount(), 3);
        int lossColumn = -1;
        for (int c = 0; c < shown->columnCount(); ++c)
            if (shown->headerData(c, Qt::Horizontal, io::WhichNTableModel::KeyRole).toString() == QLatin1String("design_loss_ft_s"))
                lossColumn = c;
        QVERIFY(lossColumn >= 0);
        // The order the designs' losses give, largest first.
        std::vector<std::pair<double, int>> byLoss;
        for (int n = 4; n <= 6; ++n) {
            const DesignSweepPoint* point = w->designChart()->currentPoint(n);
            QVERIFY(point && point->design.ok());
            byLoss.push_back({point->design.gravityLoss, n});
        }
        std::sort(byLoss.rbegin(), byLoss.rend());
        view->horizontalHeader()->setSortIndicator(lossColumn, Qt::DescendingOrder);
        for (int row = 0; row < 3; ++row)
            QCOMPARE(shown->index(row, 0).data().toString(), QString::number(byLoss[static_cast<std::size_t>(row)].second));

        const int steps = w->undoStack()->count();
        int rowOfSix = -1;
        for (int row = 0; row < 3; ++row)
            if (shown->index(row, 0).data().toString() == QLatin1String("6"))
                rowOfSix = row;
        QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, view->visualRect(shown->index(rowOfSix, lossColumn)).center());
        QCOMPARE(w->model()->settings().burns, 6);
        QCOMPARE(w->undoStack()->count(), steps + 1);
        QCOMPARE(w->designChart()->selectedBurns(), 6);
        QCOMPARE(w->whichNPanel()->currentBurns(), 6);
        QCOMPARE(view->selectionModel()->selectedRows().value(0).data().toString(), QStringLiteral("6"));
        w->undoStack()->undo();
        QCOMPARE(w->model()->settings().burns, 5);
    }
};

QTEST_MAIN(TestWorkbenchEditing)
#include "test_workbench_editing.moc"
