// SPDX-License-Identifier: GPL-3.0-or-later
// Situation mode on the canvas: the key and the toolbar switch to it;
// robots and the ball are dragged (live, one undo step per drag), added
// from the palette, deleted, and given the ball.
#include "situationfixture.h"

#include "ui/editor/documents/situationcommands.h"
#include "ui/editor/situation/situationactions.h"
#include "ui/editor/situation/situationpalette.h"
#include "ui/editor/tools/situationtool.h"

#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QSignalSpy>
#include <QToolBar>
#include <QUndoGroup>

using namespace sc;
using namespace sc::test;

class TestEditorSituation : public QObject, public SituationFixture
{
    Q_OBJECT
private slots:
    void init() { open(); }
    void cleanup() { close(); }
    void keyAndToolbarSwitchMode();
    void dragIsLiveAndOneUndoStep();
    void dragClampsIntoTheFieldAndCarriesTheBall();
    void paletteAddsRobotsWithTheLowestFreeId();
    void deleteRemovesHoveredOrSelectedRobot();
    void ballCarrierExplicitAndAutomatic();
};

void TestEditorSituation::keyAndToolbarSwitchMode()
{
    QSignalSpy modes(mWindow.get(), &MainWindow::modeChanged);
    QVERIFY(!document());
    QTest::keyClick(mWindow.get(), Qt::Key_E, Qt::ControlModifier);
    QCOMPARE(mWindow->mode(), EditorMode::Situation);
    QCOMPARE(modes.count(), 1);
    // No situation was open: a kick-off, six against six, robot 4 at the ball.
    QVERIFY(document());
    QCOMPARE(document()->situation(), SituationDocument::kickOff());
    QCOMPARE(document()->situation().ballCarrierIndex(), 4);
    QCOMPARE(canvas()->inputHandler(), controller()->tool());
    QCOMPARE(canvas()->scene().robots.size(), size_t(12));
    QVERIFY(canvas()->scene().ball);
    // The plan tools wait for Plan mode, untouched.
    const QString activeTool = mWindow->board()->tool()->objectName();
    for (QAction *action : mWindow->tools()->actions())
        QVERIFY(!action->isEnabled());
    // Edit ▸ Undo is the situation's.
    QCOMPARE(mWindow->documentManager()->undoGroup()->activeStack(), document()->undoStack());

    auto *toolbar = mWindow->findChild<QToolBar *>(QStringLiteral("modeToolBar"));
    QVERIFY(toolbar);
    QWidget *button = toolbar->widgetForAction(mWindow->situationActions()->modeAction());
    QVERIFY(button);
    QTest::mouseClick(button, Qt::LeftButton);
    QCOMPARE(mWindow->mode(), EditorMode::Plan);
    QCOMPARE(modes.count(), 2);
    QCOMPARE(mWindow->documentManager()->undoGroup()->activeStack(),
             mWindow->documentManager()->currentDocument()->undoStack());
    QCOMPARE(canvas()->inputHandler(), mWindow->board()->tool());
    QCOMPARE(mWindow->board()->tool()->objectName(), activeTool);
    for (QAction *action : mWindow->tools()->actions())
        QVERIFY(action->isEnabled());
    // The situation stays open for the next visit.
    SituationDocument *kept = document();
    QTest::mouseClick(button, Qt::LeftButton);
    QCOMPARE(mWindow->mode(), EditorMode::Situation);
    QCOMPARE(document(), kept);
}

