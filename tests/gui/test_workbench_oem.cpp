// File > Export trajectory (CCSDS OEM): the design of the selected N and the Departure tab's
// cheapest solution. Each file's header carries the OEM keywords and its first data line is
// the first state of the segments core flies for the same answer (in km and km/s, to the
// writer's 6 and 9 decimals); the design's file is byte for byte what `perigee-cli design
// --oem` writes for the same question (CREATION_DATE aside, the clock's).

#include "gui_harness.h"

#include "cli.h"

#include "perigee/departure/ephemeris.h"
#include "perigee/design/ephemeris.h"
#include "perigee/model/trajectoryexport.h"
#include "perigee/widgets/departurepanel.h"
#include "perigee/widgets/designchart.h"

#include <QAction>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QToolButton>

using namespace perigee;
using namespace perigee::widgets;

namespace {

using guitest::readAll;

QString withoutCreationDate(const QByteArray& text)
{
    return QString::fromUtf8(text).replace(QRegularExpression(QStringLiteral("^CREATION_DATE = .*$"),
                                                               QRegularExpression::MultilineOption),
                                           QStringLiteral("CREATION_DATE = -"));
}

// The OEM's header keywords and the frame; then its first data line against `first` (SI): the
// epoch J2000 + first.time (0 s: burn 1's ignition), the position to 0.5e-6 km, the velocity to
// 0.5e-9 km/s (the writer's decimals, one rounding).
void checkOem(const QString& text, const QString& refFrame, const QString& objectName, const TrajectorySample& first)
{
    for (const QString& key : {QStringLiteral("CCSDS_OEM_VERS = 2.0"), QStringLiteral("ORIGINATOR = PERIGEE"),
                               QStringLiteral("CENTER_NAME = EARTH"), QStringLiteral("TIME_SYSTEM = UTC"),
                               QStringLiteral("INTERPOLATION = LAGRANGE"), QStringLiteral("REF_FRAME = ") + refFrame,
                               QStringLiteral("OBJECT_NAME = ") + objectName, QStringLiteral("CREATION_DATE = ")})
        QVERIFY2(text.contains(key), qPrintable(key));
    const QStringList lines = text.split(QLatin1Char('\n'));
    const qsizetype stop = lines.indexOf(QStringLiteral("META_STOP"));
    QVERIFY(stop > 0 && stop + 2 < lines.size());
    const QStringList data = lines[stop + 2].split(QLatin1Char(' '));
    QCOMPARE(data.size(), 7);
    QCOMPARE(first.time, 0.0);
    QCOMPARE(data[0], QStringLiteral("2000-01-01T12:00:00.000000"));
    for (int i = 0; i < 3; ++i) {
        QVERIFY2(std::abs(data[1 + i].toDouble() - first.position[i] / 1000.0) <= 0.5e-6 + 1e-12, qPrintable(data[1 + i]));
        QVERIFY2(std::abs(data[4 + i].toDouble() - first.velocity[i] / 1000.0) <= 0.5e-9 + 1e-15, qPrintable(data[4 + i]));
    }
}

} // namespace

