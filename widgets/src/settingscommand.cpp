#include "perigee/widgets/settingscommand.h"

namespace perigee::widgets {

SettingsCommand::SettingsCommand(model::WorkbenchModel* model, const io::WorkbenchSettings& before, const io::WorkbenchSettings& after,
                                 int field, const QString& text)
    : QUndoCommand(text), m_model(model), m_before(before), m_after(after), m_field(field)
{
}

void SettingsCommand::undo() { m_model->setSettings(m_before); }
void SettingsCommand::redo() { m_model->setSettings(m_after); }

bool SettingsCommand::mergeWith(const QUndoCommand* other)
{
    if (other->id() != id() || m_field < 0)
        return false;
    m_after = static_cast<const SettingsCommand*>(other)->m_after;
    setObsolete(m_after == m_before);
    return true;
}

} // namespace perigee::widgets
