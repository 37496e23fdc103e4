// SPDX-License-Identifier: GPL-3.0-or-later
// Situation mode: the key and the toolbar switch the canvas to a situation;
// robots and the ball are dragged (live, one undo step per drag), added
// from the palette, deleted, given the ball; situations load, save and ask
// about unsaved changes.
#include "editordriver.h"

#include "engine/situationio.h"
#include "ui/editor/situationactions.h"
#include "ui/editor/situationcommands.h"
#include "ui/editor/situationcontroller.h"
#include "ui/editor/situationdocument.h"
#include "ui/editor/situationpalette.h"
#include "ui/editor/situationtool.h"

#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QToolBar>
#include <QUndoGroup>
#include <QUndoStack>

using namespace sc;
using namespace sc::test;

namespace {
const QString kPlanbase = QStringLiteral(SC_SOURCE_DIR "/planbases/ssl-offense.planbase.xml");
const QString kByline =
    QStringLiteral(SC_SOURCE_DIR "/planbases/situations/byline-cutback.situation.xml");

SituationActions *actionsOf(MainWindow *window)
{
    return window->situationActions();
}

bool near(const Vec2 &a, const Vec2 &b, double tolerance = 1e-6)
{
    return (a - b).norm() <= tolerance;
}
} // namespace

class TestEditorSituation : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init();
    void cleanup();
    void keyAndToolbarSwitchMode();
    void dragIsLiveAndOneUndoStep();
    void dragClampsIntoTheFieldAndCarriesTheBall();
    void paletteAddsRobotsWithTheLowestFreeId();
    void deleteRemovesHoveredOrSelectedRobot();
    void ballCarrierExplicitAndAutomatic();
    void saveLoadRoundTrip();
    void planOverlayDrawsTheBoundPlan();
    void unsavedChangesArePrompted();

private:
    SituationController *controller() const { return mWindow->situationController(); }
    SituationDocument *document() const { return controller()->document(); }
    FieldCanvas *canvas() const { return mWindow->canvas(); }
    QPoint robotPoint(Team team, int id) const;
    Vec2 robotPosition(Team team, int id) const { return document()->robot(team, id)->position; }
    void enterSituationMode();

    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

void TestEditorSituation::init()
{
    mDir = std::make_unique<QTemporaryDir>();
    mWindow = std::make_unique<MainWindow>(nullptr, mDir->filePath(QStringLiteral("recovery")));
    mWindow->resize(1400, 900);
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
    QCOMPARE(mWindow->openFiles({kPlanbase}), 1);
}

void TestEditorSituation::cleanup()
{
    if (document())
        document()->undoStack()->setClean();
    mWindow.reset();
}

QPoint TestEditorSituation::robotPoint(Team team, int id) const
{
    const std::optional<Vec2> p = controller()->drawnPosition(RobotRef{team, id});
    return p ? canvas()->fieldToWidget(*p).toPoint() : QPoint(-1, -1);
}

void TestEditorSituation::enterSituationMode()
{
    QTest::keyClick(mWindow.get(), Qt::Key_E, Qt::ControlModifier);
    QCOMPARE(mWindow->mode(), EditorMode::Situation);
    QVERIFY(document());
}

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
    d.drag({robotPoint(Team::Own, 4), robotPoint(Team::Own, 4) + QPoint(0, -120)});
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

void TestEditorSituation::saveLoadRoundTrip()
{
    // From the command line: a situation file opens in Situation mode.
    QCOMPARE(mWindow->openFiles({kByline}), 1);
    QCOMPARE(mWindow->mode(), EditorMode::Situation);
    const SituationReadResult original = readSituationFile(kByline);
    QVERIFY(original.situation);
    QCOMPARE(document()->situation(), *original.situation);
    QCOMPARE(document()->displayName(), QStringLiteral("byline-cutback"));
    QVERIFY(mWindow->windowTitle().startsWith(QStringLiteral("byline-cutback")));

    EditorDriver d(mWindow.get());
    d.drag({robotPoint(Team::Opponent, 5), robotPoint(Team::Opponent, 5) + QPoint(-80, 40)});
    // An opponent is selected: it cannot hold our ball.
    QVERIFY(!actionsOf(mWindow.get())->makeBallCarrierAction()->isEnabled());
    QCOMPARE(document()->situation().ballCarrierId, std::optional<int>(3));
    QVERIFY(document()->isModified());
    const QString copy = mDir->filePath(QStringLiteral("copy.situation.xml"));
    SituationActions *actions = mWindow->situationActions();
    actions->setSaveNamePrompt([&](SituationDocument *) { return copy; });
    d.trigger(QStringLiteral("saveSituationAsAction"));
    QVERIFY(!document()->isModified());
    QCOMPARE(document()->fileName(), copy);
    QFile file(copy);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(file.readAll(), writeSituation(document()->situation()));
    const Situation saved = document()->situation();

    actions->setOpenNamePrompt([&] { return copy; });
    d.trigger(QStringLiteral("newSituationAction"));
    QVERIFY(document()->situation() != saved);
    d.trigger(QStringLiteral("openSituationAction"));
    QCOMPARE(document()->situation(), saved);
    QCOMPARE(readSituationFile(copy).situation, std::optional<Situation>(saved));
    // Robot 7 was placed by region and keeps it; the dragged opponent has x/y now.
    QCOMPARE(document()->robot(Team::Own, 7)->givenRegion, 46);
    QCOMPARE(document()->robot(Team::Opponent, 5)->givenRegion, 0);
}

