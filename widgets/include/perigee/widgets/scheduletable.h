#pragma once

#include "perigee/io/schedule_table_model.h"

#include <QTableView>

namespace perigee::widgets {

// The workbench's schedule table: a read-only view of io::ScheduleTableModel (the columns of
// the CLI's schedule table and CSV), the totals row bold and burn times over Tb_max red.
class ScheduleTable : public QTableView {
    Q_OBJECT
public:
    explicit ScheduleTable(QWidget* parent = nullptr);
    io::ScheduleTableModel* scheduleModel() const { return m_model; }

private:
    io::ScheduleTableModel* m_model = nullptr;
};

} // namespace perigee::widgets
