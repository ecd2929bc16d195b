#include "perigee/io/schedule_table_model.h"

#include "schedule_columns.h"

namespace perigee::io {

namespace {

const columns::Columns<schedule::BurnRow>& tableColumns() { return schedule::burnTableColumns(); }

} // namespace

ScheduleTableModel::ScheduleTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ScheduleTableModel::setSchedule(const std::optional<Schedule>& schedule, UnitSystem units)
{
    beginResetModel();
    m_schedule = schedule;
    m_units = units;
    endResetModel();
    emit headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
}

int ScheduleTableModel::rowCount(const QModelIndex& parent) const
{
    if (parent.isValid() || !m_schedule)
        return 0;
    return m_schedule->burnCount() + 1;
}

int ScheduleTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(tableColumns().size());
}

QVariant ScheduleTableModel::data(const QModelIndex& index, int role) const
{
    if (!m_schedule || !index.isValid() || index.row() >= rowCount() || index.column() >= columnCount())
        return {};
    const auto& c = tableColumns()[static_cast<std::size_t>(index.column())];
    const bool totals = index.row() == m_schedule->burnCount();
    if (role == Qt::TextAlignmentRole)
        return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
    if (role == TotalsRole)
        return totals;
    if (role != Qt::DisplayRole && role != ExactRole && role != OverLimitRole)
        return {}; // the view asks for every role of every cell: answer the others without the rows
    const auto rows = schedule::burnRows(*m_schedule);
    if (role == OverLimitRole)
        return !totals && c.key == QLatin1String("burn_time_s") && !rows[static_cast<std::size_t>(index.row())].burn->shortBurnOk;
    if (!totals) {
        const auto& row = rows[static_cast<std::size_t>(index.row())];
        return role == ExactRole ? columns::csvCell(m_units, c, row) : columns::tableCell(m_units, c, row);
    }
    // Totals: the impulse Delta-V_I, the burn time, the gravity loss Delta-V* and the coast
    // periods T_s (3.2-7), each the sum of its column.
    if (index.column() == 0)
        return tr("Total");
    if (!c.summed)
        return QString();
    double sum = 0.0;
    for (const auto& row : rows)
        sum += columns::shown(m_units, c, row).value_or(0.0);
    return role == ExactRole ? format::cnum(sum) : format::fixed(sum, c.decimals);
}

QVariant ScheduleTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || section < 0 || section >= columnCount())
        return QAbstractTableModel::headerData(section, orientation, role);
    const auto& c = tableColumns()[static_cast<std::size_t>(section)];
    switch (role) {
    case Qt::DisplayRole: return columns::tableHeader(m_units, c);
    case Qt::ToolTipRole: return c.tip;
    case KeyRole: return columns::csvName(m_units, c);
    default: return {};
    }
}

} // namespace perigee::io