void TestEditorSituation::planOverlayDrawsTheBoundPlan()
{
    QCOMPARE(mWindow->openFiles({kByline}), 1);
    const Planbase &planbase = mWindow->documentManager()->currentDocument()->planbase();
    int plan = -1;
    for (int i = 0; i < int(planbase.plans.size()); ++i)
        if (planbase.plans[std::size_t(i)].name == QStringLiteral("left-byline-cutback"))
            plan = i;
    QVERIFY(plan >= 0);
    auto roleOf = [this](int id) {
        for (const SceneRobot &r : canvas()->scene().robots)
            if (r.team == SceneTeam::Own && r.id == id && !r.ghost)
                return r.role;
        return QStringLiteral("?");
    };
    QVERIFY(canvas()->scene().arrows.empty());
    // The file's comment: variant 2, A=3 B=4.
    PlanOverlay overlay;
    overlay.plan = plan;
    overlay.variant = 1;
    overlay.binding = {{QStringLiteral("A"), 3}, {QStringLiteral("B"), 4}};
    controller()->setPlanOverlay(overlay);
    QVERIFY(controller()->planOverlay());
    QCOMPARE(canvas()->scene().title, QStringLiteral("left-byline-cutback"));
    QCOMPARE(roleOf(3), QStringLiteral("A"));
    QCOMPARE(roleOf(4), QStringLiteral("B"));
    QCOMPARE(roleOf(0), QString());
    QVERIFY(!canvas()->scene().arrows.empty());
    // Opponents stay on the board, with their ids.
    int opponents = 0;
    for (const SceneRobot &r : canvas()->scene().robots)
        opponents += r.team == SceneTeam::Opponent && r.id >= 0;
    QCOMPARE(opponents, 7);

    // Robots keep being dragged under the overlay; the overlay follows.
    EditorDriver d(mWindow.get());
    const Vec2 before = robotPosition(Team::Own, 6);
    d.drag({robotPoint(Team::Own, 6), robotPoint(Team::Own, 6) + QPoint(-50, 0)});
    QVERIFY(robotPosition(Team::Own, 6).x() < before.x() - 100);
    QVERIFY(near(*controller()->drawnPosition({Team::Own, 6}), robotPosition(Team::Own, 6)));
    QCOMPARE(roleOf(3), QStringLiteral("A"));

    // An animation frame: the shown situation, not the document's.
    Situation frame = document()->situation();
    frame.own[std::size_t(document()->indexOf(Team::Own, 4))].position = Vec2(1000, -1000);
    overlay.shown = frame;
    overlay.step = 1;
    controller()->setPlanOverlay(overlay);
    QVERIFY(near(*controller()->drawnPosition({Team::Own, 4}), Vec2(1000, -1000)));
    QVERIFY(!near(robotPosition(Team::Own, 4), Vec2(1000, -1000), 1));
    QVERIFY(canvas()->scene().subtitle.startsWith(QStringLiteral("step 1 of")));

    // Without a binding: no consistent variant, said on the board.
    overlay = PlanOverlay{plan, 0, {}, std::nullopt, std::nullopt};
    controller()->setPlanOverlay(overlay);
    QVERIFY(canvas()->scene().subtitle.contains(QStringLiteral("no consistent variant")));
    controller()->setPlanOverlay(std::nullopt);
    QCOMPARE(canvas()->scene().title, QStringLiteral("byline-cutback"));
    QVERIFY(canvas()->scene().arrows.empty());
}

void TestEditorSituation::unsavedChangesArePrompted()
{
    enterSituationMode();
    EditorDriver d(mWindow.get());
    SituationActions *actions = mWindow->situationActions();
    int asked = 0;
    QMessageBox::StandardButton answer = QMessageBox::Cancel;
    actions->setUnsavedPrompt([&](SituationDocument *) {
        ++asked;
        return answer;
    });
    const QString target = mDir->filePath(QStringLiteral("kept.situation.xml"));
    actions->setSaveNamePrompt([&](SituationDocument *) { return target; });
    // Unmodified: no question.
    d.trigger(QStringLiteral("newSituationAction"));
    QCOMPARE(asked, 0);
    SituationDocument *first = document();
    QTest::mouseMove(canvas(), robotPoint(Team::Own, 0));
    QTest::keyClick(canvas(), Qt::Key_Delete);
    QVERIFY(first->isModified());
    QVERIFY(mWindow->isWindowModified());
    // Cancel keeps the situation.
    d.trigger(QStringLiteral("newSituationAction"));
    QCOMPARE(asked, 1);
    QCOMPARE(document(), first);
    QVERIFY(!first->robot(Team::Own, 0));
    // Closing the window asks too; Cancel keeps it open.
    QVERIFY(!mWindow->close());
    QCOMPARE(asked, 2);
    QVERIFY(mWindow->isVisible());
    // Save writes it, then a new one starts.
    answer = QMessageBox::Save;
    d.trigger(QStringLiteral("newSituationAction"));
    QCOMPARE(asked, 3);
    QCOMPARE(document()->situation(), SituationDocument::kickOff());
    const SituationReadResult kept = readSituationFile(target);
    QVERIFY(kept.situation);
    QCOMPARE(kept.situation->own.size(), size_t(5));
    // Discard drops the changes.
    QTest::mouseMove(canvas(), robotPoint(Team::Own, 1));
    QTest::keyClick(canvas(), Qt::Key_Delete);
    answer = QMessageBox::Discard;
    QVERIFY(actions->open(target));
    QCOMPARE(asked, 4);
    QCOMPARE(document()->situation(), *kept.situation);
}

QTEST_MAIN(TestEditorSituation)
#include "tst_editor_situation.moc"