void TestEditorSituation::dragIsLiveAndOneUndoStep()
{
    enterSituationMode();
    QSignalSpy changes(controller(), &SituationController::situationChanged);
    const Vec2 start = robotPosition(Team::Own, 3);
    const QPoint press = robotPoint(Team::Own, 3);
    const Vec2 offset = start - canvas()->widgetToField(press);
    QTest::mouseMove(canvas(), press);
    QTest::mousePress(canvas(), Qt::LeftButton, {}, press);
    const std::vector<QPoint> path = {press + QPoint(20, 5), press + QPoint(60, 30),
                                      press + QPoint(140, 60)};
    int moves = 0;
    for (const QPoint &p : path) {
        QTest::mouseMove(canvas(), p);
        ++moves;
        // The document, and the canvas, follow every move of the drag.
        const Vec2 expected = canvas()->widgetToField(p) + offset;
        QVERIFY(near(robotPosition(Team::Own, 3), expected));
        QVERIFY(near(*controller()->drawnPosition({Team::Own, 3}), expected));
        bool drawn = false;
        for (const SceneRobot &r : canvas()->scene().robots)
            drawn |= r.team == SceneTeam::Own && r.id == 3 && near(r.position, expected);
        QVERIFY(drawn);
        QCOMPARE(changes.count(), moves);
    }
    QTest::mouseRelease(canvas(), Qt::LeftButton, {}, path.back());
    const Vec2 end = robotPosition(Team::Own, 3);
    QVERIFY(!near(end, start, 100));
    QVERIFY(document()->isModified());
    QUndoStack *stack = document()->undoStack();
    QCOMPARE(stack->count(), 1);
    // Undo and redo through the Edit menu.
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("undoAction"));
    QVERIFY(near(robotPosition(Team::Own, 3), start));
    QVERIFY(!document()->isModified());
    d.trigger(QStringLiteral("redoAction"));
    QVERIFY(near(robotPosition(Team::Own, 3), end));
    // Esc during a drag puts the robot back and leaves nothing to undo.
    const QPoint two = robotPoint(Team::Own, 2);
    const Vec2 twoStart = robotPosition(Team::Own, 2);
    QTest::mouseMove(canvas(), two);
    QTest::mousePress(canvas(), Qt::LeftButton, {}, two);
    QTest::mouseMove(canvas(), two + QPoint(40, 40));
    QVERIFY(!near(robotPosition(Team::Own, 2), twoStart, 100));
    QCOMPARE(stack->count(), 2);
    QTest::keyClick(canvas(), Qt::Key_Escape);
    QVERIFY(near(robotPosition(Team::Own, 2), twoStart));
    QCOMPARE(stack->count(), 1);
    QTest::mouseMove(canvas(), two + QPoint(80, 80));
    QTest::mouseRelease(canvas(), Qt::LeftButton, {}, two + QPoint(80, 80));
    QVERIFY(near(robotPosition(Team::Own, 2), twoStart));
    QCOMPARE(stack->count(), 1);
    // A click without a move changes nothing and leaves no undo step.
    d.click(robotPoint(Team::Own, 2));
    QCOMPARE(stack->count(), 1);
    QCOMPARE(controller()->tool()->selection(), (RobotRef{Team::Own, 2}));
}

void TestEditorSituation::dragClampsIntoTheFieldAndCarriesTheBall()
{
    enterSituationMode();
    const Field field = controller()->field();
    const QPoint outside(2, canvas()->height() / 2);
    QVERIFY(canvas()->widgetToField(outside).x() < -field.length / 2);
    EditorDriver d(mWindow.get());
    d.drag({robotPoint(Team::Opponent, 2), outside});
    QCOMPARE(robotPosition(Team::Opponent, 2).x(), -field.length / 2);
    QVERIFY(std::abs(robotPosition(Team::Opponent, 2).y()) <= field.width / 2);

    // The ball carrier takes the ball along: it stays the carrier.
    const Vec2 ball = *document()->situation().ball;
    const Vec2 carrier = robotPosition(Team::Own, 4);
    QSignalSpy changes(controller(), &SituationController::situationChanged);
    d.drag({robotPoint(Team::Own, 4), robotPoint(Team::Own, 4) + QPoint(0, -120)});
    // Two moves (the driver goes half way first), each announced once for robot and ball.
    QCOMPARE(changes.count(), 2);
    const Vec2 moved = robotPosition(Team::Own, 4) - carrier;
    QVERIFY(moved.norm() > 500);
    QVERIFY(near(*document()->situation().ball, ball + moved));
    QCOMPARE(document()->situation().ballCarrierIndex(), document()->indexOf(Team::Own, 4));
    QCOMPARE(document()->undoStack()->count(), 2);
    d.trigger(QStringLiteral("undoAction"));
    QVERIFY(near(*document()->situation().ball, ball));
}

