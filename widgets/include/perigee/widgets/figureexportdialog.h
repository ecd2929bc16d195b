#pragma once

#include "perigee/widgets/figureexport.h"

#include <QDialog>
#include <QStringList>

class QComboBox;
class QSpinBox;

namespace perigee::widgets {

// File > Export figure: which figure, its format, its size and resolution. The save-file
// dialog that follows proposes suggestedFileName() under fileFilter().
class FigureExportDialog : public QDialog {
    Q_OBJECT
public:
    // `figures`: the file-name stems of the exportable figures; `viewed`: the one preselected
    // (the current tab's), -1 for the first.
    FigureExportDialog(const QStringList& figures, int viewed, QWidget* parent = nullptr);

    QString figure() const;   // the stem chosen, e.g. "tradeoff"
    FigureFormat format() const;
    FigureExportOptions options() const;
    QString suggestedFileName() const;  // "tradeoff.png"
    QString fileFilter() const;         // "PNG (*.png)"

    QComboBox* figureBox() const { return m_figure; }
    QComboBox* formatBox() const { return m_format; }
    QSpinBox* widthBox() const { return m_width; }
    QSpinBox* heightBox() const { return m_height; }
    QSpinBox* resolutionBox() const { return m_resolution; }

private:
    QComboBox* m_figure = nullptr;
    QComboBox* m_format = nullptr;
    QSpinBox* m_width = nullptr;
    QSpinBox* m_height = nullptr;
    QSpinBox* m_resolution = nullptr;
};

// `path` with the format's suffix when it has none: "fig" -> "fig.png".
QString withFigureSuffix(const QString& path, FigureFormat format);
// The data file written beside an exported figure: ".../tradeoff.png" -> ".../tradeoff.csv".
QString figureDataPath(const QString& figurePath);

} // namespace perigee::widgets
