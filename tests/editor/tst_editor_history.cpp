// SPDX-License-Identifier: GPL-3.0-or-later
// History as a coach meets it: an edit that
// changes nothing is no step, a delete shows on the board, and Undo and Redo
// show the plan they change. Each test drives the real window.
#include "editordriver.h"

#include "ui/editor/documents/filecontroller.h"

#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>

using namespace sc;
using namespace sc::test;

class TestEditorHistory : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init();
    void cleanup();
    void deletingNothingAddsNoUndoStep();
    void noOpEditsStayOutOfHistory();
    void deletingARoleInALaterStepClearsItsMarker();
    void redoAllShowsThePlanAgain();
    void redoAllShowsTheNewPlanBesideOthers();
    void ctrlYRedoes();

private:
    void openPaper();
    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

void TestEditorHistory::init()
{
    showTestWindow(mDir, mWindow);
}

void TestEditorHistory::cleanup()
{
    closeTestWindow(mDir, mWindow);
}

void TestEditorHistory::openPaper()
{
    openBundledPlanbase(*mWindow, QStringLiteral("paper-fig6.planbase.xml"));
}

// Delete on a role that the step does not name (it stands where
// the earlier steps left it) changes nothing, so History stays as it was.
void TestEditorHistory::deletingNothingAddsNoUndoStep()
{
    openPaper();
    EditorDriver d(mWindow.get());
    // Plan A, step 3 names only B; A stands where step 2 left it.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofStep(0, 2));
    QCoreApplication::processEvents();
    const QPoint a = d.rolePoint(QStringLiteral("A"));
    QVERIFY(a.x() >= 0);
    d.useTool(QStringLiteral("deleteTool"));
    QTest::mouseMove(d.canvas(), a);
    QVERIFY2(mWindow->board()->tool()->statusText().contains(QStringLiteral("earlier")),
             qPrintable(mWindow->board()->tool()->statusText()));
    d.click(a);
    d.click(a);
    QCOMPARE(d.document()->undoStack()->count(), 0);
    // B is named in step 3: deleting it is one step.
    d.click(d.rolePoint(QStringLiteral("B")));
    QCOMPARE(d.document()->undoStack()->count(), 1);
    // The inspector's no-op edits do not count either: a value set to itself.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofVariantCondition(0, 0, 0));
    QCoreApplication::processEvents();
    d.typeLine(QStringLiteral("regionsEdit"), QStringLiteral("35 36 45 46"));
    QCOMPARE(d.document()->undoStack()->count(), 1);
}

// The other ways to change nothing: the Delete key with nothing
// to delete (or a carried role picked), a role placed on the cell it holds,
// a drag that ends where it began. None enters History, and the redo steps
// stay.
void TestEditorHistory::noOpEditsStayOutOfHistory()
{
    openPaper();
    EditorDriver d(mWindow.get());
    QUndoStack *stack = d.document()->undoStack();
    // Plan A, step 3: A stands where step 2 left it.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofStep(0, 2));
    QCoreApplication::processEvents();
    d.useTool(QStringLiteral("selectTool"));
    const QPoint a = d.rolePoint(QStringLiteral("A"));
    d.click(a);
    d.canvas()->setFocus();
    QTest::keyClick(d.canvas(), Qt::Key_Delete);
    QCoreApplication::processEvents();
    QCOMPARE(stack->count(), 0);
    QVERIFY(d.rolePoint(QStringLiteral("A")).x() >= 0);
    QVERIFY2(mWindow->board()->tool()->statusText().contains(QStringLiteral("earlier")),
             qPrintable(mWindow->board()->tool()->statusText()));
    // Empty board, nothing picked: Delete does nothing, and says so.
    d.clickRegion(71);
    QTest::keyClick(d.canvas(), Qt::Key_Delete);
    QCoreApplication::processEvents();
    QCOMPARE(stack->count(), 0);

    // A new plan: the ball carrier placed twice on the same cell is one step.
    d.trigger(QStringLiteral("addPlanAction"));
    QCoreApplication::processEvents();
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(35);
    const int placed = stack->count();
    d.clickRegion(35);
    QCOMPARE(stack->count(), placed);
    // A drag that comes back to its start leaves nothing either.
    d.useTool(QStringLiteral("selectTool"));
    d.drag({d.regionPoint(35), d.regionPoint(36), d.regionPoint(35)});
    QCOMPARE(stack->count(), placed);
    // After an undo, a no-op keeps the step that Redo brings back.
    d.useTool(QStringLiteral("playerTool"));
    d.clickRegion(38);
    QCOMPARE(stack->count(), placed + 1);
    d.trigger(QStringLiteral("undoAction"));
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(35);
    QCOMPARE(stack->count(), placed + 1);
    QVERIFY(stack->canRedo());
    d.trigger(QStringLiteral("redoAction"));
    QVERIFY(d.rolePoint(QStringLiteral("B")).x() >= 0);
}