void TestEditorSituation::paletteAddsRobotsWithTheLowestFreeId()
{
    enterSituationMode();
    EditorDriver d(mWindow.get());
    QListWidget *list = mWindow->situationPalette()->list();
    QVERIFY(list->isVisible());
    auto clickItem = [list](int row) {
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                          list->visualItemRect(list->item(row)).center());
    };
    // Own robot: click the item, then the field.
    clickItem(1);
    QCOMPARE(controller()->tool()->placing(), SituationTool::Placing::OwnRobot);
    QVERIFY(canvas()->hasFocus());
    d.click(d.regionPoint(44));
    QCOMPARE(document()->situation().own.size(), size_t(7));
    QVERIFY(document()->robot(Team::Own, 6));
    QVERIFY(near(robotPosition(Team::Own, 6), canvas()->widgetToField(d.regionPoint(44)), 1e-6));
    // A freed id is given again.
    d.trigger(QStringLiteral("undoAction"));
    QCOMPARE(document()->situation().own.size(), size_t(6));
    QTest::mouseMove(canvas(), robotPoint(Team::Own, 2));
    QTest::keyClick(canvas(), Qt::Key_Delete);
    QVERIFY(!document()->robot(Team::Own, 2));
    d.click(d.regionPoint(45));
    QVERIFY(document()->robot(Team::Own, 2));
    QCOMPARE(document()->situation().own[2].id, 2); // kept in id order
    QTest::keyClick(canvas(), Qt::Key_Escape);
    QCOMPARE(controller()->tool()->placing(), SituationTool::Placing::Nothing);

    // An opponent dragged from the palette and dropped beyond the touchline.
    const QPoint beyond = canvas()->fieldToWidget(Vec2(1000, 3000 + 400)).toPoint();
    QMimeData data;
    data.setData(SituationPalette::kMimeType,
                 QByteArray::number(int(SituationTool::Placing::Opponent)));
    QDragEnterEvent enter(beyond, Qt::CopyAction, &data, Qt::LeftButton, {});
    QCoreApplication::sendEvent(canvas(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(beyond), Qt::CopyAction, &data, Qt::LeftButton, {});
    QCoreApplication::sendEvent(canvas(), &drop);
    QVERIFY(drop.isAccepted());
    const Robot *added = document()->robot(Team::Opponent, 6);
    QVERIFY(added);
    QCOMPARE(added->position.y(), 3000.0);
    QVERIFY(std::abs(added->position.x() - 1000) < 20);
}

void TestEditorSituation::deleteRemovesHoveredOrSelectedRobot()
{
    enterSituationMode();
    EditorDriver d(mWindow.get());
    // The robot under the pointer.
    QTest::mouseMove(canvas(), robotPoint(Team::Opponent, 3));
    QCOMPARE(controller()->tool()->hovered(), (RobotRef{Team::Opponent, 3}));
    auto *status = mWindow->findChild<QLabel *>(QStringLiteral("toolStatus"));
    QVERIFY(status);
    QVERIFY2(status->text().startsWith(QStringLiteral("Opponent 3:")), qPrintable(status->text()));
    QTest::keyClick(canvas(), Qt::Key_Delete);
    QVERIFY(!document()->robot(Team::Opponent, 3));
    QCOMPARE(document()->situation().opponents.size(), size_t(5));
    // Else the selected one.
    d.click(robotPoint(Team::Own, 1));
    QTest::mouseMove(canvas(), d.regionPoint(80));
    QCOMPARE(controller()->tool()->hovered(), std::nullopt);
    QTest::keyClick(canvas(), Qt::Key_Delete);
    QVERIFY(!document()->robot(Team::Own, 1));
    // Deleting is undoable, back in place.
    QCOMPARE(document()->undoStack()->count(), 2);
    d.trigger(QStringLiteral("undoAction"));
    d.trigger(QStringLiteral("undoAction"));
    QCOMPARE(document()->situation(), SituationDocument::kickOff());
}

