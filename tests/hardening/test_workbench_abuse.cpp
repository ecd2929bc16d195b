// The workbench under abuse, offscreen: every slider and switch driven through thousands of
// random values with no pause between them; exports to paths that cannot be written; corrupt
// QSettings; a session file from a newer version.
//
// Frame bound: no single change (the slider's signal, the synchronous recompute, the replot
// of every view, and whatever background result the event loop delivers right after) may hold
// the GUI thread longer than kFrameBoundMs. That bound is the "the application froze" limit,
// not a performance target (the 16 ms target is bench/'s to measure); the test reports the
// median and maximum it measured.

#include "perigee/model/designwithin.h"
#include "perigee/io/session.h"
#include "perigee/widgets/designchart.h"
#include "perigee/widgets/figureexport.h"
#include "perigee/widgets/mainwindow.h"
#include "perigee/widgets/parameterpanel.h"
#include "perigee/widgets/verificationchart.h"

#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QSettings>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>
#include <qcustomplot.h>

#include <algorithm>
#include <memory>
#include <random>

using namespace perigee;
using namespace perigee::model;
using namespace perigee::widgets;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr qint64 kFrameBoundMs = 5000; // ASan + UBSan run the same code 3-10x slower
#else
constexpr qint64 kFrameBoundMs = 1000;
#endif

std::unique_ptr<MainWindow> makeWindow(bool useSettings = false)
{
    MainWindow::Options options;
    options.useSettings = useSettings;
    options.confirmDiscard = false;
    options.messageBoxes = false;
    auto window = std::make_unique<MainWindow>(options);
    window->model()->setBackgroundDelay(0);
    window->resize(1400, 900);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get()))
        qWarning("window not exposed");
    return window;
}

QList<QImage> pictures(const MainWindow& window)
{
    QList<QImage> images;
    for (const auto& [stem, plot] : window.figures())
        images << plot->toPixmap(800, 600, 1.0).toImage();
    return images;
}

// Events drawn: 3000 by default (about 2150 reach a visible, enabled control), scaled by
// PERIGEE_PROPERTY_SCALE (0.25 under scripts/test --sanitize).
int scale()
{
    const double s = qEnvironmentVariableIsSet("PERIGEE_PROPERTY_SCALE") ? qgetenv("PERIGEE_PROPERTY_SCALE").toDouble() : 1.0;
    return std::max(1, static_cast<int>(s * 3000));
}

} // namespace

class TestWorkbenchAbuse : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void slidersDraggedAtRandom();
    void infeasibleSettingsNeverShowAnOlderIntegration();
    void exportToUnwritablePaths();
    void corruptSettingsAreIgnored();
    void newerSessionOpensWhatItUnderstands();
};

void TestWorkbenchAbuse::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true); // QSettings go to ~/.qttest, not the user's
    QCoreApplication::setOrganizationName(QStringLiteral("perigee-hardening-test"));
    QCoreApplication::setApplicationName(QStringLiteral("test_workbench_abuse"));
    QSettings().clear();
}

