#pragma once
// Internal to perigee::io: the one description of the "which N" table's columns, shared by its
// CSV and JSON (which_n_report.cpp) and its item model (which_n_table_model.cpp).

#include "perigee/io/which_n_report.h"

#include "columns.h"

#include <QJsonValue>

#include <functional>
#include <vector>

namespace perigee::io::whichn {

// A row seen with its table (the note needs the table's sphere and cap).
struct Row {
    const WhichNTable* table;
    const WhichNRow* row;
};

// A numeric or flag column (columns::Column), or a text one where `text` is set (its key,
// header and tip from `column`). timedOnly: only in Required-T_s mode.
struct WhichNColumn {
    columns::Column<Row> column;
    std::function<QString(const Row&, UnitSystem)> text;
    bool timedOnly = false;
};

// The columns in order; `timed`: with the Required-T_s mode's.
const std::vector<WhichNColumn>& columnsFor(bool timed);
QString cell(const WhichNColumn& c, const Row& row, UnitSystem units);     // the table's text
QString csvCell(const WhichNColumn& c, const Row& row, UnitSystem units);  // 12 significant digits
QJsonValue jsonValue(const WhichNColumn& c, const Row& row, UnitSystem units);

} // namespace perigee::io::whichn
