#include "perigee/widgets/scheduletable.h"

#include <QColor>
#include <QFont>
#include <QHeaderView>
#include <QIdentityProxyModel>

namespace perigee::widgets {

namespace {

// Turns the model's Qt-Core roles into the view's colour and weight.
class ScheduleStyle : public QIdentityProxyModel {
public:
    using QIdentityProxyModel::QIdentityProxyModel;
    QVariant data(const QModelIndex& index, int role) const override
    {
        if (role == Qt::ForegroundRole && QIdentityProxyModel::data(index, io::ScheduleTableModel::OverLimitRole).toBool())
            return QColor(0xb0, 0x00, 0x20);
        if (role == Qt::FontRole && QIdentityProxyModel::data(index, io::ScheduleTableModel::TotalsRole).toBool()) {
            QFont bold;
            bold.setBold(true);
            return bold;
        }
        return QIdentityProxyModel::data(index, role);
    }
};

} // namespace

ScheduleTable::ScheduleTable(QWidget* parent) : QTableView(parent), m_model(new io::ScheduleTableModel(this))
{
    auto* style = new ScheduleStyle(this);
    style->setSourceModel(m_model);
    setModel(style);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    verticalHeader()->setVisible(false);
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
}

} // namespace perigee::widgets
