// exportFigure: every format writes a valid file (PNG decodes and is not blank, PDF starts
// with %PDF, SVG parses as XML with an <svg> root), the PNG honours size and resolution, and
// a failed export names what failed and leaves an existing file untouched.

#include "plot_fixtures.h"

#include "perigee/widgets/figureexport.h"
#include "perigee/widgets/schedulechart.h"

#include <QImage>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <cmath>

using namespace perigee;
using namespace perigee::widgets;

class TestFigureExport : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    ScheduleChart* m_chart = nullptr;

    QByteArray readAll(const QString& path)
    {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_chart = new ScheduleChart;
        m_chart->setSchedule(fixtures::appendixB(), fixtures::figure48Schedule(0.0), UnitSystem::Thesis);
        m_chart->resize(700, 300);
    }
    void cleanupTestCase() { delete m_chart; }

    void formatNames()
    {
        QCOMPARE(figureFormatFromString(QStringLiteral("PNG")), std::optional<FigureFormat>(FigureFormat::Png));
        QCOMPARE(figureFormatFromString(QStringLiteral(" svg ")), std::optional<FigureFormat>(FigureFormat::Svg));
        QCOMPARE(figureFormatFromString(QStringLiteral("pdf")), std::optional<FigureFormat>(FigureFormat::Pdf));
        QVERIFY(!figureFormatFromString(QStringLiteral("jpeg")));
        for (FigureFormat f : {FigureFormat::Png, FigureFormat::Pdf, FigureFormat::Svg})
            QCOMPARE(figureFormatFromString(toString(f)), std::optional<FigureFormat>(f));
    }

    void png()
    {
        const QString path = m_dir.filePath(QStringLiteral("schedule.png"));
        QCOMPARE(exportFigure(m_chart->plot(), path, FigureFormat::Png, 640, 320, 96.0), QString());
        QImage image;
        QVERIFY(image.load(path, "PNG"));
        QCOMPARE(image.size(), QSize(640, 320));
        QVERIFY(fixtures::distinctColours(image) > 8); // not blank: bars, text, axes
    }

    void pngWritesThePixelSizeAskedFor()
    {
        // 1200 x 800 px at 150 dpi is 1200 x 800 px (not 1875 x 1250, the size scaled by 150/96),
        // with 150 dpi = 150 / 0.0254 dots per metre in the file.
        const QString path = m_dir.filePath(QStringLiteral("schedule-150.png"));
        QCOMPARE(exportFigure(m_chart->plot(), path, FigureFormat::Png, 1200, 800, 150.0), QString());
        QImage image;
        QVERIFY(image.load(path, "PNG"));
        QCOMPARE(image.size(), QSize(1200, 800));
        QCOMPARE(image.dotsPerMeterX(), static_cast<int>(std::lround(150.0 / 0.0254)));
        QVERIFY(fixtures::distinctColours(image) > 8);
        // An odd size at an odd resolution is still exact.
        QCOMPARE(exportFigure(m_chart->plot(), path, FigureFormat::Png, 777, 333, 131.0), QString());
        QVERIFY(image.load(path, "PNG"));
        QCOMPARE(image.size(), QSize(777, 333));
    }

    void pdf()
    {
        const QString path = m_dir.filePath(QStringLiteral("schedule.pdf"));
        QCOMPARE(exportFigure(m_chart->plot(), path, FigureFormat::Pdf, 640, 320), QString());
        const QByteArray bytes = readAll(path);
        QVERIFY(bytes.startsWith("%PDF"));
        QVERIFY(bytes.size() > 1000);
    }

    void svg()
    {
        const QString path = m_dir.filePath(QStringLiteral("schedule.svg"));
        QCOMPARE(exportFigure(m_chart->plot(), path, FigureFormat::Svg, 640, 320), QString());
        QXmlStreamReader xml(readAll(path));
        bool sawSvg = false, sawText = false;
        while (!xml.atEnd()) {
            xml.readNext();
            if (xml.isStartElement() && xml.name() == QLatin1String("svg"))
                sawSvg = true;
            if (xml.isStartElement() && xml.name() == QLatin1String("text"))
                sawText = true;
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QVERIFY(sawSvg);
        QVERIFY(sawText); // the labels are text, not only paths
    }

    void failureLeavesFileUntouched_data()
    {
        QTest::addColumn<int>("width");
        QTest::addColumn<double>("resolution");
        QTest::addColumn<QString>("expected");
        QTest::newRow("negative width") << -5 << 96.0 << QStringLiteral("figure size");
        QTest::newRow("huge width") << maxFigureSize + 1 << 96.0 << QStringLiteral("figure size");
        QTest::newRow("resolution") << 400 << 5000.0 << QStringLiteral("resolution");
    }

    void failureLeavesFileUntouched()
    {
        QFETCH(int, width);
        QFETCH(double, resolution);
        QFETCH(QString, expected);
        const QString path = m_dir.filePath(QStringLiteral("keep.png"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("previous contents");
        }
        for (FigureFormat format : {FigureFormat::Png, FigureFormat::Pdf, FigureFormat::Svg}) {
            const QString error = exportFigure(m_chart->plot(), path, format, width, 300, resolution);
            QVERIFY2(error.contains(expected), qPrintable(error));
            QCOMPARE(readAll(path), QByteArray("previous contents"));
        }
    }

    void unwritableDirectory()
    {
        const QString path = m_dir.filePath(QStringLiteral("no/such/dir/figure.svg"));
        for (FigureFormat format : {FigureFormat::Png, FigureFormat::Pdf, FigureFormat::Svg}) {
            const QString error = exportFigure(m_chart->plot(), path, format, 300, 200);
            QVERIFY2(error.contains(QStringLiteral("cannot write")), qPrintable(error));
            QVERIFY(!QFile::exists(path));
        }
        QVERIFY(!exportFigure(nullptr, m_dir.filePath(QStringLiteral("x.png")), FigureFormat::Png).isEmpty());
    }
};

QTEST_MAIN(TestFigureExport)
#include "test_figure_export.moc"
