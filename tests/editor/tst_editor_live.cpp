// SPDX-License-Identifier: GPL-3.0-or-later
// Live mode: a synthetic log opened in the Strategist and scrubbed (slider,
// steps, referee events, playback); the board and the Coach panel
// against what ssl::Replay gives for the same frame; Copy as situation; a
// game over UDP on 127.0.0.1 followed frame by frame.
#include "editordriver.h"
#include "scenario.h"
#include "syntheticgame.h"

#include "engine/io/planbasereader.h"
#include "ssl/logreader.h"
#include "ssl/logtimeline.h"
#include "ssl/replay.h"
#include "ui/editor/coach/coachcontroller.h"
#include "ui/editor/coach/coachpanel.h"
#include "ui/editor/coach/coachsession.h"
#include "ui/editor/coach/memorypanel.h"
#include "ui/editor/coach/planstatustree.h"
#include "ui/editor/documents/situationdocument.h"
#include "ui/editor/live/liveactions.h"
#include "ui/editor/live/livecontroller.h"
#include "ui/editor/live/timelinebar.h"
#include "ui/editor/situation/situationcontroller.h"
#include "ui/editor/tools/situationtool.h"

#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QSettings>
#include <QSlider>
#include <QStandardPaths>
#include <QUdpSocket>

using namespace sc;
using namespace sc::test;

namespace {

const QString kPlanbase = QStringLiteral(SC_TEST_DATA_DIR "/ssl/replay.planbase.xml");

/// What the Replay saw at one merged frame.
struct ReplayedFrame
{
    Situation situation;
    std::optional<int> command;
    bool running = false;
    std::vector<int> applicable;
    int plan = -1;
    int step = 0;
    bool waiting = false;
};

std::vector<ReplayedFrame> replayOf(const QString &log, ssl::TeamColor ours,
                                    const QString &planbase = kPlanbase)
{
    PlanbaseReadResult read = readPlanbaseFile(planbase);
    if (!read.value)
        qFatal("cannot read %s", qPrintable(kPlanbase));
    Coach coach(std::move(*read.value));
    ssl::Replay replay(coach, ours);
    QString error;
    if (!replay.open(log, &error))
        qFatal("%s", qPrintable(error));
    std::vector<ReplayedFrame> frames;
    replay.run({}, [&](const ssl::Frame &f) {
        frames.push_back({f.situation, f.referee ? std::optional(f.referee->command) : std::nullopt,
                          f.decision.running, f.decision.applicable, f.decision.plan,
                          f.decision.step, f.decision.waiting});
        return true;
    });
    return frames;
}

quint16 freePort()
{
    QUdpSocket s;
    if (!s.bind(QHostAddress::LocalHost, 0))
        qFatal("no free UDP port");
    return s.localPort();
}

/// The robots the canvas draws (not the ghosts), as a situation's lists.
std::pair<std::vector<Robot>, std::vector<Robot>> drawnRobots(const FieldScene &scene)
{
    std::vector<Robot> own, opponents;
    for (const SceneRobot &r : scene.robots)
        if (!r.ghost)
            (r.team == SceneTeam::Own ? own : opponents).push_back({r.id, r.position, 0});
    auto byId = [](const Robot &a, const Robot &b) { return a.id < b.id; };
    std::sort(own.begin(), own.end(), byId);
    std::sort(opponents.begin(), opponents.end(), byId);
    return {own, opponents};
}

} // namespace

class TestEditorLive : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void openingALogEntersLiveMode();
    void sliderScrubsToTheReplaysFrames();
    void stepsAndRefereeEvents();
    void panelShowsTheReplaysApplicablePlans();
    void panelFollowsTheReplayFrameByFrame_data();
    void panelFollowsTheReplayFrameByFrame();
    void gzipLogSeeksByReadingAgain();
    void timelineKeepsKeyframesNotFrames();
    void playbackFollowsTheLogsClock();
    void teamColourSwapsTheSides();
    void copyAsSituationMakesAnUnsavedSituation();
    void badFileGoesToTheProblems();
    void connectFollowsTheNewestFrame();
    void memoryFollowsTheOpponentTeam();

