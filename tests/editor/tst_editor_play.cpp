// SPDX-License-Identifier: GPL-3.0-or-later
// Playing a plan on the board: the step strip's Play button moves
// the roles and the ball along the actions as PlanTimeline::at has them,
// pauses, steps to the next step, loops, and gives the board back to
// editing on Stop, on a click, on an edit and on another page.
#include "editordriver.h"

#include "engine/execution/plantimeline.h"
#include "ui/editor/plan/boardcontroller.h"
#include "ui/editor/plan/planplayer.h"
#include "ui/editor/plan/stepstrip.h"

#include <QStandardPaths>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>

using namespace sc;
using namespace sc::test;

namespace {

/// Where the board draws role @p role now, nullopt when it does not.
std::optional<Vec2> drawnAt(const BoardController &board, const QString &role)
{
    for (const SceneRobot &r : board.scene().robots)
        if (r.role == role)
            return r.position;
    return std::nullopt;
}

} // namespace

class TestEditorPlay : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init();
    void cleanup();
    void buttonsFollowThePlan();
    void playMovesTheRolesAsTheTimeline();
    void stepForwardAndLoop();
    void editingStopsThePlayback();

private:
    QToolButton *button(const char *name) const
    {
        return mWindow->stepStrip()->findChild<QToolButton *>(QString::fromLatin1(name));
    }
    void openPlan(int plan);
    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

void TestEditorPlay::init()
{
    showTestWindow(mDir, mWindow);
    openBundledPlanbase(*mWindow, QStringLiteral("ssl-offense.planbase.xml"));
}

void TestEditorPlay::cleanup()
{
    closeTestWindow(mDir, mWindow);
}

void TestEditorPlay::openPlan(int plan)
{
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(plan));
    QCoreApplication::processEvents();
}

void TestEditorPlay::buttonsFollowThePlan()
{
    mWindow->documentManager()->setCurrentPath(ElementPath{});
    QCoreApplication::processEvents();
    QVERIFY(button("playPlanButton"));
    QVERIFY(!button("playPlanButton")->isEnabled()); // no plan, nothing to play
    // Nor a step to add or delete: the Plan menu's entries follow the strip.
    for (const char *action : {"addStepAction", "deleteStepAction"})
        QVERIFY2(!mWindow->findChild<QAction *>(QString::fromLatin1(action))->isEnabled(), action);
    openPlan(0);
    QVERIFY(mWindow->findChild<QAction *>(QStringLiteral("addStepAction"))->isEnabled());
    QVERIFY(mWindow->findChild<QAction *>(QStringLiteral("deleteStepAction"))->isEnabled());
    QVERIFY(button("playPlanButton")->isEnabled());
    QVERIFY(!button("stopPlanButton")->isEnabled());
    button("playPlanButton")->click();
    QVERIFY(mWindow->planPlayer()->isPlaying());
    QVERIFY(button("stopPlanButton")->isEnabled());
    QCOMPARE(button("playPlanButton")->text(), QStringLiteral("\u275a\u275a")); // now it pauses
    button("playPlanButton")->click();
    QVERIFY(!mWindow->planPlayer()->isPlaying());
    QVERIFY(mWindow->planPlayer()->isActive()); // paused: the board still shows the frame
    button("stopPlanButton")->click();
    QVERIFY(!mWindow->planPlayer()->isActive());
    QVERIFY(!mWindow->board()->playbackTime());
}

void TestEditorPlay::playMovesTheRolesAsTheTimeline()
{
    openPlan(0); // left-wing-cross: A dribbles to 19 in step 1
    BoardController &board = *mWindow->board();
    const Plan &plan = *board.plan();
    const PlanTimeline timeline(plan, board.field());
    const auto start = drawnAt(board, QStringLiteral("A"));
    QVERIFY(start);

    PlanPlayer &player = *mWindow->planPlayer();
    player.play();
    QTRY_VERIFY_WITH_TIMEOUT(player.time().value_or(0) > 0.4, 5000);
    player.pause();
    const double t = *player.time();
    QVERIFY(t > 0.4 && t < 1.5);
    QCOMPARE(board.playbackTime(), std::optional<double>(t));
    // A stands where the timeline has it at t, not where the page drew it.
    const PlanTimeline::State at = timeline.at(t);
    const auto &roles = timeline.roles();
    const auto index = std::find(roles.begin(), roles.end(), QStringLiteral("A")) - roles.begin();
    QVERIFY(at.roles[std::size_t(index)].position);
    const auto drawn = drawnAt(board, QStringLiteral("A"));
    QVERIFY(drawn);
    QVERIFY((*drawn - *at.roles[std::size_t(index)].position).norm() < 1);
    QVERIFY((*drawn - *start).norm() > 100);
    QVERIFY(board.scene().subtitle.startsWith(QStringLiteral("playing step")));

    // Played to the end, it stops on the last frame; Play again starts over.
    player.seek(2.9);
    player.play();
    QTRY_VERIFY_WITH_TIMEOUT(!player.isPlaying(), 5000);
    QCOMPARE(player.time(), std::optional<double>(double(plan.steps.size())));
    player.play();
    QVERIFY(*player.time() < 0.5);
    player.stop();
    QCOMPARE(drawnAt(board, QStringLiteral("A")), start); // the page again
}

void TestEditorPlay::stepForwardAndLoop()
{
    openPlan(0);
    PlanPlayer &player = *mWindow->planPlayer();
    button("nextStepButton")->click(); // the plan's start
    QCOMPARE(player.time(), std::optional<double>(0.0));
    button("nextStepButton")->click();
    QCOMPARE(player.time(), std::optional<double>(1.0));
    button("nextStepButton")->click();
    QCOMPARE(player.time(), std::optional<double>(2.0));
    button("nextStepButton")->click();
    button("nextStepButton")->click(); // no further than the end
    QCOMPARE(player.time(), std::optional<double>(3.0));
    QVERIFY(!player.isPlaying());

    button("loopPlanButton")->click();
    QVERIFY(player.loops());
    player.seek(2.8);
    player.play();
    // Past the end it starts again instead of stopping.
    QTRY_VERIFY_WITH_TIMEOUT(player.time().value_or(3) < 1, 5000);
    QVERIFY(player.isPlaying());
    player.stop();
}

void TestEditorPlay::editingStopsThePlayback()
{
    openPlan(0);
    PlanPlayer &player = *mWindow->planPlayer();
    // A click on the board: the tool edits the page, not the frame.
    player.seek(1.5);
    EditorDriver d(mWindow.get());
    QTest::mouseClick(mWindow->canvas(), Qt::LeftButton, {}, d.regionPoint(71));
    QVERIFY(!player.isActive());
    QVERIFY(!mWindow->board()->playbackTime());
    // Another page.
    player.seek(1.5);
    mWindow->documentManager()->setCurrentPath(ElementPath::ofStep(0, 1));
    QCoreApplication::processEvents();
    QVERIFY(!player.isActive());
    // An edit (undo of nothing is no edit: rename the plan instead).
    openPlan(1);
    player.seek(0.5);
    const int before = mWindow->documentManager()->currentDocument()->undoStack()->count();
    d.trigger(QStringLiteral("mirrorPlanAction"));
    QVERIFY(mWindow->documentManager()->currentDocument()->undoStack()->count() > before);
    QVERIFY(!player.isActive());
    // The menu plays too.
    d.trigger(QStringLiteral("playPlanAction"));
    QVERIFY(player.isPlaying());
    player.stop();
}

QTEST_MAIN(TestEditorPlay)
#include "tst_editor_play.moc"
