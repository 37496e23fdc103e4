// SPDX-License-Identifier: GPL-3.0-or-later
// The Strategist as a coach uses it: the paper's plans drawn with the mouse
// on the real canvas, saved, read back by the engine, undone and redone.
#include "editordriver.h"

#include "engine/io/planbasewriter.h"
#include "ui/editor/documents/filecontroller.h"
#include "ui/editor/shell/problemspanel.h"
#include "ui/editor/tools/painttool.h"

#include <QLabel>
#include <QTemporaryDir>
#include <QUndoStack>

using namespace sc;
using namespace sc::test;

class TestEditorDraw : public QObject
{
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void drawPaperPlansAndSave();
    void undoAndRedoEverything();
    void oneDragIsOneUndoStep();
    void escCancelsADrag();
    void passNeedsTheBallCarrierAndARole();
    void mirrorPlanIsOneCommand();
    void zoneIsARectangleOfRegions();

private:
    Planbase mExpected;
    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

void TestEditorDraw::init()
{
    mExpected = readExpected(QStringLiteral(SC_SOURCE_DIR "/planbases/paper-fig6.planbase.xml"));
    QVERIFY(!mExpected.plans.empty());
    mDir = std::make_unique<QTemporaryDir>();
    mWindow = std::make_unique<MainWindow>(nullptr, mDir->filePath(QStringLiteral("recovery")));
    mWindow->resize(1400, 900);
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
    mWindow->fileController()->newDocument();
    QCoreApplication::processEvents();
}

void TestEditorDraw::cleanup()
{
    if (PlanbaseDocument *document = mWindow->documentManager()->currentDocument())
        document->undoStack()->setClean(); // no prompt on close
    mWindow.reset();
    mDir.reset();
}

void TestEditorDraw::drawPaperPlansAndSave()
{
    EditorDriver d(mWindow.get());
    drawPaperPlanbase(d, mExpected);
    PlanbaseDocument *document = d.document();
    QVERIFY(document->isModified());
    QVERIFY(mWindow->windowTitle().contains(QStringLiteral("[*]")));
    QVERIFY(mWindow->isWindowModified());

    const QString fileName = mDir->filePath(QStringLiteral("drawn.planbase.xml"));
    QVERIFY(mWindow->fileController()->saveAs(document, fileName));
    QVERIFY(!document->isModified());
    PlanbaseReadResult read = readPlanbaseFile(fileName);
    QVERIFY2(read.value,
             read.diagnostics.empty() ? "" : qPrintable(read.diagnostics.front().toString()));
    if (!(*read.value == mExpected))
        QCOMPARE(QString::fromUtf8(writePlanbase(*read.value)),
                 QString::fromUtf8(writePlanbase(mExpected)));
    QVERIFY(*read.value == mExpected);
    // What the editor writes is the writer's canonical XML, byte for byte.
    QFile file(fileName);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(file.readAll(), writePlanbase(mExpected));
    // And the live validation agrees that it is valid.
    QTRY_COMPARE(mWindow->problemsPanel()->problemCount(), 0);
}

void TestEditorDraw::undoAndRedoEverything()
{
    EditorDriver d(mWindow.get());
    PlanbaseDocument *document = d.document();
    const QByteArray empty = document->toXml();
    drawPaperPlanbase(d, mExpected);
    const QByteArray drawn = document->toXml();
    QCOMPARE(drawn, writePlanbase(mExpected));
    QUndoStack *stack = document->undoStack();
    const int steps = stack->count();
    QVERIFY2(steps >= 20, qPrintable(QString::number(steps)));

    while (stack->canUndo())
        d.trigger(QStringLiteral("undoAction"));
    QCOMPARE(stack->index(), 0);
    QCOMPARE(document->toXml(), empty);
    QVERIFY(!document->isModified());
    while (stack->canRedo())
        d.trigger(QStringLiteral("redoAction"));
    QCOMPARE(stack->index(), steps);
    QCOMPARE(document->toXml(), drawn);
}

void TestEditorDraw::oneDragIsOneUndoStep()
{
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("addPlanAction"));
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(35);
    QUndoStack *stack = d.document()->undoStack();
    const int before = stack->count();
    d.useTool(QStringLiteral("paintTool"));
    d.paint({36, 37, 38, 48, 47});
    QCOMPARE(stack->count(), before + 1);
    const auto &condition =
        std::get<BallCarrierCondition>(d.document()->plan(0).variants[0].conditions[0]);
    QCOMPARE(condition.regions.toString(), QStringLiteral("35-38 47 48"));
    // Moving a role by dragging is one step too, however far it goes.
    d.useTool(QStringLiteral("selectTool"));
    d.drag({d.regionPoint(35), d.regionPoint(45), d.regionPoint(55)});
    QCOMPARE(stack->count(), before + 2);
    const auto &moved =
        std::get<BallCarrierCondition>(d.document()->plan(0).variants[0].conditions[0]);
    QCOMPARE(moved.regions.toString(), QStringLiteral("55-58 67 68"));
    d.trigger(QStringLiteral("undoAction"));
    QCOMPARE(std::get<BallCarrierCondition>(d.document()->plan(0).variants[0].conditions[0])
                 .regions.toString(),
             QStringLiteral("35-38 47 48"));
}

