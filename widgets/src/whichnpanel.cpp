#include "perigee/widgets/whichnpanel.h"

#include <QColor>
#include <QFont>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

namespace perigee::widgets {

namespace {

// Sorts on the model's SortRole and turns its Qt-Core roles into colour and weight: flagged
// rows red, the workbench's N bold.
class WhichNStyle : public QSortFilterProxyModel {
public:
    explicit WhichNStyle(const WhichNPanel* panel) : QSortFilterProxyModel(const_cast<WhichNPanel*>(panel)), m_panel(panel)
    {
        setSortRole(io::WhichNTableModel::SortRole);
    }
    QVariant data(const QModelIndex& index, int role) const override
    {
        if (role == Qt::ForegroundRole && QSortFilterProxyModel::data(index, io::WhichNTableModel::FlaggedRole).toBool())
            return QColor(0xb0, 0x00, 0x20);
        if (role == Qt::FontRole &&
            QSortFilterProxyModel::data(index, io::WhichNTableModel::BurnsRole).toInt() == m_panel->currentBurns()) {
            QFont bold;
            bold.setBold(true);
            return bold;
        }
        return QSortFilterProxyModel::data(index, role);
    }

private:
    const WhichNPanel* m_panel;
};

} // namespace

WhichNPanel::WhichNPanel(QWidget* parent)
    : QWidget(parent), m_model(new io::WhichNTableModel(this)), m_sort(new WhichNStyle(this)), m_view(new QTableView),
      m_caption(new QLabel), m_notes(new QLabel), m_export(new QPushButton(tr("Export CSV\u2026")))
{
    setObjectName(QStringLiteral("whichNPanel"));
    m_sort->setSourceModel(m_model);
    m_view->setObjectName(QStringLiteral("whichNTable"));
    m_view->setModel(m_sort);
    m_view->setSortingEnabled(true);
    m_view->sortByColumn(0, Qt::AscendingOrder);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->verticalHeader()->setVisible(false);

    m_view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_view->horizontalHeader()->setStretchLastSection(true);
    m_view->setMinimumSize(240, 80);
    m_caption->setObjectName(QStringLiteral("whichNCaption"));
    m_caption->setWordWrap(true);
    m_caption->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_export->setObjectName(QStringLiteral("whichNExport"));
    m_export->setToolTip(tr("Write the table as CSV, the columns and units of --export-figures' which-n.csv"));

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* top = new QHBoxLayout;
    top->addWidget(m_caption, 1);
    top->addWidget(m_export, 0, Qt::AlignTop);
    layout->addLayout(top);
    layout->addWidget(m_view, 1);
    m_notes->setObjectName(QStringLiteral("whichNNotes"));
    m_notes->setWordWrap(true);
    m_notes->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_notes->setStyleSheet(QStringLiteral("QLabel { color: #b00020; }"));
    layout->addWidget(m_notes);

    connect(m_export, &QPushButton::clicked, this, &WhichNPanel::exportRequested);
    connect(m_view, &QTableView::clicked, this, [this](const QModelIndex& index) {
        const int n = m_sort->data(index, io::WhichNTableModel::BurnsRole).toInt();
        if (n > 0)
            emit burnsChosen(n);
    });
}

void WhichNPanel::setTable(const io::WhichNTable& table, UnitSystem units, int currentBurns, const QString& caption)
{
    m_currentBurns = currentBurns;
    m_caption->setText(caption);
    m_model->setTable(table, units);
    // The notes in full below the table (the note column, the CSV's last, stays in the model
    // and in every cell's tooltip): a sentence does not fit a table cell.
    QStringList notes;
    for (const io::WhichNRow& row : table.rows)
        if (const QString note = io::whichNNote(table, row, units); !note.isEmpty())
            notes << tr("N = %1: %2.").arg(row.burns).arg(note);
    m_notes->setText(notes.join(QLatin1Char(' ')));
    m_notes->setVisible(!notes.isEmpty());
    const int noteColumn = m_model->columnCount() - 1;
    for (int c = 0; c < m_model->columnCount(); ++c)
        m_view->setColumnHidden(c, c == noteColumn);
    selectCurrent();
}

void WhichNPanel::selectCurrent()
{
    for (int row = 0; row < m_sort->rowCount(); ++row) {
        const QModelIndex index = m_sort->index(row, 0);
        if (m_sort->data(index, io::WhichNTableModel::BurnsRole).toInt() == m_currentBurns) {
            m_view->selectionModel()->select(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
            return;
        }
    }
    m_view->clearSelection();
}

} // namespace perigee::widgets