void TestWorkbenchAbuse::slidersDraggedAtRandom()
{
    auto window = makeWindow();
    QVERIFY(window->model()->waitForBackground());
    ParameterPanel* panel = window->parameterPanel();
    const QList<LinkedParameter*> parameters{panel->vinf(), panel->burns(), panel->lambda(), panel->transferTime(),
                                             panel->thrustToWeight(), panel->specificImpulse(), panel->altitude()};
    const QList<QComboBox*> switches{panel->bodyCombo(), panel->modeCombo(), panel->unitsCombo(), panel->steeringCombo()};
    std::mt19937_64 rng(0x5eed0201);
    const int events = scale();
    std::vector<qint64> frames;
    frames.reserve(events);
    QElapsedTimer total;
    total.start();
    for (int i = 0; i < events; ++i) {
        QElapsedTimer frame;
        frame.start();
        const int pick = std::uniform_int_distribution<int>(0, 99)(rng);
        if (pick < 90) {
            QSlider* slider = parameters[pick % parameters.size()]->slider();
            if (!slider->isEnabled() || !slider->isVisible())
                continue;
            const int kind = pick % 3;
            if (kind == 0) // a jump, as a click on the groove does
                slider->setValue(std::uniform_int_distribution<int>(slider->minimum(), slider->maximum())(rng));
            else if (kind == 1) // a drag: the handle moves in small steps, one event each
                slider->triggerAction(pick % 2 ? QAbstractSlider::SliderSingleStepAdd : QAbstractSlider::SliderSingleStepSub);
            else
                QTest::keyClick(slider, pick % 2 ? Qt::Key_PageUp : Qt::Key_PageDown);
        } else {
            QComboBox* combo = switches[pick % switches.size()];
            if (combo->count() > 0)
                combo->setCurrentIndex(std::uniform_int_distribution<int>(0, combo->count() - 1)(rng));
        }
        QCoreApplication::processEvents(); // deliver whatever arrived: background results too
        frames.push_back(frame.elapsed());
    }
    const qint64 elapsed = total.elapsed();
    QVERIFY(!frames.empty());
    std::sort(frames.begin(), frames.end());
    const qint64 median = frames[frames.size() / 2], worst = frames.back();
    qInfo("%zu changes in %lld ms: median %lld ms, 99th percentile %lld ms, max %lld ms per change (bound %lld ms)",
          frames.size(), elapsed, median, frames[frames.size() * 99 / 100], worst, kFrameBoundMs);
    QVERIFY2(worst <= kFrameBoundMs, qPrintable(QStringLiteral("a change held the GUI thread %1 ms").arg(worst)));

    // No stale result: once the background work for the final settings has landed, the window
    // shows exactly what a fresh window shows for those settings.
    QVERIFY(window->model()->waitForBackground());
    const io::WorkbenchSettings last = window->model()->settings();
    QCOMPARE(window->model()->results().settings, last);
    QCOMPARE(window->model()->results().generation, window->model()->generation());
    auto reference = makeWindow();
    // Infeasible final settings keep the last valid plots on screen, dimmed, so the
    // picture depends on which settings were last valid: drive the reference through those
    // first, then straight on to the final ones, as the storm did (the background work of the
    // superseded settings is cancelled in both windows).
    // When the storm's last valid settings finished their background work (integration and
    // fine tradeoff) before being superseded, the dimmed plots show it: let the reference
    // finish it too.
    if (!window->model()->results().scheduleOk && !window->model()->lastValid()) {
        // The storm's last valid schedule was of another body, orbit or engine, and was dropped
        // (dimmed plots never mix two problems): drop the reference's Appendix B one too, by
        // way of settings of yet another problem that have no schedule (N = 0 is no input).
        io::WorkbenchSettings other = last;
        other.parkingAltitude += 1000.0;
        other.burns = 0;
        reference->model()->setSettings(other);
        QVERIFY(!reference->model()->lastValid());
    }
    if (!window->model()->results().scheduleOk && window->model()->lastValid()) {
        reference->model()->setSettings(window->model()->lastValid()->settings);
        if (window->model()->lastValid()->verificationDone)
            QVERIFY(reference->model()->waitForBackground());
    }
    reference->model()->setSettings(last);
    QVERIFY(reference->model()->waitForBackground());
    QCoreApplication::processEvents();
    QCOMPARE(window->headlineLabel()->text(), reference->headlineLabel()->text());
    QCOMPARE(window->problemLabel()->text(), reference->problemLabel()->text());
    // The loss-against-N view: once both sweeps are done for the final case, the same points
    // (a point of a superseded case would show as a difference).
    QVERIFY(window->designChart()->waitForSweep());
    QVERIFY(reference->designChart()->waitForSweep());
    // And the offer's design within T_s (a superseded one's answer would show as a difference).
    QVERIFY(window->designWithin()->waitForFinished(60000));
    QVERIFY(reference->designWithin()->waitForFinished(60000));
    QCoreApplication::processEvents();
    QCOMPARE(window->designOfferButton()->text(), reference->designOfferButton()->text());
    const QList<QImage> abused = pictures(*window), fresh = pictures(*reference);
    QCOMPARE(abused.size(), fresh.size());
    const auto figures = window->figures();
    qInfo("final settings %s; last valid settings' background %s", window->model()->results().scheduleOk ? "feasible" : "infeasible",
          window->model()->lastValid() && window->model()->lastValid()->verificationDone ? "finished" : "not finished");
    for (int i = 0; i < abused.size(); ++i) {
        if (abused[i] != fresh[i] && qEnvironmentVariableIsSet("PERIGEE_ABUSE_DUMP")) {
            abused[i].save(QStringLiteral("/tmp/abused-%1.png").arg(figures[i].first));
            fresh[i].save(QStringLiteral("/tmp/fresh-%1.png").arg(figures[i].first));
        }
        QVERIFY2(abused[i] == fresh[i], qPrintable(QStringLiteral("figure '%1' differs from a fresh window's").arg(figures[i].first)));
    }
}