void TestEditorSituation::ballCarrierExplicitAndAutomatic()
{
    enterSituationMode();
    EditorDriver d(mWindow.get());
    auto carrierShown = [this] {
        for (const SceneRobot &r : canvas()->scene().robots)
            if (r.ballCarrier)
                return r.id;
        return -1;
    };
    QCOMPARE(carrierShown(), 4);
    QVERIFY2(canvas()->scene().subtitle.contains(QStringLiteral("robot 4 (automatic")),
             qPrintable(canvas()->scene().subtitle));
    // Double-click: robot 1 holds the ball, and the ball goes to its feet.
    const Vec2 ballBefore = *document()->situation().ball;
    const QPoint one = robotPoint(Team::Own, 1);
    QTest::mouseDClick(canvas(), Qt::LeftButton, {}, one);
    QCOMPARE(document()->situation().ballCarrierId, std::optional<int>(1));
    QVERIFY(near(*document()->situation().ball,
                 robotPosition(Team::Own, 1) + Vec2(SetBallCarrier::kBallOffset, 0)));
    QCOMPARE(carrierShown(), 1);
    QVERIFY2(canvas()->scene().subtitle.contains(QStringLiteral("robot 1 (set explicitly)")),
             qPrintable(canvas()->scene().subtitle));
    QCOMPARE(document()->undoStack()->count(), 1);
    // Back to the rule: the ball is at robot 1, so robot 1 it is.
    d.trigger(QStringLiteral("automaticBallCarrierAction"));
    QCOMPARE(document()->situation().ballCarrierId, std::nullopt);
    QCOMPARE(carrierShown(), 1);
    QVERIFY2(canvas()->scene().subtitle.contains(QStringLiteral("robot 1 (automatic")),
             qPrintable(canvas()->scene().subtitle));
    d.trigger(QStringLiteral("undoAction"));
    d.trigger(QStringLiteral("undoAction"));
    QCOMPARE(carrierShown(), 4);
    QVERIFY(near(*document()->situation().ball, ballBefore));
    // The rule follows the ball: next to robot 3, robot 3 has it.
    const Vec2 three = robotPosition(Team::Own, 3);
    const QPoint ball = canvas()->fieldToWidget(*document()->situation().ball).toPoint();
    d.drag({ball, canvas()->fieldToWidget(three + Vec2(120, 0)).toPoint()});
    QVERIFY(near(*document()->situation().ball, three + Vec2(120, 0), 20));
    QCOMPARE(carrierShown(), 3);
    // Far from everyone: no ball carrier, and the canvas says so.
    d.drag({canvas()->fieldToWidget(*document()->situation().ball).toPoint(), d.regionPoint(8)});
    QCOMPARE(carrierShown(), -1);
    QVERIFY(canvas()->scene().subtitle.startsWith(QStringLiteral("no ball carrier")));
    // The menu action on the selected robot.
    d.click(robotPoint(Team::Own, 5));
    QTest::mouseMove(canvas(), d.regionPoint(80));
    d.trigger(QStringLiteral("makeBallCarrierAction"));
    QCOMPARE(document()->situation().ballCarrierId, std::optional<int>(5));
    QCOMPARE(carrierShown(), 5);
    // Deleting the explicit carrier returns to the rule; undo brings both back.
    d.trigger(QStringLiteral("deleteRobotAction"));
    QCOMPARE(document()->situation().ballCarrierId, std::nullopt);
    d.trigger(QStringLiteral("undoAction"));
    QCOMPARE(document()->situation().ballCarrierId, std::optional<int>(5));
    QVERIFY(document()->robot(Team::Own, 5));
}

QTEST_MAIN(TestEditorSituation)
#include "tst_editor_situation.moc"
