#include "perigee/widgets/application.h"

#include "perigee/model/designwithin.h"
#include "perigee/widgets/coppspanel.h"
#include "perigee/widgets/departurepanel.h"
#include "perigee/widgets/designchart.h"
#include "perigee/widgets/designtimechart.h"
#include "perigee/widgets/mainwindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QImage>
#include <QPixmap>
#include <QRegularExpression>
#include <QSaveFile>
#include <QTabWidget>

#include <cstdio>
#include <cstring>

namespace perigee::widgets {

QSize parseSize(const QString& text)
{
    static const QRegularExpression pattern(QStringLiteral("^(\\d{3,4})[xX](\\d{3,4})$"));
    const auto match = pattern.match(text.trimmed());
    if (!match.hasMatch())
        return {};
    const int w = match.captured(1).toInt();
    const int h = match.captured(2).toInt();
    if (w < 200 || h < 200 || w > 8000 || h > 8000)
        return {};
    return {w, h};
}

QString renderScreenshot(MainWindow& window, const QString& path, const QSize& size)
{
    window.resize(size);
    window.show();
    QApplication::processEvents();
    window.model()->waitForBackground();
    window.designChart()->waitForSweep();
    window.designWithin()->waitForFinished(60000);
    if (window.designChart()->timeChart()->isVisible())
        window.designChart()->timeChart()->waitForTradeoff();
    window.coppsPanel()->waitForResults();
    window.departurePanel()->waitForResults();
    for (int i = 0; i < 5; ++i)
        QApplication::processEvents();
    const QImage image = window.grab().toImage();
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    if (!image.save(&file, "PNG") || !file.commit())
        return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    return {};
}

namespace {

// The headless commands render offscreen unless the caller chose a platform.
bool isHeadless(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        const char* arg = argv[i];
        if (!std::strcmp(arg, "--screenshot") || !std::strcmp(arg, "--export-figures") || !std::strcmp(arg, "--help")
            || !std::strcmp(arg, "-h") || !std::strcmp(arg, "--version") || !std::strcmp(arg, "-v")
            || !std::strncmp(arg, "--screenshot=", 13) || !std::strncmp(arg, "--export-figures=", 17))
            return true;
    }
    return false;
}

// The options of the command line, beside the positional SESSION.
struct CommandLine {
    QCommandLineOption screenshot{QStringLiteral("screenshot"),
                                  QStringLiteral("Render the main window offscreen to <file> (PNG) and exit."),
                                  QStringLiteral("file")};
    QCommandLineOption size{QStringLiteral("size"),
                                  QStringLiteral("Window size for --screenshot and --export-figures, e.g. 1600x1000."),
                                  QStringLiteral("WxH"), QStringLiteral("1600x1000")};
    QCommandLineOption figureSize{QStringLiteral("figure-size"),
                                        QStringLiteral("Pixel size of each PNG --export-figures writes (PDF: points), "
                                                       "e.g. 1200x800."),
                                        QStringLiteral("WxH"), QStringLiteral("1200x800")};
    // Not --session: QApplication takes -session/--session (X11 session management) out of argv.
    QCommandLineOption session{QStringLiteral("open"),
                                     QStringLiteral("Session (.perigee) to use instead of the Appendix B case."),
                                     QStringLiteral("file")};
    QCommandLineOption exportFigures{QStringLiteral("export-figures"),
                                           QStringLiteral("Write every plot as PNG and PDF, and the schedule as CSV and "
                                                          "JSON, into <dir>, then exit."),
                                           QStringLiteral("dir")};
    QCommandLineOption tab{QStringLiteral("tab"),
                                 QStringLiteral("Show the tab whose title starts with <name> (e.g. \"Loss\", \"Families\"; "
                                                "\"Loss/against total time\" for a view of that tab) for --screenshot or on start."),
                                 QStringLiteral("name")};
};

// --tab NAME[/VIEW]: shows the tab whose title starts with NAME (and, in a tab with views of its
// own, the view whose title starts with VIEW); false (with a message) when none does.
bool selectTab(MainWindow& window, const QString& path)
{
    const QString name = path.section(QLatin1Char('/'), 0, 0);
    const QString view = path.section(QLatin1Char('/'), 1);
    auto* tabs = window.findChild<QTabWidget*>(QStringLiteral("plotTabs"));
    int found = -1;
    for (int i = 0; tabs && i < tabs->count() && found < 0; ++i)
        if (tabs->tabText(i).remove(QLatin1Char('&')).startsWith(name, Qt::CaseInsensitive))
            found = i;
    if (found < 0) {
        QStringList names;
        for (int i = 0; tabs && i < tabs->count(); ++i)
            names << tabs->tabText(i).remove(QLatin1Char('&'));
        std::fprintf(stderr, "perigee: --tab '%s' names no tab (%s)\n", qPrintable(name),
                     qPrintable(names.join(QStringLiteral(", "))));
        return false;
    }
    tabs->setCurrentIndex(found);
    if (view.isEmpty())
        return true;
    if (auto* views = tabs->widget(found)->findChild<QTabWidget*>())
        for (int i = 0; i < views->count(); ++i)
            if (views->tabText(i).remove(QLatin1Char('&')).startsWith(view, Qt::CaseInsensitive)) {
                views->setCurrentIndex(i);
                return true;
            }
    std::fprintf(stderr, "perigee: --tab '%s' names no view of that tab\n", qPrintable(path));
    return false;
}

// --screenshot and --export-figures: the exit status.
int runBatch(MainWindow& window, const QCommandLineParser& parser, const CommandLine& options)
{
    const QCommandLineOption& size = options.size;
    const QCommandLineOption& figureSize = options.figureSize;
    const QCommandLineOption& screenshot = options.screenshot;
    const QCommandLineOption& exportFigures = options.exportFigures;
    int status = 0;
    const QSize windowSize = parseSize(parser.value(size));
    if (!windowSize.isValid()) {
        std::fprintf(stderr, "perigee: --size '%s' is not WxH with each side 200..8000 px\n", qPrintable(parser.value(size)));
        return 2;
    }
    const QSize minimum = window.minimumSizeHint().expandedTo(window.minimumSize());
    if (windowSize.width() < minimum.width() || windowSize.height() < minimum.height()) {
        std::fprintf(stderr, "perigee: --size %s is smaller than the window can be: use at least %dx%d\n",
                     qPrintable(parser.value(size)), minimum.width(), minimum.height());
        return 2;
    }
    const QSize figurePixels = parseSize(parser.value(figureSize));
    if (!figurePixels.isValid()) {
        std::fprintf(stderr, "perigee: --figure-size '%s' is not WxH with each side 200..8000 px\n",
                     qPrintable(parser.value(figureSize)));
        return 2;
    }
    if (parser.isSet(screenshot)) {
        const QString error = renderScreenshot(window, parser.value(screenshot), windowSize);
        if (!error.isEmpty()) {
            std::fprintf(stderr, "perigee: %s\n", qPrintable(error));
            status = 1;
        }
    }
    if (parser.isSet(exportFigures)) {
        window.resize(windowSize);
        window.show();
        QApplication::processEvents();
        const QString error = window.exportAll(parser.value(exportFigures), figurePixels);
        if (!error.isEmpty()) {
            std::fprintf(stderr, "perigee: %s\n", qPrintable(error));
            status = 1;
        }
    }
    return status;
}

} // namespace

