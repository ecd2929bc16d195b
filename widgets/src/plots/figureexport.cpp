#include "perigee/widgets/figureexport.h"

#include <qcustomplot.h>

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QTemporaryDir>

#include <cmath>

namespace perigee::widgets {

QString toString(FigureFormat format)
{
    switch (format) {
    case FigureFormat::Png: return QStringLiteral("png");
    case FigureFormat::Pdf: return QStringLiteral("pdf");
    case FigureFormat::Svg: return QStringLiteral("svg");
    }
    return {};
}

std::optional<FigureFormat> figureFormatFromString(const QString& text)
{
    const QString t = text.trimmed().toLower();
    if (t == QLatin1String("png"))
        return FigureFormat::Png;
    if (t == QLatin1String("pdf"))
        return FigureFormat::Pdf;
    if (t == QLatin1String("svg"))
        return FigureFormat::Svg;
    return std::nullopt;
}

namespace {

QString commitBytes(const QString& path, const QByteArray& bytes)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    if (file.write(bytes) != bytes.size()) {
        const QString error = file.errorString();
        file.cancelWriting();
        return QStringLiteral("cannot write %1: %2").arg(path, error);
    }
    if (!file.commit())
        return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    return {};
}

QString writeSvg(QCustomPlot* plot, const QString& path, int width, int height, double resolution)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    {
        QSvgGenerator generator;
        generator.setOutputDevice(&file);
        generator.setSize(QSize(width, height));
        generator.setViewBox(QRect(0, 0, width, height));
        generator.setResolution(static_cast<int>(std::lround(resolution)));
        generator.setTitle(plot->windowTitle().isEmpty() ? QStringLiteral("Perigee figure") : plot->windowTitle());
        generator.setDescription(QStringLiteral("Perigee figure"));
        QCPPainter painter;
        if (!painter.begin(&generator)) {
            file.cancelWriting();
            return QStringLiteral("cannot write %1: the SVG painter did not start").arg(path);
        }
        plot->toPainter(&painter, width, height);
        painter.end();
    }
    if (!file.commit())
        return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    return {};
}

} // namespace

QString exportFigure(QCustomPlot* plot, const QString& path, FigureFormat format, const FigureExportOptions& options)
{
    if (!plot)
        return QStringLiteral("no plot to export");
    if (path.isEmpty())
        return QStringLiteral("no file name given for the figure");
    if (options.width < 0 || options.width > maxFigureSize || options.height < 0 || options.height > maxFigureSize)
        return QStringLiteral("figure size %1 x %2 is outside 1..%3 px (0 = the plot's size)")
            .arg(options.width).arg(options.height).arg(maxFigureSize);
    if (!std::isfinite(options.resolution) || options.resolution < minFigureResolution || options.resolution > maxFigureResolution)
        return QStringLiteral("figure resolution %1 dpi is outside %2..%3 dpi")
            .arg(options.resolution).arg(minFigureResolution).arg(maxFigureResolution);

    const int width = options.width > 0 ? options.width : std::max(plot->width(), 1);
    const int height = options.height > 0 ? options.height : std::max(plot->height(), 1);
    const double scale = options.resolution / 96.0;
    if (format == FigureFormat::Png && (width * scale > maxFigureSize || height * scale > maxFigureSize))
        return QStringLiteral("figure of %1 x %2 px at %3 dpi would exceed %4 px")
            .arg(width).arg(height).arg(options.resolution).arg(maxFigureSize);

    if (format == FigureFormat::Svg)
        return writeSvg(plot, path, width, height, options.resolution);

    // PNG and PDF: QCustomPlot writes by file name, so render into a private temporary
    // directory and commit the bytes through QSaveFile; the target is never half-written.
    QTemporaryDir dir;
    if (!dir.isValid())
        return QStringLiteral("cannot create a temporary directory: %1").arg(dir.errorString());
    const QString temp = dir.filePath(QStringLiteral("figure.") + toString(format));
    bool rendered = false;
    if (format == FigureFormat::Png)
        rendered = plot->savePng(temp, width, height, scale, -1, static_cast<int>(std::lround(options.resolution)));
    else
        rendered = plot->savePdf(temp, width, height, QCP::epNoCosmetic, QStringLiteral("Perigee"),
                                 plot->windowTitle());
    if (!rendered)
        return QStringLiteral("cannot render the figure as %1").arg(toString(format).toUpper());
    QFile rendering(temp);
    if (!rendering.open(QIODevice::ReadOnly))
        return QStringLiteral("cannot read the rendered figure: %1").arg(rendering.errorString());
    return commitBytes(path, rendering.readAll());
}

QString exportFigure(QCustomPlot* plot, const QString& path, FigureFormat format, int width, int height, double resolution)
{
    FigureExportOptions options;
    options.width = width;
    options.height = height;
    options.resolution = resolution;
    return exportFigure(plot, path, format, options);
}

} // namespace perigee::widgets
