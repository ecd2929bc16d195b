// Where the main window's errors and notes go: a message box over the window on screen; the
// status bar and the log with Options::messageBoxes off (the headless commands, tests) or while
// the window is hidden. The trigger is Copy with no valid schedule (Edit > Copy schedule table).

#include "perigee/model/reasontext.h"
#include "perigee/widgets/mainwindow.h"

#include <QApplication>
#include <cmath>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>
#include <QtTest>

using namespace perigee;
using namespace perigee::model;
using namespace perigee::widgets;

namespace {

std::unique_ptr<MainWindow> windowWithoutSchedule(bool messageBoxes, bool shown)
{
    MainWindow::Options options;
    options.useSettings = false;
    options.confirmDiscard = false;
    options.messageBoxes = messageBoxes;
    auto w = std::make_unique<MainWindow>(options);
    w->model()->setBackgroundEnabled(false);
    WorkbenchSettings s = w->model()->settings();
    s.burns = 1; // Appendix B's one burn lasts past Tb_max: no valid schedule
    w->model()->setSettings(s);
    if (shown) {
        w->show();
        if (!QTest::qWaitForWindowExposed(w.get()))
            qWarning("window not exposed");
    }
    return w;
}

// Closes the first message box that opens, returning its text through `text`.
void closeNextBox(QString* text, QMessageBox::Icon* icon)
{
    QTimer::singleShot(0, [text, icon] {
        for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* box = qobject_cast<QMessageBox*>(top); box && box->isVisible()) {
                *text = box->text();
                *icon = box->icon();
                box->accept();
                return;
            }
    });
}

const QString nothingToCopy = QStringLiteral("Nothing to copy");

} // namespace

class TestWorkbenchMessages : public QObject {
    Q_OBJECT
private slots:
    void anErrorOnScreenIsAMessageBox()
    {
        auto w = windowWithoutSchedule(true, true);
        QVERIFY(!w->model()->results().scheduleOk);
        QString text;
        QMessageBox::Icon icon = QMessageBox::NoIcon;
        closeNextBox(&text, &icon);
        w->copySchedule();
        QVERIFY2(text.startsWith(nothingToCopy), qPrintable(text));
        QCOMPARE(icon, QMessageBox::Warning);
    }

    void otherwiseItGoesToTheStatusBarAndTheLog_data()
    {
        QTest::addColumn<bool>("messageBoxes");
        QTest::addColumn<bool>("shown");
        QTest::newRow("message boxes off") << false << true;
        QTest::newRow("window hidden") << true << false;
    }

    void otherwiseItGoesToTheStatusBarAndTheLog()
    {
        QFETCH(bool, messageBoxes);
        QFETCH(bool, shown);
        auto w = windowWithoutSchedule(messageBoxes, shown);
        QString text;
        QMessageBox::Icon icon = QMessageBox::NoIcon;
        closeNextBox(&text, &icon);
        QTest::ignoreMessage(QtWarningMsg, QRegularExpression(QStringLiteral("^perigee: Nothing to copy")));
        w->copySchedule();
        QVERIFY(text.isEmpty()); // no box opened
        QVERIFY(w->statusBar()->currentMessage().startsWith(nothingToCopy));
    }

    // An input outside its range: the problem line names it with the workbench's symbols, while
    // the error itself keeps core's ASCII (the CLI prints it so). Appendix B's escape speed is
    // sqrt(2 mu / r) = 34 140 ft/s, so 1e7 ft/s is far past V_inf <= 10 VE; 1e13 m is past
    // |lambda| <= 1e12 m.
    void anInputErrorNamesItsSymbolsInUnicode_data()
    {
        QTest::addColumn<bool>("lambda");
        QTest::addColumn<QString>("ascii");
        QTest::addColumn<QString>("shown");
        QTest::newRow("V_inf") << false << QStringLiteral("V_inf = ") << QStringLiteral("V\u221E = ");
        QTest::newRow("lambda") << true << QStringLiteral("lambda = ") << QStringLiteral("\u03BB = ");
    }

