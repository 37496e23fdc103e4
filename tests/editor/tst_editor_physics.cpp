// SPDX-License-Identifier: GPL-3.0-or-later
// The Coach panel's Physics tab driven through the real window: a bundled
// planbase and situation, Play in physics with its outcome and the board
// animated, Run N with its table, Cancel, and the episodes in Live mode.
#include "situationfixture.h"

#include "engine/execution/playevent.h"
#include "ui/editor/coach/coachpanel.h"
#include "ui/editor/coach/coachsession.h"
#include "ui/editor/coach/physicspanel.h"
#include "ui/editor/coach/physicsplayer.h"
#include "ui/editor/coach/physicsrun.h"
#include "ui/editor/coach/planstatustree.h"
#include "ui/editor/live/livecontroller.h"
#include "ui/editor/live/timelinebar.h"

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTabWidget>

using namespace sc;
using namespace sc::test;

namespace {
const QString kLeftWing =
    QStringLiteral(SC_SOURCE_DIR "/planbases/situations/left-wing-attack.situation.xml");

/// Every cause name the engine has.
QStringList causeNames()
{
    QStringList names;
    for (int c = 0; c <= int(PlayCause::RateLimit); ++c)
        names << playCauseName(PlayCause(c));
    return names;
}
} // namespace

class TestEditorPhysics : public QObject, public SituationFixture
{
    Q_OBJECT
private slots:
    void init();
    void cleanup() { close(); }
    void playShowsTheOutcomeAndAnimatesTheBoard();
    void playStopsWhenTheBoardIsPressed();
    void runNFillsTheTable();
    void cancelStopsALongRun();
    void openInLiveModeShowsTheEpisodes();

private:
    CoachPanel *panel() const { return mWindow->coachPanel(); }
    PhysicsPanel *physics() const { return panel()->physics(); }
    /// Selects the first applicable plan in the Plans tab and shows the Physics tab.
    void selectApplicablePlan();
    void click(const QString &name)
    {
        auto *button = physics()->findChild<QPushButton *>(name);
        QVERIFY2(button, qPrintable(name));
        QVERIFY2(button->isEnabled(), qPrintable(name));
        button->click();
    }
};

void TestEditorPhysics::init()
{
    open();
    QCOMPARE(mWindow->openFiles({kLeftWing}), 1);
    QCOMPARE(mWindow->mode(), EditorMode::Situation);
    QVERIFY(physics());
    QVERIFY(!panel()->session()->report().assessed.empty());
}

void TestEditorPhysics::selectApplicablePlan()
{
    const CoachSession::Report &report = panel()->session()->report();
    panel()->tree()->selectPlan(report.assessed.front().applicable.plan);
    QCOMPARE(panel()->tree()->currentPlan(), report.assessed.front().applicable.plan);
    panel()->tabs()->setCurrentWidget(physics());
}

void TestEditorPhysics::playShowsTheOutcomeAndAnimatesTheBoard()
{
    // Without a selected plan it says what to do, and the board stays put.
    panel()->tree()->selectPlan(-1);
    click(QStringLiteral("physicsPlayButton"));
    QVERIFY(!physics()->player()->isActive());

    selectApplicablePlan();
    click(QStringLiteral("physicsPlayButton"));
    PhysicsPlayer *player = physics()->player();
    QVERIFY(player->isPlaying());
    QVERIFY(player->frameCount() > 10);
    const QString outcome = physics()->outcomeLabel()->text();
    const QRegularExpression pattern(
        QStringLiteral("(success|failed): (\\S+) at step \\d+, action \\d+, [0-9.]+ s"));
    const QRegularExpressionMatch m = pattern.match(outcome);
    QVERIFY2(m.hasMatch(), qPrintable(outcome));
    QVERIFY2(causeNames().contains(m.captured(2)), qPrintable(outcome));

    // The timer moves the frames on; pause holds them; step moves one.
    const int first = player->frame();
    QTRY_VERIFY(player->frame() > first);
    click(QStringLiteral("physicsPauseButton"));
    QVERIFY(!player->isPlaying());
    const int paused = player->frame();
    QTest::qWait(200);
    QCOMPARE(player->frame(), paused);
    click(QStringLiteral("physicsStepButton"));
    QCOMPARE(player->frame(), paused + 1);
    QVERIFY(physics()
                ->findChild<QLabel *>(QStringLiteral("physicsTime"))
                ->text()
                .contains(QStringLiteral(" s")));
    // The board shows the frame (with its trails), not the situation.
    QVERIFY(!canvas()->scene().circles.empty());
    QCOMPARE(canvas()->scene().circles.size(), player->sceneOf(player->frame()).circles.size());
}

