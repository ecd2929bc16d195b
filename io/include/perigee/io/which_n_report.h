#pragma once

#include "perigee/base/outcome.h"
#include "perigee/base/units.h"

#include <QAbstractTableModel>
#include <QByteArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

// The workbench's "which N" table: for one problem and target, one row per N comparing
// Singleton's time-open schedule with the finite-burn design, and (in Required-T_s mode)
// Singleton's loss at the required T_s and the best N. One description of its columns
// (which_n_report.cpp) renders the item model, the CSV and the JSON. Rows are SI; each
// rendering converts to the chosen UnitSystem.
namespace perigee::io {

// What makes a row's time or apogee not physical, or beyond what the design allows.
enum WhichNFlag : unsigned {
    SingletonApogeeBeyondSphere = 1u << 0, // a coast's apogee past the body's sphere of influence
    SingletonApogeeOverCap = 1u << 1,      // ... past the design's apogee cap
    DesignApogeeBeyondSphere = 1u << 2,
    DesignApogeeOverCap = 1u << 3,
};

struct WhichNRow {
    int burns = 0;
    // Singleton's time-open schedule for N (solveForTarget, lambda = 0); none where it does not
    // exist. The loss is Robbins' (3.1-2), T_s the coasts' periods (3.2-7), the apogee the
    // highest of the coasts' (2a - R, as an altitude above the body's radius).
    std::optional<double> singletonLoss;          // m/s
    std::optional<double> singletonTransferTime;  // s
    std::optional<double> singletonApogeeAltitude; // m
    std::optional<bool> singletonShortBurnOk;     // every burn under Tb_max (3.1-11)
    // Required-T_s mode: Singleton's loss for N at the required T_s (bestForTransferTime's
    // candidate), none where N cannot meet it with every burn short; whether N is the best.
    std::optional<double> timedLoss;              // m/s
    bool best = false;
    // The finite-burn design of N (designDeparture, time-open); designStatus none: not
    // designed yet. Longest burn and highest apogee are over its burns (the apogee after
    // burns 1..N-1, where the vehicle coasts).
    std::optional<Status> designStatus;
    QString designError;                          // a broken precondition, as perigee::Error said it
    std::optional<double> designLoss;             // m/s
    std::optional<double> designTotalTime;        // s
    std::optional<double> longestBurn;            // s
    std::optional<double> designApogeeAltitude;   // m
    QStringList binding;                          // the design's active constraints (core's names)
    unsigned flags = 0;                           // WhichNFlag
};

struct WhichNTable {
    std::vector<WhichNRow> rows;                  // by N
    std::optional<double> requiredTransferTime;   // s: Required-T_s mode
    // The N the workbench recommends for the required T_s and its loss (core's
    // bestForTransferTime, as perigee-cli best answers); none outside that mode or without one.
    std::optional<int> bestBurns;
    double bestLoss = 0.0;                        // m/s
    std::optional<double> sphereAltitude;         // m above the body's radius; none: unknown
    std::optional<double> apogeeCap;              // m altitude, the design's cap; none: no cap
};

// CSV: a '#' comment line (required_transfer_time_h and best when in that mode), a header of
// the columns' names with their units, one row per N.
QByteArray whichNCsvText(const WhichNTable& table, UnitSystem units);
// Keys: units, unit_system, required_transfer_time_h (null: not that mode), best{n,
// gravity_loss} (null without one), rows[] (the CSV's columns as keys, without units).
QJsonObject whichNJson(const WhichNTable& table, UnitSystem units);
// best{n, gravity_loss} of the Required-T_s mode; null without a best N.
QJsonValue whichNBestJson(const WhichNTable& table, UnitSystem units);
// What makes the row stand out ("Singleton's coast apogee is beyond the sphere of influence
// (924 616 km): its T_s is not a two-body time"); empty for an ordinary row.
QString whichNNote(const WhichNTable& table, const WhichNRow& row, UnitSystem units);

// The table for item views: the CSV's columns, headers with units and a tooltip each; display
// text with the columns' decimals, SortRole the value to sort by (numbers as numbers, an empty
// cell last), BurnsRole the row's N, FlaggedRole whether the row's time or apogee is out of bounds.
class WhichNTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Role {
        SortRole = Qt::UserRole,
        BurnsRole,
        FlaggedRole,
        KeyRole, // headerData: the column's CSV name
    };

    explicit WhichNTableModel(QObject* parent = nullptr);
    void setTable(const WhichNTable& table, UnitSystem units);
    const WhichNTable& table() const { return m_table; }
    UnitSystem units() const { return m_units; }

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    WhichNTable m_table;
    UnitSystem m_units = UnitSystem::SI;
};

} // namespace perigee::io