void TestEditorDraw::escCancelsADrag()
{
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("addPlanAction"));
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(35);
    const QByteArray before = d.document()->toXml();
    d.useTool(QStringLiteral("selectTool"));
    QTest::mouseMove(d.canvas(), d.regionPoint(35));
    QTest::mousePress(d.canvas(), Qt::LeftButton, {}, d.regionPoint(35));
    QTest::mouseMove(d.canvas(), d.regionPoint(46));
    QTest::mouseMove(d.canvas(), d.regionPoint(57));
    QVERIFY(d.document()->toXml() != before);
    QTest::keyClick(d.canvas(), Qt::Key_Escape);
    QTest::mouseRelease(d.canvas(), Qt::LeftButton, {}, d.regionPoint(57));
    QCOMPARE(d.document()->toXml(), before);
}

void TestEditorDraw::passNeedsTheBallCarrierAndARole()
{
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("addPlanAction"));
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(35);
    d.useTool(QStringLiteral("playerTool"));
    d.clickRegion(38);
    d.useTool(QStringLiteral("playerTool"));
    d.clickRegion(68);
    QUndoStack *stack = d.document()->undoStack();
    const int before = stack->count();
    d.useTool(QStringLiteral("passTool"));
    // From a player who does not hold the ball: nothing.
    d.drag({d.rolePoint(QStringLiteral("B")), d.rolePoint(QStringLiteral("C"))});
    // From the ball carrier to empty grass: nothing.
    d.drag({d.rolePoint(QStringLiteral("A")), d.regionPoint(80)});
    QCOMPARE(stack->count(), before);
    auto *status = mWindow->findChild<QLabel *>(QStringLiteral("toolStatus"));
    // The refused release says why; away from it the guidance is back.
    QVERIFY2(status->text().contains(QStringLiteral("A pass ends on a teammate")),
             qPrintable(status->text()));
    QTest::mouseMove(d.canvas(), d.regionPoint(70));
    QVERIFY2(status->text().contains(QStringLiteral("ball carrier A")), qPrintable(status->text()));
    d.drag({d.rolePoint(QStringLiteral("A")), d.rolePoint(QStringLiteral("C"))});
    QCOMPARE(stack->count(), before + 1);
    QCOMPARE(d.document()->plan(0).steps[0].actions.front(),
             Action(PassAction{QStringLiteral("A"), QStringLiteral("C")}));
}

void TestEditorDraw::mirrorPlanIsOneCommand()
{
    EditorDriver d(mWindow.get());
    drawPaperPlanbase(d, mExpected);
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    QUndoStack *stack = d.document()->undoStack();
    const int before = stack->count();
    d.trigger(QStringLiteral("mirrorPlanAction"));
    QCOMPARE(stack->count(), before + 1);
    const Plan &mirrored = d.document()->plan(0);
    // Row 4 <-> row 5: 35 36 45 46 stays, 38 39 48 49 stays, the dribble to 37 goes to 47.
    QCOMPARE(std::get<DribbleAction>(mirrored.steps[0].actions[0]).to, 47);
    d.trigger(QStringLiteral("undoAction"));
    QCOMPARE(d.document()->plan(0), mExpected.plans[0]);
}

void TestEditorDraw::zoneIsARectangleOfRegions()
{
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("addPlanAction"));
    d.useTool(QStringLiteral("opponentZoneTool"));
    d.drag({d.regionPoint(38), d.regionPoint(49)});
    const auto &conditions = d.document()->plan(0).variants[0].conditions;
    QCOMPARE(int(conditions.size()), 1);
    const auto &zone = std::get<OpponentsCondition>(conditions[0]);
    QCOMPARE(zone.regions.toString(), QStringLiteral("38 39 48 49"));
    QCOMPARE(zone.max, 1);
}

QTEST_MAIN(TestEditorDraw)
#include "tst_editor_draw.moc"
