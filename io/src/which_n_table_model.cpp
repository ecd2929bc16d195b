#include "perigee/io/which_n_report.h"

#include "which_n_columns.h"

#include <limits>

namespace perigee::io {

namespace {

const std::vector<whichn::WhichNColumn>& columnsOf(const WhichNTable& table) { return whichn::columnsFor(table.requiredTransferTime.has_value()); }

} // namespace

WhichNTableModel::WhichNTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void WhichNTableModel::setTable(const WhichNTable& table, UnitSystem units)
{
    beginResetModel();
    m_table = table;
    m_units = units;
    endResetModel();
    emit headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
}

int WhichNTableModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : static_cast<int>(m_table.rows.size()); }

int WhichNTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : static_cast<int>(columnsOf(m_table).size()); }

QVariant WhichNTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= columnCount())
        return {};
    const WhichNRow& r = m_table.rows[static_cast<std::size_t>(index.row())];
    const auto& c = columnsOf(m_table)[static_cast<std::size_t>(index.column())];
    const whichn::Row row{&m_table, &r};
    switch (role) {
    case Qt::DisplayRole: return whichn::cell(c, row, m_units);
    case Qt::ToolTipRole: return c.text ? whichn::cell(c, row, m_units) : whichNNote(m_table, r, m_units);
    case Qt::TextAlignmentRole:
        return QVariant::fromValue(Qt::Alignment((c.text ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter));
    case SortRole: {
        // Numbers sort as numbers; an empty cell after every number (a text column: its text).
        if (c.text)
            return whichn::cell(c, row, m_units);
        const std::optional<double> value = columns::shown(m_units, c.column, row);
        return value ? QVariant(*value) : QVariant(std::numeric_limits<double>::infinity());
    }
    case BurnsRole: return r.burns;
    case FlaggedRole: return r.flags != 0;
    default: return {};
    }
}

QVariant WhichNTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || section < 0 || section >= columnCount())
        return QAbstractTableModel::headerData(section, orientation, role);
    const auto& c = columnsOf(m_table)[static_cast<std::size_t>(section)];
    switch (role) {
    case Qt::DisplayRole: // the unit on a second line, so that a column is as wide as its numbers
        return columns::tableHeader(m_units, c.column).replace(QStringLiteral(" ("), QStringLiteral("\n("));
    case Qt::ToolTipRole: return c.column.tip;
    case KeyRole: return columns::csvName(m_units, c.column);
    default: return {};
    }
}

} // namespace perigee::io