private:
    LiveController *live() const { return mWindow->liveController(); }
    TimelineBar *bar() const { return mWindow->findChild<TimelineBar *>(); }
    void openLog(const QString &log)
    {
        QCOMPARE(mWindow->openFiles({log}), 1);
        QCOMPARE(mWindow->mode(), EditorMode::Live);
    }
    /// The frame shown, the board and the panel agree with the Replay's frame.
    void checkFrame(int index, const std::vector<ReplayedFrame> &replayed)
    {
        QCOMPARE(live()->currentFrame(), index);
        QVERIFY(live()->frame());
        const ReplayedFrame &expected = replayed[std::size_t(index)];
        QCOMPARE(live()->frame()->situation, expected.situation);
        const auto [own, opponents] = drawnRobots(mWindow->canvas()->scene());
        QCOMPARE(own, expected.situation.own);
        QCOMPARE(opponents, expected.situation.opponents);
        QCOMPARE(mWindow->canvas()->scene().ball.has_value(), expected.situation.ball.has_value());
        QCOMPARE(mWindow->coach()->session()->situation(), expected.situation);
        // The panel shows what `coach replay` decided on this frame: the
        // applicable plans (none while play is stopped) and the plan under way.
        const CoachSession::Report &r = mWindow->coach()->session()->report();
        std::vector<int> applicable;
        for (const CoachSession::PlanRow &row : r.rows)
            if (row.group == CoachSession::Group::Applicable)
                applicable.push_back(row.plan);
        QCOMPARE(applicable, expected.applicable);
        QCOMPARE(r.idle.isEmpty(), expected.running && !expected.waiting);
        QCOMPARE(r.underWay, expected.plan);
        QCOMPARE(r.underWayStep, expected.step);
        const auto *underWay = mWindow->coachPanel()->findChild<QLabel *>(u"coachUnderWay"_qs);
        QVERIFY(underWay);
        QCOMPARE(!underWay->isHidden(), expected.plan >= 0);
        if (expected.plan >= 0)
            QVERIFY(underWay->text().startsWith(
                mWindow->coach()->session()->planbase().plans[std::size_t(expected.plan)].name));
    }

    QTemporaryDir mLogs;
    QString mLog;
    QString mGzipLog;
    std::vector<ReplayedFrame> mBlue;
    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

void TestEditorLive::initTestCase()
{
    // Two cycles of the script: blue's goal on +x in the first, on -x in the second.
    loggen::GameOptions options;
    options.seconds = 26;
    mLog = mLogs.filePath(QStringLiteral("game.log"));
    mGzipLog = mLogs.filePath(QStringLiteral("game.log.gz"));
    QString error;
    QVERIFY2(loggen::writeSyntheticGame(mLog, options, &error), qPrintable(error));
    QVERIFY2(loggen::writeSyntheticGame(mGzipLog, options, &error), qPrintable(error));
    mBlue = replayOf(mLog, ssl::TeamColor::Blue);
    QVERIFY(mBlue.size() > 1500); // 60 Hz for 26 s
}

void TestEditorLive::init()
{
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear(); // no dock layout remembered from an earlier run
    showTestWindow(mDir, mWindow);
    QCOMPARE(mWindow->openFiles({kPlanbase}), 1);
}

void TestEditorLive::cleanup()
{
    if (SituationDocument *d = mWindow->situationController()->document())
        d->undoStack()->setClean();
    closeTestWindow(mDir, mWindow);
}

