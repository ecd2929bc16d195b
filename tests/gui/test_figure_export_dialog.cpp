// FigureExportDialog (File > Export figure): the figure preselected, the formats, the sizes
// it offers (docs/workbench.md: 1200 x 800 px at 150 dpi to start, the limits exportFigure
// checks), the file name and filter the save dialog proposes, and the data file's name beside
// the figure (docs/workbench.md: tradeoff.png -> tradeoff.csv).

#include "perigee/widgets/figureexportdialog.h"

#include <QComboBox>
#include <QDir>
#include <QSpinBox>
#include <QtTest>

using namespace perigee::widgets;

class TestFigureExportDialog : public QObject {
    Q_OBJECT
private:
    const QStringList m_stems{QStringLiteral("schedule"), QStringLiteral("orbit"), QStringLiteral("tradeoff")};

private slots:
    void theViewedFigureIsPreselected()
    {
        FigureExportDialog dialog(m_stems, 2);
        QCOMPARE(dialog.figureBox()->count(), 3);
        QCOMPARE(dialog.figure(), QStringLiteral("tradeoff"));
        QCOMPARE(FigureExportDialog(m_stems, -1).figure(), QStringLiteral("schedule"));
        QCOMPARE(FigureExportDialog(m_stems, 7).figure(), QStringLiteral("schedule"));
        QVERIFY(FigureExportDialog({}, -1).figure().isEmpty());
    }

    void itStartsAtTheDocumentedSize()
    {
        FigureExportDialog dialog(m_stems, 0);
        QCOMPARE(toString(dialog.format()), QStringLiteral("png"));
        const FigureExportOptions options = dialog.options();
        QCOMPARE(options.width, 1200);
        QCOMPARE(options.height, 800);
        QCOMPARE(options.resolution, 150.0);
        // Within exportFigure's limits, and no further.
        QCOMPARE(dialog.widthBox()->maximum(), maxFigureSize);
        QCOMPARE(dialog.heightBox()->maximum(), maxFigureSize);
        QCOMPARE(dialog.resolutionBox()->minimum(), static_cast<int>(minFigureResolution));
        QCOMPARE(dialog.resolutionBox()->maximum(), static_cast<int>(maxFigureResolution));
    }

    void theChoicesReachTheExport()
    {
        FigureExportDialog dialog(m_stems, 1);
        dialog.formatBox()->setCurrentText(QStringLiteral("PDF"));
        dialog.widthBox()->setValue(640);
        dialog.heightBox()->setValue(480);
        dialog.resolutionBox()->setValue(300);
        QCOMPARE(toString(dialog.format()), QStringLiteral("pdf"));
        QCOMPARE(dialog.options().width, 640);
        QCOMPARE(dialog.options().height, 480);
        QCOMPARE(dialog.options().resolution, 300.0);
        QCOMPARE(dialog.suggestedFileName(), QStringLiteral("orbit.pdf"));
        QCOMPARE(dialog.fileFilter(), QStringLiteral("PDF (*.pdf)"));
        dialog.formatBox()->setCurrentText(QStringLiteral("SVG"));
        QCOMPARE(toString(dialog.format()), QStringLiteral("svg"));
        QCOMPARE(dialog.suggestedFileName(), QStringLiteral("orbit.svg"));
        QCOMPARE(dialog.fileFilter(), QStringLiteral("SVG (*.svg)"));
    }

    void aFileNameGetsTheFormatsSuffixOnlyWithoutOne()
    {
        QCOMPARE(withFigureSuffix(QStringLiteral("/tmp/fig"), FigureFormat::Png), QStringLiteral("/tmp/fig.png"));
        QCOMPARE(withFigureSuffix(QStringLiteral("/tmp/fig.pdf"), FigureFormat::Png), QStringLiteral("/tmp/fig.pdf"));
    }

    void theDataIsWrittenBesideTheFigure()
    {
        QCOMPARE(figureDataPath(QStringLiteral("/tmp/out/tradeoff.png")), QStringLiteral("/tmp/out/tradeoff.csv"));
        QCOMPARE(figureDataPath(QStringLiteral("/tmp/out/families-loss-vs-n.pdf")),
                 QStringLiteral("/tmp/out/families-loss-vs-n.csv"));
    }
};

QTEST_MAIN(TestFigureExportDialog)
#include "test_figure_export_dialog.moc"
