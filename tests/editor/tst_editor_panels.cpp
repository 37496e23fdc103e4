// SPDX-License-Identifier: GPL-3.0-or-later
// The panels around the board: palette drops, the step strip, the
// inspector, the problems panel and the plan commands of the tree.
#include "editordriver.h"

#include "ui/editor/documents/filecontroller.h"
#include "ui/editor/plan/inspector.h"
#include "ui/editor/plan/palette.h"
#include "ui/editor/plan/planbasetree.h"
#include "ui/editor/plan/stepstrip.h"
#include "ui/editor/shell/problemspanel.h"

#include <QComboBox>
#include <QFileInfo>
#include <QLineEdit>
#include <QListWidget>
#include <QMimeData>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>

using namespace sc;
using namespace sc::test;

class TestEditorPanels : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init();
    void cleanup();
    void paletteDropPlacesOnTheBoard();
    void numberKeysJumpToSteps();
    void stepStripReordersSteps();
    void inspectorEditsAreUndoable();
    void problemSelectsTheElementAtFault();
    void renamingARoleRenamesItInThePlan();
    void planCommandsFromTheTree();
    void closeAsksAboutUnsavedChanges();

private:
    void openPaper();
    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

void TestEditorPanels::init()
{
    mDir = std::make_unique<QTemporaryDir>();
    mWindow = std::make_unique<MainWindow>(nullptr, mDir->filePath(QStringLiteral("recovery")));
    mWindow->resize(1400, 900);
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
}

void TestEditorPanels::cleanup()
{
    for (int i = 0; i < mWindow->documentManager()->documentCount(); ++i)
        mWindow->documentManager()->document(i)->undoStack()->setClean();
    mWindow.reset();
    mDir.reset();
}

void TestEditorPanels::openPaper()
{
    QCOMPARE(
        mWindow->openFiles({QStringLiteral(SC_SOURCE_DIR "/planbases/paper-fig6.planbase.xml")}),
        1);
}

void TestEditorPanels::paletteDropPlacesOnTheBoard()
{
    mWindow->fileController()->newDocument();
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("addPlanAction"));
    auto drop = [&](const QString &tool, QPoint at) {
        QMimeData data;
        data.setData(Palette::kMimeType, tool.toUtf8());
        QDragEnterEvent enter(at, Qt::CopyAction, &data, Qt::LeftButton, {});
        QCoreApplication::sendEvent(d.canvas(), &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent dropEvent(QPointF(at), Qt::CopyAction, &data, Qt::LeftButton, {});
        QCoreApplication::sendEvent(d.canvas(), &dropEvent);
        QVERIFY(dropEvent.isAccepted());
    };
    drop(QStringLiteral("ballCarrierTool"), d.regionPoint(44));
    drop(QStringLiteral("playerTool"), d.regionPoint(48));
    // A pass dropped on a role: from whoever holds the ball to that role.
    drop(QStringLiteral("passTool"), d.rolePoint(QStringLiteral("B")));
    const Plan &plan = d.document()->plan(0);
    QCOMPARE(plan.variants[0].conditions.size(), size_t(2));
    QCOMPARE(plan.variants[0].conditions[0],
             Condition(BallCarrierCondition{QStringLiteral("A"), RegionSet::single(44)}));
    QCOMPARE(plan.steps[0].actions.front(),
             Action(PassAction{QStringLiteral("A"), QStringLiteral("B")}));
    // The dropped tool stays active for the next click.
    QCOMPARE(mWindow->board()->tool()->objectName(), QStringLiteral("passTool"));
}

void TestEditorPanels::numberKeysJumpToSteps()
{
    openPaper();
    QTest::keyClick(mWindow.get(), Qt::Key_3);
    QCOMPARE(mWindow->documentManager()->currentPath(), ElementPath::ofStep(0, 2));
    QTest::keyClick(mWindow.get(), Qt::Key_1);
    QCOMPARE(mWindow->documentManager()->currentPath(), ElementPath::ofStep(0, 0));
    // Plan A has three steps: 4 goes nowhere.
    QTest::keyClick(mWindow.get(), Qt::Key_4);
    QCOMPARE(mWindow->documentManager()->currentPath(), ElementPath::ofStep(0, 0));
}

