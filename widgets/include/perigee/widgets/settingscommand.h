#pragma once

#include "perigee/model/workbenchmodel.h"

#include <QUndoCommand>

namespace perigee::widgets {

// One undoable change of the workbench settings. Consecutive edits of the same field (a
// dragged slider, typed digits) merge into one step through id()/mergeWith().
class SettingsCommand : public QUndoCommand {
public:
    // field: a ParameterPanel::Field, or -1 for a change that never merges.
    SettingsCommand(model::WorkbenchModel* model, const io::WorkbenchSettings& before, const io::WorkbenchSettings& after,
                    int field, const QString& text);

    void undo() override;
    void redo() override;
    int id() const override { return m_field; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    model::WorkbenchModel* m_model;
    io::WorkbenchSettings m_before;
    io::WorkbenchSettings m_after;
    int m_field;
};

} // namespace perigee::widgets