// Infeasible settings dim the plots on the last valid settings. The verification
// chart must then show the last valid settings' integration when it finished, and nothing when
// it did not: never the integration of an older setting that happened to finish earlier.
// Appendix B with N = 1 is infeasible: one burn of the whole Delta-V_I lasts far over Tb_max.
void TestWorkbenchAbuse::infeasibleSettingsNeverShowAnOlderIntegration()
{
    auto window = makeWindow();
    WorkbenchModel* model = window->model();
    auto picture = [&window] {
        for (const auto& [stem, plot] : window->figures())
            if (stem == QLatin1String("verification"))
                return plot->toPixmap(800, 600, 1.0).toImage();
        return QImage();
    };
    QVERIFY(model->waitForBackground());
    QVERIFY(model->results().scheduleOk);
    QVERIFY(window->verificationChart()->integratedBars(0)); // Appendix B, integrated
    io::WorkbenchSettings valid = model->settings();
    valid.vinf *= 1.1;
    io::WorkbenchSettings infeasible = valid;
    infeasible.burns = 1;

    // The new valid settings are superseded before their integration starts.
    model->setSettings(valid);
    model->setSettings(infeasible);
    QVERIFY(model->waitForBackground());
    QCoreApplication::processEvents();
    QVERIFY(!model->results().scheduleOk);
    QVERIFY(model->lastValid() && !model->lastValid()->verificationDone);
    QVERIFY2(!window->verificationChart()->integratedBars(0), "the chart still shows Appendix B's integration");

    // The same valid settings, integrated this time, then infeasible again: their integration stays.
    model->setSettings(valid);
    QVERIFY(model->waitForBackground());
    const QImage integrated = picture();
    QVERIFY(!integrated.isNull());
    model->setSettings(infeasible);
    QVERIFY(model->waitForBackground());
    QCoreApplication::processEvents();
    QVERIFY(window->verificationChart()->integratedBars(0));
    QVERIFY(model->lastValid() && model->lastValid()->verificationDone);
    QCOMPARE(model->lastValid()->settings, valid);
    // The same figure (the export has no dimming), dimmed on screen.
    QCOMPARE(picture(), integrated);
    QVERIFY(window->verificationChart()->isStale());
}

void TestWorkbenchAbuse::exportToUnwritablePaths()
{
    auto window = makeWindow();
    QVERIFY(window->model()->waitForBackground());
    const auto figures = window->figures();
    QVERIFY(!figures.isEmpty());
    const QString stem = figures.first().first;
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // An existing export that every failed attempt must leave as it was.
    const QString old = dir.filePath(QStringLiteral("old.png"));
    {
        QFile f(old);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("the old figure");
    }
    const auto unchanged = [&] {
        QFile f(old);
        return f.open(QIODevice::ReadOnly) && f.readAll() == "the old figure";
    };
    const QString notAFolder = old + QStringLiteral("/figure.png"); // a path through a file
    for (const QString& path : {dir.path(), notAFolder, QStringLiteral("/proc/perigee/figure.png"), QStringLiteral("/proc/version")}) {
        for (FigureFormat format : {FigureFormat::Png, FigureFormat::Pdf, FigureFormat::Svg}) {
            const QString message = window->exportFigureTo(stem, path, format);
            QVERIFY2(!message.isEmpty(), qPrintable(QStringLiteral("export to %1 reported success").arg(path)));
        }
        for (io::ReportFormat format : {io::ReportFormat::Csv, io::ReportFormat::Json})
            QVERIFY2(!window->exportSchedule(path, format).isEmpty(), qPrintable(path));
        QVERIFY2(!window->saveSession(path).isEmpty(), qPrintable(path));
    }
    QVERIFY(QFileInfo(dir.path()).isDir());
    // Bad options on an existing file: refused before anything is written.
    FigureExportOptions huge;
    huge.width = maxFigureSize + 1;
    QVERIFY(!window->exportFigureTo(stem, old, FigureFormat::Png, huge).isEmpty());
    FigureExportOptions dense;
    dense.resolution = maxFigureResolution * 10;
    QVERIFY(!window->exportFigureTo(stem, old, FigureFormat::Pdf, dense).isEmpty());
    QVERIFY(unchanged());
    // And a good export still replaces it.
    QCOMPARE(window->exportFigureTo(stem, old, FigureFormat::Png), QString());
    QVERIFY(QImage(old).width() > 0);
}

