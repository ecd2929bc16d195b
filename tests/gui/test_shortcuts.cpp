// No window shortcut collides with a text field's editing keys: with each kind of field of the
// window focused (a parameter's spin box, an integer spin box, a combo box, the spin boxes of
// the tabs), every shortcut of every action is offered to the field first as Qt does it (a
// ShortcutOverride event), and the field must leave it to the window, except copy, cut, paste
// and select-all, which are the field's. Ctrl+U is then pressed for real: the units switch,
// and the field shows the value in use in the new unit.
#include "gui_harness.h"

#include "perigee/widgets/parameterpanel.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QSpinBox>

using namespace perigee;
using namespace perigee::widgets;

namespace {
bool isEditingKey(const QKeySequence& s)
{
    for (QKeySequence::StandardKey k : {QKeySequence::Copy, QKeySequence::Cut, QKeySequence::Paste, QKeySequence::SelectAll})
        if (QKeySequence::keyBindings(k).contains(s))
            return true;
    return false;
}

// Whether the focused widget claims the key (Qt then gives it to the widget, not the shortcut).
bool fieldClaims(QWidget* field, const QKeyCombination& key)
{
    QKeyEvent event(QEvent::ShortcutOverride, key.key(), key.keyboardModifiers());
    event.ignore();
    QCoreApplication::sendEvent(field, &event);
    return event.isAccepted();
}
} // namespace

class TestShortcuts : public QObject {
    Q_OBJECT
private slots:
    void noShortcutCollidesWithAField()
    {
        auto w = guitest::makeWindow();
        ParameterPanel* panel = w->parameterPanel();
        QList<QWidget*> fields{panel->thrustToWeight()->spinBox(), panel->vinf()->spinBox(), panel->tradeoffMinBurns(),
                               panel->bodyCombo()};
        // Every other text field of the window (the tabs' spin boxes and line edits).
        for (QAbstractSpinBox* spin : w->findChildren<QAbstractSpinBox*>())
            if (!fields.contains(spin) && spin->isEnabled() && !spin->isReadOnly())
                fields << spin;
        QList<QKeySequence> shortcuts;
        for (const QAction* action : w->findChildren<QAction*>())
            if (action->isEnabled())
                for (const QKeySequence& s : action->shortcuts())
                    if (!s.isEmpty() && !shortcuts.contains(s))
                        shortcuts << s;
        QVERIFY(shortcuts.size() >= 10);
        QVERIFY(shortcuts.contains(QKeySequence(Qt::CTRL | Qt::Key_U)));
        QVERIFY(fields.size() >= 6);
        QStringList collisions;
        for (QWidget* field : fields) {
            field->setFocus();
            for (const QKeySequence& s : shortcuts) {
                const bool claimed = fieldClaims(field, s[0]);
                if (claimed != isEditingKey(s) && !(qobject_cast<QComboBox*>(field) && isEditingKey(s)))
                    collisions << QStringLiteral("%1 in %2 (%3)").arg(s.toString(), field->metaObject()->className(),
                                                                      field->objectName());
            }
        }
        QVERIFY2(collisions.isEmpty(), qPrintable(collisions.join(QStringLiteral(", "))));
    }

    void ctrlUInAFieldSwitchesUnits()
    {
        auto w = guitest::makeWindow();
        QDoubleSpinBox* spin = w->parameterPanel()->vinf()->spinBox();
        spin->setFocus();
        QCOMPARE(w->model()->settings().units, UnitSystem::Thesis);
        const double vinf = w->model()->settings().vinf;
        QTest::keyClick(spin, Qt::Key_U, Qt::ControlModifier);
        QCOMPARE(w->model()->settings().units, UnitSystem::SI);
        QCOMPARE(w->model()->settings().vinf, vinf);
        // 5000 ft/s = 1524 m/s exactly: the field shows the value in use, in m/s.
        QCOMPARE(spin->value(), 1524.0);
        QVERIFY(spin->text().contains(QStringLiteral("1524")));
        QTest::keyClick(spin, Qt::Key_U, Qt::ControlModifier);
        QCOMPARE(w->model()->settings().units, UnitSystem::Thesis);
        QCOMPARE(spin->value(), 5000.0);
    }
};

QTEST_MAIN(TestShortcuts)
#include "test_shortcuts.moc"
