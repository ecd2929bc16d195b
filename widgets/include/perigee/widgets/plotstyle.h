#pragma once

#include "perigee/base/units.h"

#include <QColor>
#include <QFont>
#include <QPen>
#include <QString>

class QCustomPlot;
class QCPAxis;
class QCPTextElement;

// Common look of the workbench plots: fonts, a qualitative palette that tells N-curves apart,
// and axis labels that always carry their unit (perigee::unitName).
namespace perigee::widgets::plotstyle {

// Tableau 10, a qualitative palette designed so neighbouring entries stay distinct.
QColor seriesColor(int index);
// Colour and pen of the curve of an N-burn family: colours cycle every 10 N, and each further
// cycle changes the dash pattern so N = 1 and N = 11 still differ.
QColor burnsColor(int burns);
QPen burnsPen(int burns, double width = 2.0);

QFont baseFont();     // tick labels, legend
QFont labelFont();    // axis labels
QFont titleFont();    // plot titles
QFont annotationFont(); // text inside plots

// "name (unit)" with the unit of `quantity` in `system`, e.g. "ΔV* (ft/s)".
QString axisLabel(const QString& name, UnitSystem system, Quantity quantity);
// Display value of an SI quantity, formatted with `decimals` decimals and thin-space grouping
// avoided (plain digits), e.g. number(10953.2, 0) = "10953".
QString number(double value, int decimals);
// "value unit" of an SI quantity in the display system.
QString quantity(double si, UnitSystem system, Quantity quantity, int decimals);

// Moves the legend out of the axis rect, to its right (Qt::RightEdge) or below it
// (Qt::BottomEdge), so that it never covers data. Idempotent.
void placeLegendOutside(QCustomPlot* plot, Qt::Edge edge);

// Fonts, antialiasing, grid and background shared by every plot.
void applyBaseStyle(QCustomPlot* plot);
// Adds (or updates) a title row at the top of the plot layout.
QCPTextElement* setTitle(QCustomPlot* plot, const QString& title);
// The title in lines no wider than `width` px (title font): broken after ", " and "; " and
// before " (", a piece too wide alone elided.
QString wrapTitle(const QString& title, double width);
// setTitle with a title that wraps itself (wrapTitle) to the width the plot is laid out at,
// on screen or in an export at another size.
void setWrappedTitle(QCustomPlot* plot, const QString& title);

} // namespace perigee::widgets::plotstyle