void TestEditorPanels::stepStripReordersSteps()
{
    openPaper();
    PlanbaseDocument *document = mWindow->documentManager()->currentDocument();
    const Plan before = document->plan(0);
    QListWidget *list = mWindow->stepStrip()->list();
    QCOMPARE(list->count(), 3);
    // What a drag inside the strip does to its model: step 3 before step 2.
    QVERIFY(list->model()->moveRow({}, 2, {}, 1));
    QTRY_COMPARE(document->undoStack()->count(), 1);
    const Plan &after = document->plan(0);
    QCOMPARE(after.steps[1].actions, before.steps[2].actions);
    QCOMPARE(after.steps[2].actions, before.steps[1].actions);
    QCOMPARE(mWindow->documentManager()->currentPath(), ElementPath::ofStep(0, 1));
    document->undoStack()->undo();
    QCOMPARE(document->plan(0), before);
    // Add and remove through the buttons.
    EditorDriver d(mWindow.get());
    d.clickButton(QStringLiteral("addStepButton"));
    QCOMPARE(int(document->plan(0).steps.size()), 4);
    d.clickButton(QStringLiteral("removeStepButton"));
    QCOMPARE(document->plan(0), before);
}

void TestEditorPanels::inspectorEditsAreUndoable()
{
    openPaper();
    PlanbaseDocument *document = mWindow->documentManager()->currentDocument();
    // Plan A, step 1, the dribble: its target.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofAction(0, 0, 0));
    QCoreApplication::processEvents();
    auto *target = mWindow->inspector()->findChild<QSpinBox *>();
    QVERIFY(target);
    QCOMPARE(target->value(), 37);
    target->setFocus();
    QTest::keyClick(target, Qt::Key_Up);
    QTest::keyClick(target, Qt::Key_Up);
    QCOMPARE(std::get<DribbleAction>(document->plan(0).steps[0].actions[0]).to, 39);
    // Two clicks on one field: one undo step.
    QCOMPARE(document->undoStack()->count(), 1);
    document->undoStack()->undo();
    QCOMPARE(std::get<DribbleAction>(document->plan(0).steps[0].actions[0]).to, 37);
    QCoreApplication::processEvents();
    QCOMPARE(mWindow->inspector()->findChild<QSpinBox *>()->value(), 37);
}

void TestEditorPanels::renamingARoleRenamesItInThePlan()
{
    openPaper();
    PlanbaseDocument *document = mWindow->documentManager()->currentDocument();
    const Plan before = document->plan(1);
    // Plan B, variant 1, the player condition of B.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofVariantCondition(1, 0, 1));
    QCoreApplication::processEvents();
    auto *role = mWindow->inspector()->findChild<QComboBox *>();
    QVERIFY(role);
    QCOMPARE(role->currentText(), QStringLiteral("B"));
    role->lineEdit()->selectAll();
    QTest::keyClicks(role->lineEdit(), QStringLiteral("Striker"));
    // Nothing happens while typing ...
    QCOMPARE(document->undoStack()->count(), 0);
    QTest::keyClick(role->lineEdit(), Qt::Key_Return);
    // ... and Enter renames B everywhere in plan B, as one step.
    QCOMPARE(document->undoStack()->count(), 1);
    const Plan &after = document->plan(1);
    QCOMPARE(std::get<PassAction>(after.steps[0].actions[0]).to, QStringLiteral("Striker"));
    QCOMPARE(std::get<GoalshotAction>(after.steps[1].actions[0]).role, QStringLiteral("Striker"));
    QCOMPARE(std::get<PassLineFreeCondition>(after.variants[0].conditions[2]).to,
             QStringLiteral("Striker"));
    // Roles are plan-local: plan A's B stays B.
    QCOMPARE(std::get<PassAction>(document->plan(0).steps[1].actions[0]).to, QStringLiteral("B"));
    QTRY_COMPARE(mWindow->problemsPanel()->problemCount(), 0);
    document->undoStack()->undo();
    QCOMPARE(document->plan(1), before);
}

