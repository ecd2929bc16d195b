#pragma once

#include "perigee/io/which_n_report.h"

#include <QWidget>

class QLabel;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;

namespace perigee::widgets {

// The "Which N" tab: io::WhichNTableModel in a sortable view (click a header), the workbench's
// N in bold, rows whose time or apogee is out of bounds in red with their notes below it,
// a caption saying what the columns compare and, in Required-T_s mode, the best N. A click on
// a row asks for that N (burnsChosen); the window makes it the workbench's N.
class WhichNPanel : public QWidget {
    Q_OBJECT
public:
    explicit WhichNPanel(QWidget* parent = nullptr);

    // The table, in `units`, with `currentBurns` (the workbench's N) marked; `caption` says
    // what it is for (the case, the N range, the best N).
    void setTable(const io::WhichNTable& table, UnitSystem units, int currentBurns, const QString& caption);
    int currentBurns() const { return m_currentBurns; }

    io::WhichNTableModel* tableModel() const { return m_model; }
    QSortFilterProxyModel* sortModel() const { return m_sort; }
    QTableView* view() const { return m_view; }
    QPushButton* exportButton() const { return m_export; }
    QLabel* caption() const { return m_caption; }
    QLabel* notes() const { return m_notes; }   // the flagged rows' notes

signals:
    void burnsChosen(int burns);
    void exportRequested();

private:
    void selectCurrent();

    io::WhichNTableModel* m_model;
    QSortFilterProxyModel* m_sort;
    QTableView* m_view;
    QLabel* m_caption;
    QLabel* m_notes;
    QPushButton* m_export;
    int m_currentBurns = 0;
};

} // namespace perigee::widgets