class TestWorkbenchOem : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void designEqualsTheCli()
    {
        auto w = guitest::makeWindow();
        io::WorkbenchSettings s = w->model()->settings();
        s.burns = 2; // one cheap design
        // perigee-cli's thesis-earth parking orbit, body radius + 100 mi, to the last bit (the
        // Appendix B session stores R - R_body, which sums back to R within an ulp only, and
        // the optimum moves by tens of microseconds with it).
        s.parkingAltitude = 100.0 * constants::statuteMile;
        w->applySettings(s, -1, QStringLiteral("test"));
        w->designChart()->setRange(2, 2);
        QCOMPARE(w->trajectoryShown(), MainWindow::Trajectory::Design);
        // Nothing designed yet: the action is off and says why.
        QAction* action = w->exportTrajectoryAction();
        QVERIFY(!action->isEnabled());
        QCOMPARE(action->toolTip(), w->trajectoryExportProblem(MainWindow::Trajectory::Design));
        QVERIFY(!action->toolTip().isEmpty());
        QCOMPARE(w->designChart()->exportTrajectoryButton()->defaultAction(), action);
        QVERIFY(w->designChart()->waitForSweep());
        QApplication::processEvents();
        QVERIFY2(action->isEnabled(), qPrintable(action->toolTip()));

        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("design.oem"));
        QCOMPARE(w->exportTrajectory(path, MainWindow::Trajectory::Design, model::defaultOemEpoch()), QString());
        const model::DesignSweepPoint* point = w->designChart()->currentPoint(2);
        QVERIFY(point && point->design.ok());
        const auto segments = designedSegments(w->designChart()->sweep()->request().problem, point->design,
                                               w->designChart()->sweep()->request().options);
        const QByteArray written = readAll(path);
        checkOem(QString::fromUtf8(written), QStringLiteral("ICRF"), QStringLiteral("PERIGEE DESIGN N=2"), segments.front().states.front());
        if (QTest::currentTestFailed())
            return;

        // The same question to the CLI, with the sweep's evaluation budget.
        const QString cliPath = dir.filePath(QStringLiteral("cli.oem"));
        QString out, err;
        QTextStream o(&out), e(&err);
        QCOMPARE(perigee::cli::runCli({QStringLiteral("--units"), QStringLiteral("thesis"), QStringLiteral("design"), QStringLiteral("--vinf"),
                                       QStringLiteral("5000"), QStringLiteral("--burns"), QStringLiteral("2"), QStringLiteral("--max-evaluations"),
                                       QString::number(model::sweepOptions(2).maxFunctionEvaluations), QStringLiteral("--oem"), cliPath},
                                      o, e),
                 0);
        QCOMPARE(withoutCreationDate(written), withoutCreationDate(readAll(cliPath)));

        // A file that cannot be written: the message names it, nothing is left behind.
        const QString bad = dir.filePath(QStringLiteral("missing/design.oem"));
        const QString error = w->exportTrajectory(bad, MainWindow::Trajectory::Design, model::defaultOemEpoch());
        QVERIFY2(error.contains(bad), qPrintable(error));
        QVERIFY(!QFileInfo::exists(bad));
    }

    void departureCheapestSolution()
    {
        auto w = guitest::makeWindow();
        w->findChild<QTabWidget*>(QStringLiteral("plotTabs"))->setCurrentWidget(w->departurePanel());
        QCOMPARE(w->trajectoryShown(), MainWindow::Trajectory::Departure);
        // C3 = 14.06 km^2/s^2 on three burns breaks the short-burn limit with the Appendix B
        // vehicle: no flown solution, and the action says so.
        io::WorkbenchSettings s = w->model()->settings();
        s.targetKind = io::TargetKind::C3;
        s.c3 = 14.06e6;
        s.burns = 3;
        w->model()->setSettings(s);
        QVERIFY(w->departurePanel()->waitForResults());
        QApplication::processEvents();
        QAction* action = w->exportTrajectoryAction();
        QVERIFY(!action->isEnabled());
        QCOMPARE(action->toolTip(), w->trajectoryExportProblem(MainWindow::Trajectory::Departure));
        QVERIFY(!action->toolTip().isEmpty());
        QCOMPARE(w->departurePanel()->exportTrajectoryButton()->defaultAction(), action);
        QVERIFY(!w->departurePanel()->exportTrajectoryButton()->isEnabled());
        // Appendix B's V_inf = 5000 ft/s on his five burns, the workbench's own target.
        w->model()->setSettings(io::appendixBSettings());
        QVERIFY(w->departurePanel()->waitForResults());
        QApplication::processEvents();
        QVERIFY2(action->isEnabled(), qPrintable(action->toolTip() + w->departurePanel()->statusText()));
        const model::DepartureAnswer* shown = w->departurePanel()->answer();
        QVERIFY(shown);
        const model::DepartureAnswer& answer = *shown;
        // The CLI's default branch: the ok solution of least integrated loss.
        const AimedDeparture* cheapest = nullptr;
        for (const AimedDeparture& sol : answer.aim.solutions)
            if (sol.ok() && (!cheapest || sol.flight.integratedLoss < cheapest->flight.integratedLoss))
                cheapest = &sol;
        QVERIFY(cheapest);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("departure.oem"));
        QCOMPARE(w->exportTrajectory(path, MainWindow::Trajectory::Departure, model::defaultOemEpoch()), QString());
        const auto segments = departureSegments(answer.problem, answer.aim, *cheapest, answer.options);
        const QString branch = QString::fromLatin1(departureBranchName(cheapest->branch)).toUpper();
        checkOem(QString::fromUtf8(readAll(path)), QStringLiteral("EME2000"),
                 QStringLiteral("PERIGEE DEPART N=%1 %2").arg(cheapest->flight.burns.size()).arg(branch), segments.front().states.front());
    }
};

QTEST_MAIN(TestWorkbenchOem)
#include "test_workbench_oem.moc"
