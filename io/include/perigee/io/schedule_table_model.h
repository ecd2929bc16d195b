#pragma once

#include "perigee/base/units.h"
#include "perigee/singleton/model.h"

#include <QAbstractTableModel>

#include <optional>

namespace perigee::io {

// The schedule's burn table for item views: one row per burn (with the coast after it) and a
// totals row, the columns of `perigee-cli schedule`'s table and CSV (the same column list
// renders all of them), in the chosen UnitSystem. Display text has the table's decimals;
// ExactRole has the CSV's 12 significant digits (what scheduleTsvText copies). Headers carry
// the unit, and a tooltip saying what the column is. Qt Core only: views style the rows from
// TotalsRole and OverLimitRole.
class ScheduleTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Role {
        ExactRole = Qt::UserRole, // QString: the cell at full precision (empty where the cell is)
        TotalsRole,               // bool: the row is the totals row
        OverLimitRole,            // bool: the cell is a burn time over Tb_max (3.1-11)
        KeyRole,                  // QString: the column's CSV name (headerData)
    };

    explicit ScheduleTableModel(QObject* parent = nullptr);

    // Shows `schedule` (none: no rows) in `units`.
    void setSchedule(const std::optional<Schedule>& schedule, UnitSystem units);
    bool hasSchedule() const { return m_schedule.has_value(); }
    UnitSystem units() const { return m_units; }

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::optional<Schedule> m_schedule;
    UnitSystem m_units = UnitSystem::SI;
};

} // namespace perigee::io