void TestEditorPhysics::playStopsWhenTheBoardIsPressed()
{
    selectApplicablePlan();
    click(QStringLiteral("physicsPlayButton"));
    QVERIFY(physics()->player()->isActive());
    const Situation before = document()->situation();
    QTest::mouseClick(canvas(), Qt::LeftButton, {}, QPoint(5, 5));
    QVERIFY(!physics()->player()->isActive());
    QVERIFY(canvas()->scene().circles.empty() ||
            canvas()->scene().title != physics()->player()->sceneOf(0).title);
    QCOMPARE(document()->situation(), before);
}

void TestEditorPhysics::runNFillsTheTable()
{
    selectApplicablePlan();
    physics()->episodesBox()->setValue(5);
    QSignalSpy finished(physics(), &PhysicsPanel::runFinished);
    click(QStringLiteral("physicsRunButton"));
    QVERIFY(physics()->isRunning());
    QVERIFY(finished.wait(120000));
    auto *progress = physics()->findChild<QProgressBar *>(QStringLiteral("physicsProgress"));
    QCOMPARE(progress->value(), progress->maximum());
    QTableWidget *table = physics()->table();
    const auto &assessed = panel()->session()->report().assessed;
    QCOMPARE(table->rowCount(), int(assessed.size()));
    QCOMPARE(int(physics()->currentRun()->played().size()), 5 * int(assessed.size()));
    for (int row = 0; row < table->rowCount(); ++row) {
        const double rate =
            table->item(row, PhysicsPanel::RateColumn)->data(Qt::UserRole).toDouble();
        QVERIFY(rate >= 0 && rate <= 1);
        QTableWidgetItem *interval = table->item(row, PhysicsPanel::IntervalColumn);
        const double low = interval->data(Qt::UserRole).toDouble();
        const double high = interval->data(Qt::UserRole + 1).toDouble();
        QVERIFY(low <= rate && rate <= high && low < high);
        QVERIFY(table->item(row, PhysicsPanel::ScoreColumn)->data(Qt::UserRole).toDouble() >= 0);
        const QString causes = table->item(row, PhysicsPanel::CausesColumn)->text();
        QVERIFY2(causeNames().contains(causes.section(u' ', 0, 0)), qPrintable(causes));
    }
}

void TestEditorPhysics::cancelStopsALongRun()
{
    physics()->episodesBox()->setValue(100000);
    QSignalSpy finished(physics(), &PhysicsPanel::runFinished);
    click(QStringLiteral("physicsRunButton"));
    QSignalSpy progress(physics()->currentRun(), &PhysicsRun::progress);
    QVERIFY(progress.wait(30000));
    click(QStringLiteral("physicsCancelButton"));
    QVERIFY(finished.count() == 1 || finished.wait(30000));
    QVERIFY(physics()->currentRun()->isCancelled());
    QVERIFY(physics()->currentRun()->played().size() < 100000);
    QVERIFY(physics()->table()->rowCount() >= 1);
    QVERIFY(physics()->findChild<QPushButton *>(QStringLiteral("physicsRunButton"))->isEnabled());
}

void TestEditorPhysics::openInLiveModeShowsTheEpisodes()
{
    QVERIFY(
        !physics()->findChild<QPushButton *>(QStringLiteral("physicsOpenLiveButton"))->isEnabled());
    selectApplicablePlan();
    click(QStringLiteral("physicsPlayButton"));
    const int frames = physics()->player()->frameCount();
    click(QStringLiteral("physicsOpenLiveButton"));
    QCOMPARE(mWindow->mode(), EditorMode::Live);
    // The episode's frames, and the half second the recorder holds the last one.
    const int logged = mWindow->liveController()->timeline()->frameCount();
    QVERIFY2(logged >= frames, qPrintable(QStringLiteral("%1 < %2").arg(logged).arg(frames)));
}

QTEST_MAIN(TestEditorPhysics)
#include "tst_editor_physics.moc"