void TestEditorLive::openingALogEntersLiveMode()
{
    auto *dock = mWindow->findChild<QDockWidget *>(QStringLiteral("timelineDock"));
    QVERIFY(dock);
    QVERIFY(!dock->isVisible());
    openLog(mLog);
    QVERIFY(dock->isVisible());
    QVERIFY(mWindow->liveActions()->modeAction()->isChecked());
    QVERIFY(mWindow->windowTitle().contains(QStringLiteral("game.log")));
    // The board takes no edits: no tool has the canvas.
    QVERIFY(!mWindow->canvas()->inputHandler());
    QCOMPARE(live()->timeline()->frameCount(), int(mBlue.size()));
    QCOMPARE(bar()->slider()->maximum(), int(mBlue.size()) - 1);
    checkFrame(0, mBlue);
    // Back to Plan mode and into Live mode again by the key: the log stays.
    QTest::keyClick(mWindow.get(), Qt::Key_L, Qt::ControlModifier);
    QCOMPARE(mWindow->mode(), EditorMode::Plan);
    QVERIFY(!dock->isVisible());
    QTest::keyClick(mWindow.get(), Qt::Key_L, Qt::ControlModifier);
    QCOMPARE(mWindow->mode(), EditorMode::Live);
    checkFrame(0, mBlue);
}

void TestEditorLive::sliderScrubsToTheReplaysFrames()
{
    openLog(mLog);
    // Forward, back within the cache, back past it to an earlier keyframe, the end.
    for (int frame : {400, 1000, 990, 120, 1200, int(mBlue.size()) - 1}) {
        bar()->slider()->setValue(frame);
        checkFrame(frame, mBlue);
        QVERIFY(bar()->timeLabel()->text().contains(u'/'));
    }
    // Dragging the handle by keys is scrubbing too.
    bar()->slider()->setFocus();
    QTest::keyClick(bar()->slider(), Qt::Key_Home);
    checkFrame(0, mBlue);
    QTest::keyClick(bar()->slider(), Qt::Key_PageUp);
    checkFrame(bar()->slider()->pageStep(), mBlue);
}

void TestEditorLive::stepsAndRefereeEvents()
{
    openLog(mLog);
    EditorDriver driver(mWindow.get());
    QVERIFY(!mWindow->liveActions()->stepBackAction()->isEnabled());
    driver.trigger(QStringLiteral("stepForwardAction"));
    checkFrame(1, mBlue);
    QTest::keyClick(mWindow.get(), Qt::Key_Period);
    checkFrame(2, mBlue);
    QTest::keyClick(mWindow.get(), Qt::Key_Comma);
    checkFrame(1, mBlue);
    // Each referee event is a frame whose command differs from the frame before.
    std::vector<int> events;
    for (std::size_t i = 2; i < mBlue.size(); ++i)
        if (mBlue[i].command && mBlue[i].command != mBlue[i - 1].command)
            events.push_back(int(i));
    QVERIFY(events.size() >= 6);
    for (int event : events) {
        driver.trigger(QStringLiteral("nextEventAction"));
        checkFrame(event, mBlue);
        QCOMPARE(bar()->refereeLabel()->text().section(u' ', 0, 0),
                 ssl::RefereeState::commandName(*mBlue[std::size_t(event)].command));
    }
    QVERIFY(!mWindow->liveActions()->nextEventAction()->isEnabled());
    driver.trigger(QStringLiteral("previousEventAction"));
    checkFrame(events[events.size() - 2], mBlue);
}

void TestEditorLive::panelFollowsTheReplayFrameByFrame_data()
{
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<bool>("noisy");
    QTest::addColumn<double>("seconds"); // 0: the scenario's own
    for (const char *s : {"scripted-goal", "scripted-intercept", "startup"})
        QTest::newRow(s) << QString::fromLatin1(s) << false << 0.0;
    QTest::newRow("scripted-goal, noisy vision") << QStringLiteral("scripted-goal") << true << 0.0;
    // One pick, its step timeout at 11.5 s, the next pick.
    QTest::newRow("frozen-chance, 13 s") << QStringLiteral("frozen-chance") << false << 13.0;
}

