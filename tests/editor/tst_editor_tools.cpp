// SPDX-License-Identifier: GPL-3.0-or-later
// The board's tools describe themselves: the toolbar actions, their keys
// and tooltips and the palette are all built from what each tool says, and
// every kind of action the engine knows has a tool.
#include "editordriver.h"

#include "ui/editor/plan/palette.h"
#include "ui/editor/tools/clickelementtool.h"
#include "ui/editor/tools/dragelementtool.h"
#include "ui/editor/tools/roleelementkind.h"
#include "ui/editor/tools/selecttool.h"

#include <QListWidget>
#include <QSet>
#include <QStandardPaths>

using namespace sc;
using namespace sc::test;

namespace {

/// A tool no table of the editor has heard of.
class StampTool : public AbstractTool
{
public:
    explicit StampTool(BoardController *board)
        : AbstractTool({QStringLiteral("stampTool"), QStringLiteral("Stamp"),
                        QKeySequence(QStringLiteral("Ctrl+J")), QStringLiteral("\u2605"),
                        QStringLiteral("Stamp a mark on the board"), true},
                       board)
    {
    }
};

QStringList latin1(std::initializer_list<const char *> texts)
{
    QStringList list;
    for (const char *text : texts)
        list << QString::fromLatin1(text);
    return list;
}

QStringList objectNames(const std::vector<AbstractTool *> &tools, bool paletteOnly)
{
    QStringList names;
    for (const AbstractTool *tool : tools)
        if (!paletteOnly || tool->inPalette())
            names << tool->objectName();
    return names;
}

} // namespace

class TestEditorTools : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init();
    void cleanup();
    void everyToolDescribesItself();
    void toolsKeepTheirNamesAndKeys();
    void actionsShowTheToolsOwnFields();
    void paletteListsThePaletteToolsInOrder();
    void anAddedToolBringsItsOwnTexts();
    void everyEngineActionKindHasATool();
    void roleElementToolsClickOrDragByTheirTarget();
    void escLeavesEveryTool();

private:
    ToolManager *tools() const { return mWindow->tools(); }
    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

void TestEditorTools::init()
{
    mDir = std::make_unique<QTemporaryDir>();
    mWindow = std::make_unique<MainWindow>(nullptr, mDir->filePath(QStringLiteral("recovery")));
    mWindow->resize(1400, 900);
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
}

void TestEditorTools::cleanup()
{
    mWindow.reset();
    mDir.reset();
}

void TestEditorTools::everyToolDescribesItself()
{
    QSet<QString> names;
    QSet<QKeySequence> keys;
    QVERIFY(!tools()->tools().empty());
    for (const AbstractTool *tool : tools()->tools()) {
        const QString id = tool->objectName();
        QVERIFY2(!id.isEmpty(), qPrintable(tool->name()));
        QVERIFY2(!tool->name().isEmpty(), qPrintable(id));
        QVERIFY2(!tool->help().isEmpty(), qPrintable(id));
        QVERIFY2(!tool->iconText().isEmpty(), qPrintable(id));
        QVERIFY2(!tool->icon().isNull(), qPrintable(id));
        QVERIFY2(!tool->shortcut().isEmpty(), qPrintable(id));
        QVERIFY2(!names.contains(id), qPrintable(id + QStringLiteral(" twice")));
        QVERIFY2(!keys.contains(tool->shortcut()),
                 qPrintable(id + QStringLiteral(" shares key ") + tool->shortcut().toString()));
        names.insert(id);
        keys.insert(tool->shortcut());
    }
}

// The README's key table and the tests find tools by these names.
void TestEditorTools::toolsKeepTheirNamesAndKeys()
{
    const QStringList expected = latin1(
        {"selectTool:V", "ballCarrierTool:C", "playerTool:P", "opponentZoneTool:O",
         "teammateZoneTool:T", "passTool:S", "dribbleTool:D", "moveTool:M", "goalshotTool:G",
         "passLineFreeTool:L", "freeTool:F", "gameStateTool:K", "paintTool:R", "deleteTool:X"});
    QStringList actual;
    for (const AbstractTool *tool : tools()->tools())
        actual << tool->objectName() + QLatin1Char(':') + tool->shortcut().toString();
    QCOMPARE(actual, expected);
    QCOMPARE(tools()->tool(QStringLiteral("passTool"))->toolTip(),
             QStringLiteral("Pass (S) \u2014 Drag from the ball carrier to a teammate"));
}

void TestEditorTools::actionsShowTheToolsOwnFields()
{
    QCOMPARE(int(tools()->actions().size()), int(tools()->tools().size()));
    for (const AbstractTool *tool : tools()->tools()) {
        const QString id = tool->objectName();
        QAction *action = tools()->actionFor(tool);
        QVERIFY2(action, qPrintable(id));
        QCOMPARE(action, mWindow->findChild<QAction *>(id + QStringLiteral("Action")));
        QCOMPARE(action->text(), tool->name());
        QCOMPARE(action->shortcut(), tool->shortcut());
        QCOMPARE(action->iconText(), tool->iconText());
        QCOMPARE(action->toolTip(),
                 QStringLiteral("%1 (%2) \u2014 %3")
                     .arg(tool->name(), tool->shortcut().toString(), tool->help()));
        QCOMPARE(action->statusTip(), tool->help());
    }
}