    void anInputErrorNamesItsSymbolsInUnicode()
    {
        QFETCH(bool, lambda);
        QFETCH(QString, ascii);
        QFETCH(QString, shown);
        auto w = windowWithoutSchedule(false, false);
        WorkbenchSettings s = w->model()->settings();
        if (lambda) {
            s.mode = ScheduleMode::FixedLambda;
            s.lambda = 1.0e13;
        } else {
            s.targetKind = io::TargetKind::Vinf;
            s.vinf = 1.0e7 * 0.3048;
        }
        w->model()->setSettings(s);
        const WorkbenchResults& r = w->model()->results();
        QVERIFY(!r.inputsValid);
        QVERIFY2(r.inputError.startsWith(ascii), qPrintable(r.inputError));
        const QString problem = w->model()->problemText();
        QVERIFY2(problem.startsWith(shown), qPrintable(problem));
        // The amounts are in the user's (thesis) units: the 1e7 ft/s given, or 1e13 m / 0.3048 m/ft.
        QVERIFY2(s.units == UnitSystem::Thesis, "the window opens in thesis units");
        const QString value = lambda ? QStringLiteral("3.28084e+13 ft is out of range") : QStringLiteral("1e+07 ft/s is out of range");
        QVERIFY2(problem.mid(shown.size()).startsWith(value), qPrintable(problem));
    }

    // A reason's setting is named as the workbench's control where it has one (the N spin box
    // and the parking apogee are labelled so in the parameter panel), and as the CLI option
    // where the user can set it only there.
    void aReasonNamesTheWorkbenchControl()
    {
        auto w = windowWithoutSchedule(false, false);
        const QString why = perigee::model::reasonText("use more burns (" + perigee::Reason(perigee::Setting::Burns) + ") or a lower " +
                                                           perigee::Reason(perigee::Setting::ParkingApogee),
                                                       perigee::UnitSystem::SI);
        QCOMPARE(why, QStringLiteral("use more burns (Burns N) or a lower Parking apogee altitude"));
        QStringList labels;
        for (const QLabel* label : w->findChildren<QLabel*>())
            labels << label->text();
        QVERIFY2(labels.contains(QStringLiteral("Burns N")) && labels.contains(QStringLiteral("Parking apogee altitude")),
                 qPrintable(labels.join(QStringLiteral(" | "))));
        QCOMPARE(perigee::model::reasonText(perigee::Reason(perigee::Setting::MaxEvaluations), perigee::UnitSystem::SI),
                 QStringLiteral("--max-evaluations"));
        // A design asked within the required T_s: its time cap is that control.
        const perigee::Reason timeCap = "the time cap (" + perigee::Reason(perigee::Setting::MaxTotalTime) + ")";
        QCOMPARE(perigee::model::reasonTextWithinTransferTime(timeCap, perigee::UnitSystem::SI),
                 QStringLiteral("the time cap (Required transfer time T_s)"));
        QVERIFY(labels.contains(QStringLiteral("Required transfer time T_s")));
    }

    // The C3 control's label gives the orbit the value means, since C3 in ft²/s² is a nine-digit
    // number: V∞ = sqrt(C3) for an escape (14.06 km²/s²: 3749.67 m/s = 12302 ft/s), the apogee
    // altitude 2a - R - R_body with a = -mu/C3 for a bound target.
    void theC3LabelSaysWhatItMeans()
    {
        auto w = windowWithoutSchedule(false, false);
        auto c3Label = [&w]() {
            for (const QLabel* label : w->findChildren<QLabel*>())
                if (label->text().startsWith(QStringLiteral("Energy C3")))
                    return label->text();
            return QString();
        };
        WorkbenchSettings s = w->model()->settings();
        s.units = UnitSystem::Thesis;
        s.targetKind = io::TargetKind::C3;
        s.c3 = 14.06e6;
        w->model()->setSettings(s);
        QCOMPARE(c3Label(), QStringLiteral("Energy C3 (V\u221E = %1 ft/s)").arg(std::sqrt(14.06e6) / 0.3048, 0, 'f', 0));
        s.units = UnitSystem::SI;
        s.c3 = -1.671e6;
        w->model()->setSettings(s);
        const double a = s.problem().gravitationalParameter / 1.671e6;
        const double apogee = 2.0 * a - s.parkingRadius() - s.bodyRadius;
        QCOMPARE(c3Label(), QStringLiteral("Energy C3 (apogee %1 km)").arg(apogee / 1e3, 0, 'f', 0));
    }
};

QTEST_MAIN(TestWorkbenchMessages)
#include "test_workbench_messages.moc"