int runWorkbench(int argc, char** argv, const char* version)
{
    if (isHeadless(argc, argv) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");

    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("perigee"));
    QApplication::setApplicationDisplayName(QStringLiteral("Perigee"));
    QApplication::setOrganizationName(QStringLiteral("Perigee"));
    QApplication::setApplicationVersion(QString::fromLatin1(version));
    QApplication::setDesktopFileName(QStringLiteral("perigee"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/perigee/perigee.svg")));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Perigee: optimal N-burn perigee-propulsion escape workbench (Singleton 1971, Copps 1965).\n"
        "Without options, opens the workbench on the Appendix B case (or SESSION)."));
    parser.addHelpOption();
    parser.addVersionOption();
    const CommandLine options;
    parser.addOptions({options.screenshot, options.size, options.figureSize, options.session, options.exportFigures, options.tab});
    parser.addPositionalArgument(QStringLiteral("SESSION"), QStringLiteral("A .perigee session to open."), QStringLiteral("[SESSION]"));
    parser.process(app);

    const bool batch = parser.isSet(options.screenshot) || parser.isSet(options.exportFigures);
    MainWindow::Options windowOptions;
    windowOptions.useSettings = !batch;
    windowOptions.confirmDiscard = !batch;
    windowOptions.messageBoxes = !batch;
    MainWindow window(windowOptions);

    QString sessionPath = parser.value(options.session);
    if (sessionPath.isEmpty() && !parser.positionalArguments().isEmpty())
        sessionPath = parser.positionalArguments().constFirst();
    if (!sessionPath.isEmpty()) {
        const QString error = window.openSession(sessionPath);
        if (!error.isEmpty()) {
            std::fprintf(stderr, "perigee: %s\n", qPrintable(error));
            if (batch)
                return 2;
        }
    }
    if (parser.isSet(options.tab) && !selectTab(window, parser.value(options.tab)))
        return 2;
    if (batch)
        return runBatch(window, parser, options);
    window.show();
    return QApplication::exec();
}

} // namespace perigee::widgets