void TestEditorTools::paletteListsThePaletteToolsInOrder()
{
    const QStringList expected = objectNames(tools()->tools(), true);
    // What can be put on the board; select, paint and delete only change it.
    QCOMPARE(expected, latin1({"ballCarrierTool", "playerTool", "opponentZoneTool",
                               "teammateZoneTool", "passTool", "dribbleTool", "moveTool",
                               "goalshotTool", "passLineFreeTool", "freeTool", "gameStateTool"}));
    QListWidget *list = mWindow->palette()->list();
    QCOMPARE(list->count(), int(expected.size()));
    for (int i = 0; i < list->count(); ++i) {
        const QListWidgetItem *item = list->item(i);
        const AbstractTool *tool = tools()->tool(item->data(Qt::UserRole).toString());
        QVERIFY(tool);
        QCOMPARE(tool->objectName(), expected[i]);
        QCOMPARE(item->text(), QStringLiteral("%1  %2").arg(tool->iconText(), tool->name()));
        QCOMPARE(item->toolTip(), tool->toolTip());
    }
}

void TestEditorTools::anAddedToolBringsItsOwnTexts()
{
    auto *stamp = new StampTool(mWindow->board());
    tools()->add(stamp);
    QCOMPARE(tools()->tools().back(), stamp);
    auto *action = mWindow->findChild<QAction *>(QStringLiteral("stampToolAction"));
    QVERIFY(action);
    QCOMPARE(action->text(), QStringLiteral("Stamp"));
    QCOMPARE(action->shortcut(), QKeySequence(QStringLiteral("Ctrl+J")));
    QCOMPARE(action->iconText(), QStringLiteral("\u2605"));
    QVERIFY(!action->icon().isNull());
    QCOMPARE(action->toolTip(), QStringLiteral("Stamp (Ctrl+J) \u2014 Stamp a mark on the board"));
    QCOMPARE(action->statusTip(), QStringLiteral("Stamp a mark on the board"));
    action->trigger();
    QCOMPARE(tools()->activeTool(), stamp);
}

// A new engine action kind fails here until roleElementKinds() has its entry.
void TestEditorTools::everyEngineActionKindHasATool()
{
    const RoleElementEnds ends{QStringLiteral("A"), QStringLiteral("B"), 7};
    for (int k = 0; k < kActionKindCount; ++k) {
        const ActionKind kind = ActionKind(k);
        const RoleElementKind *found = nullptr;
        for (const RoleElementKind &entry : roleElementKinds()) {
            const RoleElement element = entry.build(ends);
            if (const Action *action = std::get_if<Action>(&element);
                action && actionKind(*action) == kind)
                found = &entry;
        }
        QVERIFY2(found, qPrintable(actionKindName(kind)));
        QVERIFY2(tools()->tool(QString::fromLatin1(found->objectName)),
                 qPrintable(actionKindName(kind)));
    }
}

void TestEditorTools::roleElementToolsClickOrDragByTheirTarget()
{
    int seen = 0;
    for (const RoleElementKind &kind : roleElementKinds()) {
        AbstractTool *tool = tools()->tool(QString::fromLatin1(kind.objectName));
        QVERIFY2(tool, kind.objectName);
        const bool click = kind.target == RoleElementKind::Target::None;
        QCOMPARE(qobject_cast<ClickElementTool *>(tool) != nullptr, click);
        QCOMPARE(qobject_cast<DragElementTool *>(tool) != nullptr, !click);
        QCOMPARE(&static_cast<RoleElementTool *>(tool)->kind(), &kind);
        ++seen;
    }
    QCOMPARE(seen, 6);
    QVERIFY(qobject_cast<ClickElementTool *>(tools()->tool(QStringLiteral("goalshotTool"))));
    QVERIFY(qobject_cast<DragElementTool *>(tools()->tool(QStringLiteral("passLineFreeTool"))));
}

// Esc left the tool the coach was done with, but the Set play
// tool stayed active. Every tool, chosen from the toolbar, leaves on Esc.
void TestEditorTools::escLeavesEveryTool()
{
    openBundledPlanbase(*mWindow, QStringLiteral("paper-fig6.planbase.xml"));
    EditorDriver d(mWindow.get());
    for (const AbstractTool *tool : tools()->tools()) {
        d.useTool(tool->objectName());
        QCOMPARE(tools()->activeTool(), tool);
        d.canvas()->setFocus();
        QTest::keyClick(d.canvas(), Qt::Key_Escape);
        QVERIFY2(tools()->activeTool() == tools()->selectTool(), qPrintable(tool->objectName()));
        QVERIFY(tools()->actionFor(tools()->selectTool())->isChecked());
    }
}

QTEST_MAIN(TestEditorTools)
#include "tst_editor_tools.moc"