void TestEditorLive::panelFollowsTheReplayFrameByFrame()
{
    // Every frame of a generated game: the board and the Coach panel show
    // what `coach replay` decided (the applicable plans, the plan under way
    // and its step, idle while play is stopped).
    QFETCH(QString, scenario);
    QFETCH(bool, noisy);
    QFETCH(double, seconds);
    const QString offense = QStringLiteral(SC_SOURCE_DIR "/planbases/ssl-offense.planbase.xml");
    const QString log = mLogs.filePath(QStringLiteral("%1-%2.log").arg(scenario).arg(noisy));
    loggen::ScenarioOptions options;
    options.seconds = seconds;
    if (noisy)
        options.noise = loggen::VisionNoise::realistic();
    QString error;
    QVERIFY2(loggen::writeScenario(scenario, log, options, &error), qPrintable(error));
    const std::vector<ReplayedFrame> replayed = replayOf(log, ssl::TeamColor::Blue, offense);
    QCOMPARE(mWindow->openFiles({offense}), 1);
    openLog(log);
    QCOMPARE(live()->timeline()->frameCount(), int(replayed.size()));
    int underWay = 0;
    for (int i = 0; i < int(replayed.size()); ++i) {
        live()->seek(i);
        checkFrame(i, replayed);
        if (QTest::currentTestFailed())
            return;
        underWay += replayed[std::size_t(i)].plan >= 0;
    }
    QVERIFY(underWay > 60); // the plan runs for seconds, not a frame
}

void TestEditorLive::panelShowsTheReplaysApplicablePlans()
{
    openLog(mLog);
    // Frames in running play, where the Replay's Coach found plans and where it found none.
    int some = -1, none = -1;
    for (std::size_t i = 0; i < mBlue.size(); ++i) {
        if (!mBlue[i].running)
            continue;
        (mBlue[i].applicable.empty() ? none : some) = int(i);
    }
    QVERIFY(some >= 0 && none >= 0);
    for (int frame : {some, none}) {
        live()->seek(frame);
        checkFrame(frame, mBlue);
        std::vector<int> applicable;
        for (const CoachSession::PlanRow &row : mWindow->coach()->session()->report().rows)
            if (row.group == CoachSession::Group::Applicable)
                applicable.push_back(row.plan);
        QCOMPARE(applicable, mBlue[std::size_t(frame)].applicable);
        QTreeWidgetItem *group =
            mWindow->coachPanel()->tree()->groupItem(CoachSession::Group::Applicable);
        QCOMPARE(group ? group->childCount() : 0, int(applicable.size()));
    }
    // Out of Live mode the panel is the edited situation's again.
    mWindow->setMode(EditorMode::Situation);
    QCOMPARE(mWindow->coach()->session()->situation(),
             mWindow->situationController()->document()->situation());
}

void TestEditorLive::gzipLogSeeksByReadingAgain()
{
    // File > Open log... from Plan mode.
    mWindow->liveActions()->setOpenLogPrompt([this] { return mGzipLog; });
    EditorDriver(mWindow.get()).trigger(QStringLiteral("openLogAction"));
    QCOMPARE(mWindow->mode(), EditorMode::Live);
    QCOMPARE(live()->timeline()->frameCount(), int(mBlue.size()));
    for (int frame : {1300, 50, 700, 699, 698})
        live()->seek(frame), checkFrame(frame, mBlue);
}