void TestWorkbenchAbuse::corruptSettingsAreIgnored()
{
    {
        QSettings settings;
        settings.setValue(QStringLiteral("window/geometry"), QByteArray("\x01\x02 not a geometry", 18));
        settings.setValue(QStringLiteral("window/state"), 42);
        settings.setValue(QStringLiteral("session/last"), QByteArray("{\"format\": \"perigee-session\", \"version\": 1, \"burns\": \"many\""));
        settings.setValue(QStringLiteral("session/recent"), QVariantMap{{QStringLiteral("x"), 1}});
        settings.sync();
    }
    QTest::ignoreMessage(QtWarningMsg, QRegularExpression(QStringLiteral("ignoring the stored window geometry")));
    QTest::ignoreMessage(QtWarningMsg, QRegularExpression(QStringLiteral("ignoring the stored window layout")));
    QTest::ignoreMessage(QtWarningMsg, QRegularExpression(QStringLiteral("ignoring the stored last session")));
    {
        auto window = makeWindow(true);
        QCOMPARE(window->model()->settings(), io::appendixBSettings());
        QVERIFY(!window->headlineLabel()->text().isEmpty());
        window->close();
    }
    // The settings file itself replaced by garbage bytes: still starts.
    const QString file = QSettings().fileName();
    {
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        static const char garbage[] = "\xff\xfe[window\x00]\ngeometry=@ByteArray(\x10\x20\nstate=\x7f";
        f.write(garbage, sizeof garbage - 1); // the embedded NUL is part of the garbage
    }
    {
        auto window = makeWindow(true);
        QVERIFY(window->model()->results().inputsValid);
        window->close();
    }
    QSettings().clear();
}

void TestWorkbenchAbuse::newerSessionOpensWhatItUnderstands()
{
    QFile preset(QStringLiteral(":/presets/appendix-b.perigee"));
    QByteArray base;
    if (preset.open(QIODevice::ReadOnly))
        base = preset.readAll();
    else
        base = io::sessionToJson(io::appendixBSettings());
    QJsonObject doc = QJsonDocument::fromJson(base).object();
    QVERIFY(!doc.isEmpty());
    doc[QStringLiteral("version")] = io::sessionFormatVersion + 7;
    doc[QStringLiteral("vinf_m_per_s")] = 1000.0;
    doc[QStringLiteral("burns")] = 4;
    doc[QStringLiteral("plasmaDrive")] = QJsonObject{{QStringLiteral("enabled"), true}};
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("future.perigee"));
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(doc).toJson());
    }
    auto window = makeWindow();
    QTest::ignoreMessage(QtInfoMsg, QRegularExpression(QStringLiteral("newer")));
    QCOMPARE(window->openSession(path), QString());
    QCOMPARE(window->model()->settings().vinf, 1000.0);
    QCOMPARE(window->model()->settings().burns, 4);
    QVERIFY(window->statusBar()->currentMessage().contains(QStringLiteral("newer")));
    QVERIFY(window->statusBar()->currentMessage().contains(QStringLiteral("plasmaDrive")));
}

QTEST_MAIN(TestWorkbenchAbuse)
#include "test_workbench_abuse.moc"