// As the README's tour meets it: add a step, delete the role that
// no longer matters with X. Its conditions go, and its marker must show
// that: a pale disc where the earlier steps left it, not the solid robot of
// a role the step still names. A second click is refused with the reason.
void TestEditorHistory::deletingARoleInALaterStepClearsItsMarker()
{
    openPaper();
    EditorDriver d(mWindow.get());
    QUndoStack *stack = d.document()->undoStack();
    mWindow->documentManager()->setCurrentPath(ElementPath::ofStep(0, 1));
    QCoreApplication::processEvents();
    d.clickButton(QStringLiteral("addStepButton"));
    QCoreApplication::processEvents();
    QCOMPARE(mWindow->documentManager()->currentPath(), ElementPath::ofStep(0, 2));
    auto robotOf = [&](const QString &role) -> const SceneRobot * {
        for (const SceneRobot &robot : d.canvas()->scene().robots)
            if (robot.role == role && !robot.ghost)
                return &robot;
        return nullptr;
    };
    // The new step names everyone where step 2 left them.
    QVERIFY(robotOf(QStringLiteral("A")) && !robotOf(QStringLiteral("A"))->faded);
    const int before = stack->count();
    d.useTool(QStringLiteral("deleteTool"));
    const QPoint a = d.rolePoint(QStringLiteral("A"));
    d.click(a);
    QCOMPARE(stack->count(), before + 1);
    QVERIFY(robotOf(QStringLiteral("A")));
    QVERIFY(robotOf(QStringLiteral("A"))->faded);
    QVERIFY(!robotOf(QStringLiteral("B"))->faded);
    d.click(a);
    QCOMPARE(stack->count(), before + 1);
    QVERIFY(mWindow->board()->tool()->statusText().contains(QStringLiteral("earlier")));
    // Undo brings the solid marker back.
    d.trigger(QStringLiteral("undoAction"));
    QCoreApplication::processEvents();
    QVERIFY(!robotOf(QStringLiteral("A"))->faded);
}

// Undo all back to the opened planbase, Redo all: the plan is on
// the board again.
void TestEditorHistory::redoAllShowsThePlanAgain()
{
    mWindow->fileController()->newDocument();
    QCoreApplication::processEvents();
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("addPlanAction"));
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(35);
    d.useTool(QStringLiteral("playerTool"));
    d.clickRegion(38);
    QUndoStack *stack = d.document()->undoStack();
    const int steps = stack->count();
    QVERIFY(steps >= 3);
    stack->setIndex(0); // History: click "<opened>"
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->planCount(), 0);
    QVERIFY(!mWindow->board()->plan());
    stack->setIndex(steps); // History: click the last entry
    QCoreApplication::processEvents();
    QVERIFY(mWindow->board()->plan());
    QCOMPARE(mWindow->documentManager()->currentPath().plan, 0);
    QVERIFY(d.rolePoint(QStringLiteral("A")).x() >= 0);
    QVERIFY(d.rolePoint(QStringLiteral("B")).x() >= 0);
    // Undo one by one and redo the same way: the same.
    while (stack->canUndo())
        d.trigger(QStringLiteral("undoAction"));
    while (stack->canRedo())
        d.trigger(QStringLiteral("redoAction"));
    QCoreApplication::processEvents();
    QVERIFY(d.rolePoint(QStringLiteral("B")).x() >= 0);
}

// In a planbase with plans: Undo all leaves another plan on the
// board; Redo all brings the new plan back and shows it, not the other one.
void TestEditorHistory::redoAllShowsTheNewPlanBesideOthers()
{
    openPaper();
    EditorDriver d(mWindow.get());
    // The new plan goes after B, the last one.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(1));
    d.trigger(QStringLiteral("addPlanAction"));
    QCoreApplication::processEvents();
    const int added = mWindow->documentManager()->currentPath().plan;
    QCOMPARE(d.document()->planCount(), 3);
    QCOMPARE(added, 2);
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(23);
    QUndoStack *stack = d.document()->undoStack();
    const int steps = stack->count();
    stack->setIndex(0);
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->planCount(), 2);
    stack->setIndex(steps);
    QCoreApplication::processEvents();
    QCOMPARE(mWindow->documentManager()->currentPath().plan, added);
    QCOMPARE(mWindow->board()->plan()->name, d.document()->plan(added).name);
    QCOMPARE(d.rolePoint(QStringLiteral("A")), d.regionPoint(23));
    // Undo of a plan's deletion shows it again too.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    d.trigger(QStringLiteral("deletePlanAction"));
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->planCount(), 2);
    d.trigger(QStringLiteral("undoAction"));
    QCoreApplication::processEvents();
    QCOMPARE(mWindow->documentManager()->currentPath().plan, 0);
    QCOMPARE(mWindow->board()->plan()->name, QStringLiteral("A"));
    // Undo of an edit to another plan than the one shown shows that plan.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(1));
    QCoreApplication::processEvents();
    d.trigger(QStringLiteral("undoAction")); // A placed in 23, in the new plan
    QCoreApplication::processEvents();
    QCOMPARE(mWindow->documentManager()->currentPath().plan, added);
    QVERIFY(mWindow->board()->plan()->variants[0].conditions.empty());
}

// Ctrl+Y, the redo key of most editors, did nothing (only
// Ctrl+Shift+Z redid).
void TestEditorHistory::ctrlYRedoes()
{
    openPaper();
    EditorDriver d(mWindow.get());
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(1));
    d.trigger(QStringLiteral("addPlanAction"));
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->planCount(), 3);
    d.canvas()->setFocus();
    QTest::keyClick(d.canvas(), Qt::Key_Z, Qt::ControlModifier);
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->planCount(), 2);
    QTest::keyClick(d.canvas(), Qt::Key_Y, Qt::ControlModifier);
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->planCount(), 3);
    QTest::keyClick(d.canvas(), Qt::Key_Z, Qt::ControlModifier);
    QTest::keyClick(d.canvas(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->planCount(), 3); // Ctrl+Shift+Z still redoes
    // Both keys, whatever the platform's own redo key is.
    const QList<QKeySequence> keys =
        mWindow->findChild<QAction *>(QStringLiteral("redoAction"))->shortcuts();
    QVERIFY(keys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));
    QVERIFY(keys.contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
}

QTEST_MAIN(TestEditorHistory)
#include "tst_editor_history.moc"