void TestEditorLive::timelineKeepsKeyframesNotFrames()
{
    ssl::LogTimeline timeline(ssl::TeamColor::Blue);
    QString error;
    PlanbaseReadResult read = readPlanbaseFile(kPlanbase);
    QVERIFY(read.value);
    Coach coach(std::move(*read.value));
    QVERIFY(timeline.open(mLog, &error, &coach));
    // The decisions kept are the changes only, far fewer than the frames.
    QVERIFY(timeline.decisionChanges() > 10);
    QVERIFY(timeline.decisionChanges() < timeline.frameCount() / 20);
    const int frames = timeline.frameCount();
    const int every = ssl::LogTimeline::kKeyframeEvery;
    QCOMPARE(timeline.keyframeCount(), (frames + every - 1) / every);
    // Forward frame by frame: one reading, never restarted.
    for (int i = 0; i < 2 * every + 5; ++i)
        QCOMPARE(timeline.frame(i)->situation, mBlue[std::size_t(i)].situation);
    QCOMPARE(timeline.restarts(), 1);
    // Back within the cache: no reading at all; past it: from the keyframe before.
    QCOMPARE(timeline.frame(every + 10)->situation, mBlue[std::size_t(every + 10)].situation);
    QCOMPARE(timeline.restarts(), 1);
    QCOMPARE(timeline.frame(3)->situation, mBlue[3].situation);
    QCOMPARE(timeline.restarts(), 2);
    QVERIFY(!timeline.frame(frames));
    QVERIFY(!timeline.frame(-1));
    QCOMPARE(timeline.frameAt(timeline.time(500)), 500);
    QCOMPARE(timeline.frameAt(-1), 0);
    QCOMPARE(timeline.frameAt(1e9), frames - 1);
}

void TestEditorLive::playbackFollowsTheLogsClock()
{
    openLog(mLog);
    live()->seek(100);
    const double t0 = live()->frame()->t;
    live()->advance(1.0);
    QCOMPARE(live()->currentFrame(), live()->timeline()->frameAt(t0 + 1.0));
    QVERIFY(std::abs(live()->frame()->t - (t0 + 1.0)) < 0.02);
    // Ticks shorter than a frame add up.
    const int before = live()->currentFrame();
    for (int i = 0; i < 10; ++i)
        live()->advance(0.005);
    QCOMPARE(live()->currentFrame(), live()->timeline()->frameAt(t0 + 1.05));
    QVERIFY(live()->currentFrame() > before);
    // The play button runs the QTimer; the end of the log stops it.
    EditorDriver driver(mWindow.get());
    driver.trigger(QStringLiteral("playAction"));
    QVERIFY(live()->isPlaying());
    QVERIFY(mWindow->liveActions()->playAction()->isChecked());
    live()->advance(1e6);
    QCOMPARE(live()->currentFrame(), live()->timeline()->frameCount() - 1);
    QVERIFY(!live()->isPlaying());
    QVERIFY(!mWindow->liveActions()->playAction()->isChecked());
}

void TestEditorLive::teamColourSwapsTheSides()
{
    openLog(mLog);
    live()->seek(300);
    const double t = live()->frame()->t;
    QComboBox *team = bar()->teamBox();
    team->setCurrentIndex(team->findData(int(ssl::TeamColor::Yellow)));
    emit team->activated(team->currentIndex());
    QCOMPARE(live()->team(), ssl::TeamColor::Yellow);
    // The same moment, from yellow's side: the Replay for yellow.
    const std::vector<ReplayedFrame> yellow = replayOf(mLog, ssl::TeamColor::Yellow);
    QCOMPARE(live()->frame()->t, t);
    checkFrame(300, yellow);
    QCOMPARE(live()->frame()->situation.own.size(), mBlue[300].situation.opponents.size());
}

// In Live mode the Coach's memory is the opponent team's, by
// the name the referee gives it.
void TestEditorLive::memoryFollowsTheOpponentTeam()
{
    MemoryPanel *memory = mWindow->coachPanel()->memoryPanel();
    memory->setDirectory(mDir->filePath(QStringLiteral("memories")));
    openLog(mLog);
    live()->seek(300);
    QVERIFY(live()->frame() && live()->frame()->referee);
    QCOMPARE(memory->opponentBox()->currentText(), QStringLiteral("Synthetic Yellow"));
    QComboBox *team = bar()->teamBox();
    team->setCurrentIndex(team->findData(int(ssl::TeamColor::Yellow)));
    emit team->activated(team->currentIndex());
    QCOMPARE(memory->opponentBox()->currentText(), QStringLiteral("Synthetic Blue"));
}

