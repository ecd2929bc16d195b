// Where the main window's errors and notes go: a message box over the window on screen; the
// status bar and the log with Options::messageBoxes off (the headless commands, tests) or while
// the window is hidden. The trigger is Copy with no valid schedule (Edit > Copy schedule table).

#include "perigee/widgets/mainwindow.h"

#include <QApplication>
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
};

QTEST_MAIN(TestWorkbenchMessages)
#include "test_workbench_messages.moc"
