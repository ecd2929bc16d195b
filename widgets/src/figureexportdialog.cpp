#include "perigee/widgets/figureexportdialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QSpinBox>

namespace perigee::widgets {

namespace {
QSpinBox* spin(int lo, int hi, int value, const QString& suffix)
{
    auto* box = new QSpinBox;
    box->setRange(lo, hi);
    box->setValue(value);
    box->setSuffix(suffix);
    return box;
}
} // namespace

FigureExportDialog::FigureExportDialog(const QStringList& figures, int viewed, QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Export figure"));
    auto* form = new QFormLayout(this);
    m_figure = new QComboBox;
    m_figure->addItems(figures);
    if (viewed >= 0 && viewed < figures.size())
        m_figure->setCurrentIndex(viewed);
    m_format = new QComboBox;
    m_format->addItems({QStringLiteral("PNG"), QStringLiteral("PDF"), QStringLiteral("SVG")});
    m_width = spin(100, maxFigureSize, 1200, tr(" px"));
    m_height = spin(100, maxFigureSize, 800, tr(" px"));
    m_resolution = spin(static_cast<int>(minFigureResolution), static_cast<int>(maxFigureResolution), 150, tr(" dpi"));
    form->addRow(tr("&Figure"), m_figure);
    form->addRow(tr("F&ormat"), m_format);
    form->addRow(tr("&Width"), m_width);
    form->addRow(tr("&Height"), m_height);
    form->addRow(tr("&Resolution"), m_resolution);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

QString FigureExportDialog::figure() const { return m_figure->currentText(); }

FigureFormat FigureExportDialog::format() const
{
    return figureFormatFromString(m_format->currentText()).value_or(FigureFormat::Png);
}

FigureExportOptions FigureExportDialog::options() const
{
    FigureExportOptions options;
    options.width = m_width->value();
    options.height = m_height->value();
    options.resolution = m_resolution->value();
    return options;
}

QString FigureExportDialog::suggestedFileName() const { return figure() + QLatin1Char('.') + toString(format()); }

QString FigureExportDialog::fileFilter() const
{
    return m_format->currentText() + QStringLiteral(" (*.") + toString(format()) + QLatin1Char(')');
}

QString withFigureSuffix(const QString& path, FigureFormat format)
{
    return QFileInfo(path).suffix().isEmpty() ? path + QLatin1Char('.') + toString(format) : path;
}

QString figureDataPath(const QString& figurePath)
{
    const QFileInfo info(figurePath);
    return info.dir().filePath(info.completeBaseName() + QStringLiteral(".csv"));
}

} // namespace perigee::widgets