void TestEditorLive::copyAsSituationMakesAnUnsavedSituation()
{
    openLog(mLog);
    live()->seek(240);
    EditorDriver driver(mWindow.get());
    driver.trigger(QStringLiteral("copyAsSituationAction"));
    QCOMPARE(mWindow->mode(), EditorMode::Situation);
    SituationDocument *document = mWindow->situationController()->document();
    QVERIFY(document);
    QCOMPARE(document->situation(), mBlue[240].situation);
    QVERIFY(document->isModified());
    QVERIFY(mWindow->isWindowModified());
    // Editable: the situation tool has the canvas, and the frame stays in Live mode.
    QCOMPARE(mWindow->canvas()->inputHandler(), mWindow->situationController()->tool());
    mWindow->setMode(EditorMode::Live);
    QCOMPARE(live()->currentFrame(), 240);
}

void TestEditorLive::badFileGoesToTheProblems()
{
    const QString bad = mDir->filePath(QStringLiteral("not.log"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("not a log file at all");
    f.close();
    QCOMPARE(mWindow->openFiles({bad}), 0);
    QCOMPARE(mWindow->mode(), EditorMode::Plan);
    QVERIFY(!live()->timeline());
    QVERIFY(mWindow->findChild<QDockWidget *>(QStringLiteral("problemsDock"))->isVisible());
}

void TestEditorLive::connectFollowsTheNewestFrame()
{
    const quint16 vision = freePort();
    const quint16 referee = freePort();
    // The dialog offers the league's addresses; here the prompt answers unicast ones.
    QCOMPARE(LiveActions::defaultEndpoints().vision.toString(), QStringLiteral("224.5.23.2:10006"));
    QCOMPARE(LiveActions::defaultEndpoints().referee.toString(),
             QStringLiteral("224.5.23.1:10003"));
    mWindow->liveActions()->setConnectPrompt([&] {
        return LiveActions::Endpoints{{QHostAddress::LocalHost, vision},
                                      {QHostAddress::LocalHost, referee}};
    });
    mWindow->setMode(EditorMode::Live);
    EditorDriver(mWindow.get()).trigger(QStringLiteral("connectAction"));
    QVERIFY(live()->isConnected());
    QVERIFY(!live()->frame());
    QVERIFY(!bar()->slider()->isEnabled());
    // The log's first records, as a game would send them, each read before the next.
    ssl::LogReader reader;
    QString error;
    QVERIFY(reader.open(mLog, &error));
    QUdpSocket socket;
    ssl::LogRecord r;
    int merged = 0;
    while (merged < 90 && reader.next(r)) {
        const bool isVision = r.type == int(ssl::LogMessageType::Vision2014);
        socket.writeDatagram(r.payload, QHostAddress::LocalHost, isVision ? vision : referee);
        const std::int64_t before =
            live()->liveSession()->counts().visionFrames + live()->liveSession()->counts().referee;
        QTRY_COMPARE(live()->liveSession()->counts().visionFrames +
                         live()->liveSession()->counts().referee,
                     before + 1);
        merged = int(live()->liveSession()->counts().mergedFrames);
    }
    QTRY_VERIFY(live()->frame() && live()->frame()->index == merged - 1);
    const ReplayedFrame &expected = mBlue[std::size_t(merged - 1)];
    QCOMPARE(live()->frame()->situation, expected.situation);
    QCOMPARE(drawnRobots(mWindow->canvas()->scene()).first, expected.situation.own);
    QCOMPARE(mWindow->coach()->session()->situation(), expected.situation);
    QVERIFY(mWindow->windowTitle().contains(QString::number(vision)));
    mWindow->liveActions()->disconnectAction()->trigger();
    QVERIFY(!live()->isConnected());
}

QTEST_MAIN(TestEditorLive)
#include "tst_editor_live.moc"