void TestEditorPanels::problemSelectsTheElementAtFault()
{
    openPaper();
    PlanbaseDocument *document = mWindow->documentManager()->currentDocument();
    ProblemsPanel *problems = mWindow->problemsPanel();
    QCOMPARE(problems->problemCount(), 0);
    // Plan B's last step loses its goal shot (selected, then Delete on the
    // board): the step has no actions any more.
    EditorDriver d(mWindow.get());
    d.useTool(QStringLiteral("selectTool"));
    mWindow->documentManager()->setCurrentPath(ElementPath::ofAction(1, 1, 0));
    QTest::keyClick(d.canvas(), Qt::Key_Delete);
    QVERIFY(document->plan(1).steps[1].actions.empty());
    QTRY_COMPARE(problems->problemCount(), 1);
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    QTreeWidgetItem *problem = nullptr;
    for (int i = 0; i < problems->topLevelItemCount(); ++i)
        if (problems->topLevelItem(i)->childCount() == 1)
            problem = problems->topLevelItem(i)->child(0);
    QVERIFY(problem);
    const QRect rect = problems->visualItemRect(problem);
    QTest::mouseClick(problems->viewport(), Qt::LeftButton, {}, rect.center());
    QCOMPARE(mWindow->documentManager()->currentPath().plan, 1);
    QCOMPARE(mWindow->documentManager()->currentPath().step, 1);
}

void TestEditorPanels::planCommandsFromTheTree()
{
    openPaper();
    PlanbaseDocument *document = mWindow->documentManager()->currentDocument();
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("duplicatePlanAction"));
    QCOMPARE(document->planCount(), 3);
    QCOMPARE(document->plan(1).name, QStringLiteral("A copy"));
    d.trigger(QStringLiteral("movePlanDownAction"));
    QCOMPARE(document->plan(2).name, QStringLiteral("A copy"));
    // Rename in place in the tree.
    PlanbaseTree *tree = mWindow->planbaseTree();
    QTreeWidgetItem *item = tree->itemFor(document, ElementPath::ofPlan(2));
    item->setText(0, QStringLiteral("A wide"));
    QTRY_COMPARE(document->plan(2).name, QStringLiteral("A wide"));
    // A name another plan has is refused.
    tree->itemFor(document, ElementPath::ofPlan(2))->setText(0, QStringLiteral("B"));
    QTRY_COMPARE(tree->itemFor(document, ElementPath::ofPlan(2))->text(0),
                 QStringLiteral("A wide"));
    QCOMPARE(document->plan(2).name, QStringLiteral("A wide"));
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(2));
    d.trigger(QStringLiteral("deletePlanAction"));
    QCOMPARE(document->planCount(), 2);
    while (document->undoStack()->canUndo())
        document->undoStack()->undo();
    QCOMPARE(document->planCount(), 2);
    QCOMPARE(document->plan(1).name, QStringLiteral("B"));
    QVERIFY(!document->isModified());
}

void TestEditorPanels::closeAsksAboutUnsavedChanges()
{
    FileController *files = mWindow->fileController();
    files->clearRecentFiles();
    openPaper();
    QCOMPARE(files->recentFiles().size(), 1);
    QVERIFY(files->recentFiles().front().endsWith(QStringLiteral("paper-fig6.planbase.xml")));
    PlanbaseDocument *document = mWindow->documentManager()->currentDocument();
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("mirrorPlanAction"));
    QVERIFY(document->isModified());
    int asked = 0;
    QMessageBox::StandardButton answer = QMessageBox::Cancel;
    files->setUnsavedPrompt([&](PlanbaseDocument *) {
        ++asked;
        return answer;
    });
    d.trigger(QStringLiteral("closeAction"));
    QCOMPARE(asked, 1);
    QCOMPARE(mWindow->documentManager()->documentCount(), 1);
    // Save writes where the file came from: here a copy, to keep the example intact.
    const QString copy = mDir->filePath(QStringLiteral("copy.planbase.xml"));
    QVERIFY(files->saveAs(document, copy));
    QCOMPARE(std::get<DribbleAction>(readPlanbaseFile(copy).value->plans[0].steps[0].actions[0]).to,
             47);
    d.trigger(QStringLiteral("mirrorPlanAction"));
    answer = QMessageBox::Save;
    d.trigger(QStringLiteral("closeAction"));
    QCOMPARE(asked, 2);
    QCOMPARE(mWindow->documentManager()->documentCount(), 0);
    PlanbaseReadResult saved = readPlanbaseFile(copy);
    QVERIFY(saved.value);
    // Mirrored back by the second mirror, and saved so on close.
    QCOMPARE(std::get<DribbleAction>(saved.value->plans[0].steps[0].actions[0]).to, 37);
    QCOMPARE(files->recentFiles().front(), QFileInfo(copy).absoluteFilePath());
}

QTEST_MAIN(TestEditorPanels)
#include "tst_editor_panels.moc"
