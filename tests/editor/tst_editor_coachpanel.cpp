// SPDX-License-Identifier: GPL-3.0-or-later
// The Coach panel ("what would the Coach pick here, and why?") driven
// through the real window: robots dragged with the mouse, rows clicked,
// buttons pressed; every number checked against the engine's own.
#include "editordriver.h"
#include "snapshotcompare.h"

#include "engine/execution/plantimeline.h"
#include "engine/execution/simulator.h"
#include "engine/io/memoryfilename.h"
#include "engine/io/memoryio.h"
#include "engine/model/opponentprofile.h"
#include "ui/editor/coach/certaintychart.h"
#include "ui/editor/coach/coachmaptab.h"
#include "ui/editor/coach/coachpanel.h"
#include "ui/editor/coach/coachsession.h"
#include "ui/editor/coach/executionpanel.h"
#include "ui/editor/coach/learningchart.h"
#include "ui/editor/coach/learningpanel.h"
#include "ui/editor/coach/learningrun.h"
#include "ui/editor/coach/memorypanel.h"
#include "ui/editor/coach/planestimateview.h"
#include "ui/editor/coach/planstatustree.h"
#include "ui/editor/coach/selectionoptionsrow.h"
#include "ui/editor/documents/plancommands.h"
#include "ui/editor/documents/situationcommands.h"
#include "ui/editor/documents/situationdocument.h"
#include "ui/editor/plan/inspector.h"
#include "ui/editor/plan/planedit.h"
#include "ui/editor/situation/situationcontroller.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLayout>
#include <QMessageBox>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTabWidget>
#include <QTemporaryDir>

using namespace sc;
using namespace sc::test;

namespace {
const QString kFig6 = QStringLiteral(SC_SOURCE_DIR "/planbases/paper-fig6.planbase.xml");
const QString kFig6Situation =
    QStringLiteral(SC_SOURCE_DIR "/planbases/situations/paper-fig6.situation.xml");
const QString kWeakKeeper =
    QStringLiteral(SC_SOURCE_DIR "/planbases/opponents/weak-keeper.opponent.xml");

OpponentProfile weakKeeper()
{
    return *readOpponentFile(kWeakKeeper).value;
}
} // namespace

class TestCoachPanel : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear(); // no remembered dock layout
    }
    void init();
    void cleanup();
    void dragOutOfTheRegionsAndBack();
    void fig6ByClicks();
    void pickShowsTheNumberAndTheIntervals();
    void selectedPlanIsDrawnWithItsBinding();
    void executionPlaysOnTheField();
    void opponentDecidesLikeTheEngine();
    void runEpisodesLearnsLikeSimulate();
    void memoryPerOpponentSaveLoadReset();
    void saveKeepsWhatCoachLearnCounted();
    void memoryFollowsTheOpponentAndIsSavedAsItLearns();
    void quittingWithAnUnsavedMemoryAsks();
    void tabsSayTheChosenOpponent();
    void certaintyOfARecord();
    void coachMapOnTheField();
    void learningCurvesCancelAndMatchSimulate();
    void thompsonShowsSampledEstimates();
    void adaptivePresetAndFactors();
    void estimateWhileEditing();
    void invalidPlanbaseIsSaidNotCrashed();
    void sortingAndTheBallCarrierLine();
    void exhaustedBudgetIsShown();
    void staleStepPathShowsThePlan();
    void panelAndMapSnapshots();
    void narrowDockShowsTheEssentialsWithoutScrolling();
    void wideDockShowsTheDetailColumns();

private:
    CoachPanel *panel() const { return mWindow->coachPanel(); }
    CoachSession *session() const { return panel()->session(); }
    PlanStatusTree *tree() const { return panel()->tree(); }
    FieldCanvas *canvas() const { return mWindow->canvas(); }
    SituationController *situations() const { return mWindow->situationController(); }
    QPoint robotPoint(int id) const;
    QPoint regionPoint(int region) const;
    void clickPlanRow(const QString &name);
    void clickButton(const QString &objectName);
    QString probabilityShown(const QString &plan) const;
    /// Raises the Coach dock at @p width pixels wide.
    void showCoachDock(int width);
    int planIndex(const QString &name) const { return session()->planbase().indexOfPlan(name); }

    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

void TestCoachPanel::init()
{
    QSettings().clear();
    mDir = std::make_unique<QTemporaryDir>();
    qputenv("SC_MEMORY_DIR", mDir->filePath(QStringLiteral("memories")).toUtf8());
    mWindow = std::make_unique<MainWindow>(nullptr, mDir->filePath(QStringLiteral("recovery")));
    mWindow->resize(1500, 950);
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
    QCOMPARE(mWindow->openFiles({kFig6, kFig6Situation}), 2);
    QCOMPARE(mWindow->mode(), EditorMode::Situation);
    panel()->memoryPanel()->setDirectory(mDir->filePath(QStringLiteral("memories")));
    panel()->tabs()->setCurrentIndex(0);
    QCoreApplication::processEvents();
}

void TestCoachPanel::cleanup()
{
    // Leave without the unsaved-changes prompts.
    if (mWindow && situations()->document())
        situations()->document()->undoStack()->setClean();
    if (mWindow)
        for (int i = 0; i < mWindow->documentManager()->documentCount(); ++i)
            mWindow->documentManager()->document(i)->undoStack()->setClean();
    mWindow.reset();
    mDir.reset();
}

QPoint TestCoachPanel::robotPoint(int id) const
{
    const std::optional<Vec2> p = situations()->drawnPosition(RobotRef{Team::Own, id});
    return p ? canvas()->fieldToWidget(*p).toPoint() : QPoint(-1, -1);
}

QPoint TestCoachPanel::regionPoint(int region) const
{
    return canvas()->fieldToWidget(situations()->field().regionCenter(region)).toPoint();
}

void TestCoachPanel::clickPlanRow(const QString &name)
{
    QTreeWidgetItem *item = tree()->planItem(planIndex(name));
    QVERIFY(item);
    tree()->scrollToItem(item);
    const QRect rect = tree()->visualItemRect(item);
    QVERIFY(rect.isValid());
    QTest::mouseClick(tree()->viewport(), Qt::LeftButton, {}, rect.center());
    QCOMPARE(tree()->currentPlan(), planIndex(name));
}

void TestCoachPanel::clickButton(const QString &objectName)
{
    auto *button = panel()->findChild<QPushButton *>(objectName);
    QVERIFY2(button, qPrintable(objectName));
    QVERIFY2(button->isEnabled(), qPrintable(objectName + QStringLiteral(" is disabled")));
    QTest::mouseClick(button, Qt::LeftButton);
}

QString TestCoachPanel::probabilityShown(const QString &plan) const
{
    QTreeWidgetItem *item = tree()->planItem(planIndex(plan));
    return item ? item->text(PlanStatusTree::ProbabilityColumn) : QString();
}

void TestCoachPanel::dragOutOfTheRegionsAndBack()
{
    // Raising the panel never has to widen its dock (which would move the board).
    QVERIFY2(panel()->minimumSizeHint().width() <= 330,
             qPrintable(QString::number(panel()->minimumSizeHint().width())));
    QTreeWidgetItem *applicable = tree()->groupItem(CoachSession::Group::Applicable);
    QTreeWidgetItem *notConsistent = tree()->groupItem(CoachSession::Group::NotConsistent);
    QTreeWidgetItem *a = tree()->planItem(planIndex(QStringLiteral("A")));
    QCOMPARE(a->parent(), applicable);
    const QString binding = a->text(PlanStatusTree::BindingColumn);
    QCOMPARE(binding, QStringLiteral("A\u21922  B\u21923"));

    // Drag the striker (robot 3, region 39) up to region 19: out of B's regions.
    QSignalSpy refreshed(session(), &CoachSession::reportChanged);
    const QRect board = canvas()->geometry();
    const QPoint from = robotPoint(3);
    const QPoint to = regionPoint(19);
    QTest::mouseMove(canvas(), from);
    QTest::mousePress(canvas(), Qt::LeftButton, {}, from);
    QTest::mouseMove(canvas(), (from * 3 + to) / 4);
    QTest::mouseMove(canvas(), (from + to) / 2);
    // Live: the panel follows the drag before the button is released.
    QVERIFY(refreshed.count() >= 2);
    QTest::mouseMove(canvas(), to);
    QCOMPARE(a->parent(), notConsistent);
    QTest::mouseRelease(canvas(), Qt::LeftButton, {}, to);
    QCoreApplication::processEvents();
    // The panel's changing texts never move the board under the pointer.
    QCOMPARE(canvas()->geometry(), board);
    QCOMPARE(a->parent(), notConsistent);
    QCOMPARE(tree()->planItem(planIndex(QStringLiteral("B")))->parent(), notConsistent);
    QCOMPARE(a->childCount(), 1);
    QCOMPARE(a->child(0)->text(0),
             QStringLiteral("variant 1: no robot for role B in regions 38 39 48 49"));
    QCOMPARE(notConsistent->text(0), QStringLiteral("Possibly applicable, not consistent (2)"));

    // And back: applicable again, with the same binding.
    QTest::mouseMove(canvas(), to);
    QTest::mousePress(canvas(), Qt::LeftButton, {}, to);
    QTest::mouseMove(canvas(), (from + to) / 2);
    QTest::mouseMove(canvas(), regionPoint(39));
    QTest::mouseRelease(canvas(), Qt::LeftButton, {}, regionPoint(39));
    QCOMPARE(a->parent(), applicable);
    QCOMPARE(a->text(PlanStatusTree::BindingColumn), binding);
    QCOMPARE(a->childCount(), 0);
}

void TestCoachPanel::fig6ByClicks()
{
    // A priori: A 1/3, B 2/3.
    QCOMPARE(probabilityShown(QStringLiteral("A")), QStringLiteral("0.333"));
    QCOMPARE(probabilityShown(QStringLiteral("B")), QStringLiteral("0.667"));
    // B is executed and fails while passing: step 1, action 1.
    clickPlanRow(QStringLiteral("B"));
    clickButton(QStringLiteral("executeButton"));
    panel()->execution()->failedStepBox()->setValue(1);
    panel()->execution()->failedActionBox()->setValue(1);
    clickButton(QStringLiteral("failedButton"));
    QCOMPARE(probabilityShown(QStringLiteral("A")), QStringLiteral("0.429"));
    QCOMPARE(probabilityShown(QStringLiteral("B")), QStringLiteral("0.571"));
    // A is executed and succeeds.
    clickPlanRow(QStringLiteral("A"));
    clickButton(QStringLiteral("executeButton"));
    clickButton(QStringLiteral("successButton"));
    QCOMPARE(probabilityShown(QStringLiteral("A")), QStringLiteral("0.571"));
    QCOMPARE(probabilityShown(QStringLiteral("B")), QStringLiteral("0.429"));
    // The records behind it, as the experts keep them.
    const CoachMemory &m = session()->memory();
    QCOMPARE(m.record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{1, 1}));
    QCOMPARE(m.record(QStringLiteral("standard"), QStringLiteral("B")), (Record{0, 1}));
    QCOMPARE(m.record(QStringLiteral("standard"), QStringLiteral("A")), (Record{1, 0}));
}

void TestCoachPanel::pickShowsTheNumberAndTheIntervals()
{
    panel()->execution()->seedBox()->setValue(7);
    clickButton(QStringLiteral("pickButton"));
    // The same draw as `coach pick --seed 7`.
    Rng rng(7);
    const double u = rng.uniform();
    const int expected =
        u < 1.0 / 3 ? planIndex(QStringLiteral("A")) : planIndex(QStringLiteral("B"));
    const QString text = panel()->execution()->pickLabel()->text();
    QVERIFY2(text.contains(QStringLiteral("u = %1").arg(u, 0, 'f', 4)), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("A [0.000, 0.333)")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("B [0.333, 1.000)")), qPrintable(text));
    QCOMPARE(tree()->currentPlan(), expected);
    QCOMPARE(panel()->execution()->seedBox()->value(), 8); // the next pick draws anew
}

void TestCoachPanel::selectedPlanIsDrawnWithItsBinding()
{
    clickPlanRow(QStringLiteral("A"));
    const auto &overlay = situations()->planOverlay();
    QVERIFY(overlay);
    QCOMPARE(overlay->plan, planIndex(QStringLiteral("A")));
    QCOMPARE(overlay->binding, (Binding{{QStringLiteral("A"), 2}, {QStringLiteral("B"), 3}}));
    // Role letters on the bound robots, the plan's arrows from them.
    const FieldScene &scene = canvas()->scene();
    bool letterOnRobot3 = false;
    for (const SceneRobot &r : scene.robots)
        letterOnRobot3 |= r.id == 3 && r.role == QStringLiteral("B");
    QVERIFY(letterOnRobot3);
    QCOMPARE(scene.arrows.size(), std::size_t(3));
    const Vec2 robot2 = situations()->document()->robot(Team::Own, 2)->position;
    QVERIFY((scene.arrows.front().from - robot2).norm() < 1e-6);
}

void TestCoachPanel::executionPlaysOnTheField()
{
    panel()->execution()->setSecondsPerStep(0.2);
    clickPlanRow(QStringLiteral("A"));
    QSignalSpy time(panel()->execution(), &ExecutionPanel::playbackTime);
    clickButton(QStringLiteral("executeButton"));
    // The robots move: the ball carrier dribbles away from where it stood.
    const Vec2 start = situations()->document()->robot(Team::Own, 2)->position;
    QTRY_VERIFY(situations()->planOverlay() && situations()->planOverlay()->time &&
                *situations()->planOverlay()->time > 0.5);
    bool moved = false;
    for (const SceneRobot &r : canvas()->scene().robots)
        moved |= r.id == 2 && (r.position - start).norm() > 100;
    QVERIFY(moved);
    QTRY_VERIFY(
        panel()->execution()->statusLabel()->text().startsWith(QStringLiteral("Step 3 of 3")));
    QVERIFY(time.count() > 3);
    // The document itself never moved: playback is a view.
    QCOMPARE(situations()->document()->robot(Team::Own, 2)->position, start);
}

void TestCoachPanel::opponentDecidesLikeTheEngine()
{
    QVERIFY(panel()->selectProfile(kWeakKeeper));
    clickPlanRow(QStringLiteral("A"));
    panel()->execution()->seedBox()->setValue(100);
    for (int i = 0; i < 12; ++i)
        clickButton(QStringLiteral("decideButton"));
    // The engine, on its own, with the same seeds.
    Coach coach(session()->planbase());
    const Situation s = situations()->document()->situation();
    const Simulator sim(coach, s, weakKeeper());
    for (std::uint64_t seed = 100; seed < 112; ++seed) {
        Rng rng(seed);
        coach.learn(planIndex(QStringLiteral("A")), sim.play(0, rng));
    }
    QCOMPARE(session()->memory(), coach.memory());
}

void TestCoachPanel::runEpisodesLearnsLikeSimulate()
{
    QVERIFY(panel()->selectProfile(kWeakKeeper));
    panel()->execution()->seedBox()->setValue(5);
    panel()->execution()->episodesBox()->setValue(60);
    clickButton(QStringLiteral("runEpisodesButton"));
    Coach coach(session()->planbase());
    Simulator sim(coach, situations()->document()->situation(), weakKeeper());
    sim.run(SimulationPolicy::Coach, 60, 5);
    QCOMPARE(session()->memory(), coach.memory());
    QVERIFY(!session()->memory().isEmpty());
}

void TestCoachPanel::memoryPerOpponentSaveLoadReset()
{
    MemoryPanel *memory = panel()->memoryPanel();
    // The file's line shows once there is a file to name, not as a gap before.
    auto *fileLine = memory->findChild<QLabel *>(QStringLiteral("memoryFileLabel"));
    QVERIFY(fileLine);
    QVERIFY(fileLine->isHidden());
    QVERIFY(memory->selectOpponent(QStringLiteral("Tigers Mannheim")));
    QVERIFY(!fileLine->isHidden());
    session()->learn(planIndex(QStringLiteral("B")), Outcome::failed(1, 1));
    QVERIFY(memory->save());
    const QString file = memory->fileFor(QStringLiteral("Tigers Mannheim"));
    // The file coach live --memory-dir keeps for that name.
    QCOMPARE(QFileInfo(file).fileName(), memoryFileNameForTeam(QStringLiteral("Tigers Mannheim")));
    const MemoryReadResult saved = readMemoryFile(file);
    QVERIFY(saved.value);
    QCOMPARE(*saved.value, session()->memory());
    QCOMPARE(memory->table()->rowCount(), 2); // pass/pass and standard/B
    // Another opponent has a memory of its own.
    QVERIFY(memory->selectOpponent(QStringLiteral("ER-Force")));
    QVERIFY(session()->memory().isEmpty());
    QCOMPARE(probabilityShown(QStringLiteral("B")), QStringLiteral("0.667"));
    QVERIFY(memory->selectOpponent(QStringLiteral("Tigers Mannheim")));
    QCOMPARE(probabilityShown(QStringLiteral("B")), QStringLiteral("0.571"));
    QTest::mouseClick(memory->findChild<QPushButton *>(QStringLiteral("resetMemoryButton")),
                      Qt::LeftButton);
    QVERIFY(session()->memory().isEmpty());
    QCOMPARE(memory->table()->rowCount(), 0);
    // The file keeps what was saved until the next save.
    QCOMPARE(*readMemoryFile(file).value, *saved.value);
}

void TestCoachPanel::saveKeepsWhatCoachLearnCounted()
{
    MemoryPanel *memory = panel()->memoryPanel();
    QVERIFY(memory->selectOpponent(QStringLiteral("ER-Force")));
    session()->learn(planIndex(QStringLiteral("B")), Outcome::failed(1, 1));
    QVERIFY(memory->save());
    const QString file = memory->fileFor(QStringLiteral("ER-Force"));
    // While the Strategist is open, coach learn counts three successes of A.
    for (int i = 0; i < 3; ++i) {
        QProcess learn;
        learn.start(QStringLiteral(COACH_BINARY),
                    {QStringLiteral("learn"), file, QStringLiteral("--planbase"), kFig6,
                     QStringLiteral("--plan"), QStringLiteral("A"), QStringLiteral("--outcome"),
                     QStringLiteral("success")});
        QVERIFY(learn.waitForFinished(20000));
        QCOMPARE(learn.exitCode(), 0);
    }
    session()->learn(planIndex(QStringLiteral("B")), Outcome::failed(1, 1));
    QTest::mouseClick(memory->findChild<QPushButton *>(QStringLiteral("saveMemoryButton")),
                      Qt::LeftButton);
    const CoachMemory saved = *readMemoryFile(file).value;
    QCOMPARE(saved.record(QStringLiteral("standard"), QStringLiteral("A")), (Record{3, 0}));
    QCOMPARE(saved.record(QStringLiteral("standard"), QStringLiteral("B")), (Record{0, 2}));
    // The Coach now knows what coach learn counted too.
    QCOMPARE(session()->memory(), saved);
}

// What the Coach learnt was thrown away on quit. Choosing a
// profile loads that opponent's memory, each outcome learnt is in its file
// at once, and another opponent has a file of its own.
void TestCoachPanel::memoryFollowsTheOpponentAndIsSavedAsItLearns()
{
    MemoryPanel *memory = panel()->memoryPanel();
    auto *profiles = panel()->profileBox();
    const int weak = profiles->findData(QFileInfo(kWeakKeeper).absoluteFilePath());
    QVERIFY(weak >= 0);
    profiles->setCurrentIndex(weak);
    emit profiles->activated(weak); // as a click on the item
    QCOMPARE(memory->opponentBox()->currentText(), QStringLiteral("weak-keeper"));
    const QString file = memory->fileFor(QStringLiteral("weak-keeper"));
    auto *fileLine = memory->findChild<QLabel *>(QStringLiteral("memoryFileLabel"));
    QVERIFY2(fileLine->text().contains(file), qPrintable(fileLine->text()));
    clickPlanRow(QStringLiteral("B"));
    clickButton(QStringLiteral("successButton"));
    QVERIFY(QFileInfo::exists(file));
    QCOMPARE(readMemoryFile(file).value->record(QStringLiteral("standard"), QStringLiteral("B")),
             (Record{1, 0}));
    QVERIFY(!session()->isMemoryModified());
    QVERIFY2(fileLine->text().contains(file), qPrintable(fileLine->text()));
    // Another opponent: its own file, its own (empty) memory.
    const QString other =
        QStringLiteral(SC_SOURCE_DIR "/planbases/opponents/high-press.opponent.xml");
    QVERIFY(panel()->selectProfile(other));
    QCOMPARE(memory->opponentBox()->currentText(), QStringLiteral("high-press"));
    QVERIFY(session()->memory().isEmpty());
    clickPlanRow(QStringLiteral("A"));
    clickButton(QStringLiteral("failedButton"));
    const QString otherFile = memory->fileFor(QStringLiteral("high-press"));
    QVERIFY(otherFile != file);
    QCOMPARE(
        readMemoryFile(otherFile).value->record(QStringLiteral("standard"), QStringLiteral("A")),
        (Record{0, 1}));
    // The first file kept its own counts.
    QCOMPARE(readMemoryFile(file).value->record(QStringLiteral("standard"), QStringLiteral("A")),
             (Record{}));
    // Back to the first opponent: what it learnt is there.
    QVERIFY(panel()->selectProfile(kWeakKeeper));
    QCOMPARE(session()->memory().record(QStringLiteral("standard"), QStringLiteral("B")),
             (Record{1, 0}));
}

// Learnt with no opponent to name a file: Ctrl+Q asks, and Save writes it.
void TestCoachPanel::quittingWithAnUnsavedMemoryAsks()
{
    MemoryPanel *memory = panel()->memoryPanel();
    clickPlanRow(QStringLiteral("B"));
    clickButton(QStringLiteral("successButton"));
    QVERIFY(session()->isMemoryModified());
    int asked = 0;
    memory->setUnsavedPrompt([&](const QString &) {
        ++asked;
        return asked == 1 ? QMessageBox::Cancel : QMessageBox::Save;
    });
    QVERIFY(!mWindow->close()); // cancelled: the window stays
    QCOMPARE(asked, 1);
    QVERIFY(mWindow->isVisible());
    QVERIFY(mWindow->close());
    QCOMPARE(asked, 2);
    const MemoryReadResult saved = readMemoryFile(memory->fileFor(QStringLiteral("default")));
    QVERIFY(saved.value);
    QCOMPARE(saved.value->record(QStringLiteral("standard"), QStringLiteral("B")), (Record{1, 0}));
}

// With a profile chosen the Learning tab still said "Choose an
// opponent profile", and the Memory tab's opponent stayed empty.
void TestCoachPanel::tabsSayTheChosenOpponent()
{
    QLabel *status = panel()->learning()->statusLabel();
    QVERIFY(status->text().startsWith(QStringLiteral("Choose an opponent profile")));
    auto *profiles = panel()->profileBox();
    const int weak = profiles->findData(QFileInfo(kWeakKeeper).absoluteFilePath());
    QVERIFY(weak >= 0);
    profiles->setCurrentIndex(weak);
    emit profiles->activated(weak);
    QVERIFY2(!status->text().contains(QStringLiteral("Choose an opponent")),
             qPrintable(status->text()));
    QVERIFY2(status->text().contains(QStringLiteral("weak-keeper")), qPrintable(status->text()));
    QCOMPARE(panel()->memoryPanel()->opponentBox()->currentText(), QStringLiteral("weak-keeper"));
    // None again: the Learning tab asks for one.
    profiles->setCurrentIndex(0);
    emit profiles->activated(0);
    QVERIFY(status->text().startsWith(QStringLiteral("Choose an opponent profile")));
}

void TestCoachPanel::certaintyOfARecord()
{
    session()->learn(planIndex(QStringLiteral("A")), Outcome::success());
    session()->learn(planIndex(QStringLiteral("A")), Outcome::success());
    MemoryPanel *memory = panel()->memoryPanel();
    QTableWidget *table = memory->table();
    int dribbleRow = -1;
    for (int r = 0; r < table->rowCount(); ++r)
        if (table->item(r, 1)->text() == QStringLiteral("dribble"))
            dribbleRow = r;
    QVERIFY(dribbleRow >= 0);
    table->selectRow(dribbleRow);
    const Beta22 beta(Record{2, 0});
    QCOMPARE(memory->chart()->key(), QStringLiteral("dribble/dribble"));
    QCOMPARE(memory->chart()->mode(), beta.mode());
    QCOMPARE(memory->chart()->interval(), beta.credibleInterval(0.9));
    QCOMPARE(memory->chart()->chart()->series().size(), 3); // interval, density, mode
    // In the dock's width the counts show beside the key, not scrolled off.
    panel()->tabs()->setCurrentWidget(memory);
    QCoreApplication::processEvents();
    const QHeaderView *header = table->horizontalHeader();
    const int failureRight = header->sectionViewportPosition(3) + header->sectionSize(3);
    QVERIFY2(
        failureRight <= table->viewport()->width(),
        qPrintable(QStringLiteral("%1 > %2").arg(failureRight).arg(table->viewport()->width())));
}

void TestCoachPanel::coachMapOnTheField()
{
    panel()->tabs()->setCurrentWidget(panel()->mapTab());
    QCheckBox *show = panel()->mapTab()->showBox();
    const QPoint box(8, show->height() / 2); // on the indicator
    QTest::mouseClick(show, Qt::LeftButton, {}, box);
    QVERIFY(panel()->mapTab()->isShown());
    const auto &map = panel()->mapTab()->map();
    QVERIFY(map);
    QCOMPARE(map->ballCarrierId, 2);
    QVERIFY(canvas()->scene().heatmap);
    // Region 36, where the carrier stands: both plans, B on top (2/3).
    const CoachMapCell &cell = map->cells[35];
    QCOMPARE(cell.top, planIndex(QStringLiteral("B")));
    QVERIFY(qAbs(cell.probability - 2.0 / 3) < 1e-9);
    // The map follows the memory: after B fails twice, A leads there.
    session()->learn(planIndex(QStringLiteral("B")), Outcome::failed(1, 1));
    session()->learn(planIndex(QStringLiteral("B")), Outcome::failed(1, 1));
    QCOMPARE(panel()->mapTab()->map()->cells[35].top, planIndex(QStringLiteral("A")));
    QTest::mouseClick(show, Qt::LeftButton, {}, box);
    QVERIFY(!canvas()->scene().heatmap);
}

void TestCoachPanel::learningCurvesCancelAndMatchSimulate()
{
    QVERIFY(panel()->selectProfile(kWeakKeeper));
    LearningPanel *learning = panel()->learning();
    panel()->tabs()->setCurrentWidget(learning);
    // A long run, cancelled midway: its thread ends.
    learning->episodesBox()->setValue(5000000);
    QVERIFY(learning->start());
    QTRY_VERIFY(learning->progressBar()->value() > 0);
    QPointer<LearningRun> run = learning->currentRun();
    QTest::mouseClick(learning->findChild<QPushButton *>(QStringLiteral("learningCancelButton")),
                      Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!learning->isRunning(), 10000);
    QVERIFY(run && run->isFinished());
    QCOMPARE(learning->statusLabel()->text(), QStringLiteral("Cancelled."));

    // A finished run equals `coach simulate` with the same seed.
    learning->episodesBox()->setValue(400);
    learning->seedBox()->setValue(9);
    QSignalSpy done(learning, &LearningPanel::runFinished);
    QTest::mouseClick(learning->findChild<QPushButton *>(QStringLiteral("learningRunButton")),
                      Qt::LeftButton);
    QVERIFY(done.wait(20000));
    const auto &reports = learning->currentRun()->reports();
    QCOMPARE(reports.size(), std::size_t(4));
    QCOMPARE(learning->chart()->seriesNames().size(), 5); // four policies and the oracle's rate
    QProcess coach;
    coach.start(QStringLiteral(COACH_BINARY),
                {QStringLiteral("simulate"), kFig6, kFig6Situation, QStringLiteral("--opponent"),
                 kWeakKeeper, QStringLiteral("--episodes"), QStringLiteral("400"),
                 QStringLiteral("--seed"), QStringLiteral("9"), QStringLiteral("--policy"),
                 QStringLiteral("coach"), QStringLiteral("--json")});
    QVERIFY(coach.waitForFinished(30000));
    const QJsonObject json = QJsonDocument::fromJson(coach.readAllStandardOutput()).object();
    QCOMPARE(reports[0].policy, SimulationPolicy::Coach);
    QCOMPARE(reports[0].successes, json.value(QStringLiteral("successes")).toInt());
    QCOMPARE(reports[0].episodes, 400);
}

void TestCoachPanel::adaptivePresetAndFactors()
{
    // The preset sets every option `coach --adaptive` stands for, factors too.
    clickButton(QStringLiteral("adaptivePresetButton"));
    const CoachOptions preset = CoachOptions::adaptive();
    const CoachOptions &o = session()->options();
    QCOMPARE(o.selection, preset.selection);
    QCOMPARE(o.context, preset.context);
    QCOMPARE(o.detectChange, preset.detectChange);
    QCOMPARE(o.discount, preset.discount);
    QCOMPARE(o.sharpen, preset.sharpen);
    QCOMPARE(o.sharpen, 100.0);
    QCOMPARE(o.factors.success, 1.0);
    QCOMPARE(o.factors.failure, 1.0);
    QVERIFY(panel()->findChild<QCheckBox *>(QStringLiteral("contextBox"))->isChecked());
    auto *sharpen = panel()->findChild<QSpinBox *>(QStringLiteral("sharpenBox"));
    QVERIFY(sharpen);
    QCOMPARE(sharpen->value(), 100);
    auto *failure = panel()->findChild<QDoubleSpinBox *>(QStringLiteral("failureFactorBox"));
    QVERIFY(failure);
    QCOMPARE(failure->value(), 1.0);

    // A factor typed in is the session's, and the chances shown follow it.
    Coach coach(session()->planbase());
    coach.memory().recordRef(QStringLiteral("standard"), QStringLiteral("A")) = {0, 3};
    session()->setMemory(coach.memory());
    const QString before = probabilityShown(QStringLiteral("A"));
    failure->setFocus();
    failure->selectAll();
    QTest::keyClicks(failure, QStringLiteral("6"));
    QTest::keyClick(failure, Qt::Key_Enter);
    QCOMPARE(session()->options().factors.failure, 6.0);
    QCOMPARE(session()->options().factors.success, 1.0);
    coach.setOptions(session()->options());
    auto assessed = coach.assess(coach.applicable(coach.prepare(session()->situation())));
    coach.estimateSelection(assessed);
    QCOMPARE(probabilityShown(QStringLiteral("A")),
             QString::number(assessed[0].probability, 'f', 3));
    QVERIFY(probabilityShown(QStringLiteral("A")) != before);

    // So is a sharpening typed in: off, the 3 plays remembered weigh fully.
    const QString sharpened = probabilityShown(QStringLiteral("A"));
    sharpen->setFocus();
    sharpen->selectAll();
    QTest::keyClicks(sharpen, QStringLiteral("0"));
    QTest::keyClick(sharpen, Qt::Key_Enter);
    QCOMPARE(session()->options().sharpen, 0.0);
    coach.setOptions(session()->options());
    assessed = coach.assess(coach.applicable(coach.prepare(session()->situation())));
    coach.estimateSelection(assessed);
    QCOMPARE(probabilityShown(QStringLiteral("A")),
             QString::number(assessed[0].probability, 'f', 3));
    QVERIFY(probabilityShown(QStringLiteral("A")) != sharpened);
    QVERIFY(panel()->minimumSizeHint().width() <= 330);
}

void TestCoachPanel::thompsonShowsSampledEstimates()
{
    // The paper's probabilities first: 1/3 and 2/3, no note.
    QCOMPARE(probabilityShown(QStringLiteral("A")), QStringLiteral("0.333"));
    QLabel *note = panel()->selectionNote();
    QVERIFY(note->isHidden());
    auto *tabs = panel()->findChild<QTabWidget *>(QStringLiteral("coachTabs"));
    QVERIFY(tabs);
    const int tabsHeight = tabs->height();
    auto *rule = panel()->findChild<QComboBox *>(QStringLiteral("selectionRuleBox"));
    QVERIFY(rule);
    rule->setFocus();
    QTest::keyClick(rule, Qt::Key_Down); // Proportional -> Thompson
    QCOMPARE(session()->options().selection, SelectionRule::Thompson);
    // The shown chances are the engine's Thompson estimates, and say so.
    Coach coach(session()->planbase());
    coach.setOptions(session()->options());
    auto assessed = coach.assess(coach.applicable(coach.prepare(session()->situation())));
    coach.estimateSelection(assessed);
    QCOMPARE(probabilityShown(QStringLiteral("A")),
             QString::number(assessed[0].probability, 'f', 3));
    QVERIFY(probabilityShown(QStringLiteral("A")) != QStringLiteral("0.333"));
    QVERIFY(note->isVisible());
    QCOMPARE(note->text(), QStringLiteral("Probabilities: Thompson estimates from 1000 draws"));
    // The note sits in the Plans tab, above the column it explains: the
    // tabs (the Learning chart's among them) keep their height.
    QVERIFY(tabs->currentWidget()->isAncestorOf(note));
    panel()->layout()->activate();
    QCOMPARE(tabs->height(), tabsHeight);
    // A pick follows the rule.
    clickButton(QStringLiteral("pickButton"));
    auto *pickLabel = panel()->execution()->findChild<QLabel *>(QStringLiteral("pickLabel"));
    QVERIFY(pickLabel);
    QVERIFY2(pickLabel->text().contains(QStringLiteral("one Thompson draw")),
             qPrintable(pickLabel->text()));

    // Context, discount and change detection from the row; the learning curves use them all.
    QTest::mouseClick(panel()->findChild<QCheckBox *>(QStringLiteral("contextBox")),
                      Qt::LeftButton);
    auto *discount = panel()->findChild<QDoubleSpinBox *>(QStringLiteral("discountBox"));
    discount->setFocus();
    discount->selectAll();
    QTest::keyClicks(discount, QStringLiteral("0.95"));
    QTest::keyClick(discount, Qt::Key_Enter);
    QTest::mouseClick(panel()->findChild<QCheckBox *>(QStringLiteral("detectChangeBox")),
                      Qt::LeftButton);
    QVERIFY(session()->options().context);
    QCOMPARE(session()->options().discount, 0.95);
    QVERIFY(session()->options().detectChange);
    QVERIFY(panel()->minimumSizeHint().width() <= 330);

    QVERIFY(panel()->selectProfile(kWeakKeeper));
    LearningPanel *learning = panel()->learning();
    panel()->tabs()->setCurrentWidget(learning);
    learning->episodesBox()->setValue(300);
    learning->seedBox()->setValue(5);
    QSignalSpy done(learning, &LearningPanel::runFinished);
    QTest::mouseClick(learning->findChild<QPushButton *>(QStringLiteral("learningRunButton")),
                      Qt::LeftButton);
    QVERIFY(done.wait(20000));
    const auto &reports = learning->currentRun()->reports();
    QVERIFY(!reports.empty());
    QProcess simulate;
    simulate.start(QStringLiteral(COACH_BINARY),
                   {QStringLiteral("simulate"), kFig6, kFig6Situation, QStringLiteral("--opponent"),
                    kWeakKeeper, QStringLiteral("--episodes"), QStringLiteral("300"),
                    QStringLiteral("--seed"), QStringLiteral("5"), QStringLiteral("--selection"),
                    QStringLiteral("thompson"), QStringLiteral("--context"),
                    QStringLiteral("--discount"), QStringLiteral("0.95"),
                    QStringLiteral("--detect-change"), QStringLiteral("--json")});
    QVERIFY(simulate.waitForFinished(30000));
    const QJsonObject json = QJsonDocument::fromJson(simulate.readAllStandardOutput()).object();
    QCOMPARE(json.value(QStringLiteral("selection")).toString(), QStringLiteral("thompson"));
    QCOMPARE(reports[0].policy, SimulationPolicy::Coach);
    QCOMPARE(reports[0].successes, json.value(QStringLiteral("successes")).toInt());
}

void TestCoachPanel::estimateWhileEditing()
{
    QVERIFY(panel()->selectProfile(kWeakKeeper));
    mWindow->setMode(EditorMode::Plan);
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(planIndex(QStringLiteral("A"))));
    PlanEstimateView *view = mWindow->inspector()->estimateView();
    QVERIFY(view && view->isVisible());
    PlanbaseDocument *doc = mWindow->documentManager()->currentDocument();
    const Plan &plan = doc->plan(planIndex(QStringLiteral("A")));
    const PlanTimeline timeline(plan, doc->planbase().effectiveField());
    QCOMPARE(view->trueProbability(), planSuccessProbability(timeline, weakKeeper()));
    QCOMPARE(view->estimate(), 0.0625);
    // A second dribble before the shot: both numbers follow the edit at once.
    doc->undoStack()->push(
        new AddAction(doc, BoardPage::of(ElementPath::ofStep(planIndex(QStringLiteral("A")), 2)),
                      DribbleAction{QStringLiteral("B"), 40}));
    QCOMPARE(view->estimate(), 0.03125);
    const PlanTimeline shorter(doc->plan(planIndex(QStringLiteral("A"))),
                               doc->planbase().effectiveField());
    QCOMPARE(view->trueProbability(), planSuccessProbability(shorter, weakKeeper()));
    QVERIFY(view->text().contains(QStringLiteral("weak-keeper")));
    QVERIFY(view->trueProbability() != planSuccessProbability(timeline, weakKeeper()));
}

void TestCoachPanel::invalidPlanbaseIsSaidNotCrashed()
{
    PlanbaseDocument *doc = mWindow->documentManager()->currentDocument();
    // Plan A's last step without its action: the planbase is invalid for a moment.
    doc->undoStack()->push(
        new RemoveAction(doc, ElementPath::ofAction(planIndex(QStringLiteral("A")), 2, 0)));
    QVERIFY(!session()->report().valid);
    QCOMPARE(tree()->planItem(0), nullptr);
    QVERIFY(panel()->ballCarrierLabel()->text().contains(QStringLiteral("problems")));
    doc->undoStack()->undo();
    QVERIFY(session()->report().valid);
    QCOMPARE(probabilityShown(QStringLiteral("A")), QStringLiteral("0.333"));
}

void TestCoachPanel::sortingAndTheBallCarrierLine()
{
    // A click on the Probability header sorts each group, highest first.
    QTreeWidgetItem *applicable = tree()->groupItem(CoachSession::Group::Applicable);
    const QRect header = tree()->header()->rect();
    const int x = tree()->header()->sectionViewportPosition(PlanStatusTree::ProbabilityColumn) + 10;
    QTest::mouseClick(tree()->header()->viewport(), Qt::LeftButton, {},
                      QPoint(x, header.height() / 2));
    QCOMPARE(applicable->child(0)->text(PlanStatusTree::PlanColumn), QStringLiteral("B"));
    QTest::mouseClick(tree()->header()->viewport(), Qt::LeftButton, {},
                      QPoint(x, header.height() / 2));
    QCOMPARE(applicable->child(0)->text(PlanStatusTree::PlanColumn), QStringLiteral("A"));
    // The panel says who holds the ball, and by which rule.
    QCOMPARE(panel()->ballCarrierLabel()->text(),
             QStringLiteral("robot 2 (nearest the ball, within 200 mm)"));
    situations()->push(new SetBallCarrier(situations()->document(), 3));
    QCOMPARE(panel()->ballCarrierLabel()->text(), QStringLiteral("robot 3 (set explicitly)"));
    situations()->document()->undoStack()->undo();
    QCOMPARE(panel()->ballCarrierLabel()->text(),
             QStringLiteral("robot 2 (nearest the ball, within 200 mm)"));
}

void TestCoachPanel::exhaustedBudgetIsShown()
{
    // A budget too small for even two roles: both plans give up, and say so.
    CheckOptions tight;
    tight.nodeBudget = 1;
    session()->setCheckOptions(tight);
    QTreeWidgetItem *a = tree()->planItem(planIndex(QStringLiteral("A")));
    QCOMPARE(a->parent(), tree()->groupItem(CoachSession::Group::NotConsistent));
    QVERIFY(session()->report().rows[std::size_t(planIndex(QStringLiteral("A")))].budgetExhausted);
    QCOMPARE(a->child(0)->text(0),
             QStringLiteral("the search gave up at its node budget (1) this cycle: counted as not "
                            "applicable"));
    session()->setCheckOptions(CheckOptions{});
    QCOMPARE(a->parent(), tree()->groupItem(CoachSession::Group::Applicable));
    QCOMPARE(a->childCount(), 0);
}

void TestCoachPanel::staleStepPathShowsThePlan()
{
    // A path to a step or variant an edit has removed: the Inspector shows
    // the plan instead of reading past the end.
    mWindow->setMode(EditorMode::Plan);
    mWindow->documentManager()->setCurrentPath(ElementPath::ofStep(0, 99));
    QCoreApplication::processEvents();
    QVERIFY(mWindow->findChild<QLineEdit *>(QStringLiteral("planName")));
    mWindow->documentManager()->setCurrentPath(ElementPath::ofVariant(0, 7));
    QCoreApplication::processEvents();
    QVERIFY(mWindow->findChild<QLineEdit *>(QStringLiteral("planName")));
}

void TestCoachPanel::panelAndMapSnapshots()
{
    // After "B failed at step 1, action 1", A selected: the panel as a coach sees it.
    session()->learn(planIndex(QStringLiteral("B")), Outcome::failed(1, 1));
    clickPlanRow(QStringLiteral("A"));
    tree()->groupItem(CoachSession::Group::NotPossible)->setExpanded(false);
    panel()->resize(560, 640);
    QCoreApplication::processEvents();
    compareWithGolden(panel()->grab().toImage(), QStringLiteral("coach-panel"));
    // The Coach map on the field, with the situation's robots.
    panel()->mapTab()->setShown(true);
    tree()->setCurrentItem(nullptr);
    QCoreApplication::processEvents();
    const QImage frame = canvas()->grabFrame();
    QVERIFY(!frame.isNull());
    compareWithGolden(frame.scaled(900, 620, Qt::IgnoreAspectRatio, Qt::SmoothTransformation),
                      QStringLiteral("coach-map"));
}

void TestCoachPanel::showCoachDock(int width)
{
    auto *dock = mWindow->findChild<QDockWidget *>(QStringLiteral("coachDock"));
    QVERIFY(dock);
    dock->raise();
    mWindow->resizeDocks({dock}, {width}, Qt::Horizontal);
    QCoreApplication::processEvents();
    QTRY_VERIFY(std::abs(dock->width() - width) <= 2);
}

// In the dock's default width only Plan, Probability and Var.
// showed; the score and the reasons needed horizontal scrolling, and the
// list shrank after a Pick.
void TestCoachPanel::narrowDockShowsTheEssentialsWithoutScrolling()
{
    mWindow->resize(1280, 720);
    showCoachDock(330);
    const QHeaderView *header = tree()->header();
    const int right = tree()->viewport()->width();
    for (int c : {PlanStatusTree::PlanColumn, PlanStatusTree::ProbabilityColumn,
                  PlanStatusTree::ScoreColumn, PlanStatusTree::ReasonColumn}) {
        QVERIFY(!tree()->isColumnHidden(c));
        const int x = header->sectionViewportPosition(c);
        QVERIFY2(x >= 0 && x + header->sectionSize(c) <= right,
                 qPrintable(QStringLiteral("column %1 at %2+%3, viewport %4")
                                .arg(c)
                                .arg(x)
                                .arg(header->sectionSize(c))
                                .arg(right)));
        QVERIFY2(header->sectionSize(c) >= 40, qPrintable(QString::number(c)));
    }
    QVERIFY(!tree()->horizontalScrollBar()->isVisible());
    QVERIFY(!tree()->detailColumnsShown());
    // The details of an applicable plan are under the list: binding, experts.
    clickPlanRow(QStringLiteral("A"));
    const QString details = panel()->detailsLabel()->text();
    QVERIFY2(
        details.contains(
            tree()->planItem(planIndex(QStringLiteral("A")))->text(PlanStatusTree::BindingColumn)),
        qPrintable(details));
    QVERIFY2(details.contains(QStringLiteral("pass")), qPrintable(details));
    // Pick: the list keeps its height.
    const int height = tree()->height();
    clickButton(QStringLiteral("pickButton"));
    QCoreApplication::processEvents();
    QCOMPARE(tree()->height(), height);
    QVERIFY(height >= tree()->fontMetrics().height() * 8);
    // A plan that does not apply says its first reason on its row, all in its tooltip.
    // The striker (robot 3) dragged to region 19: out of B's regions.
    const QPoint from = robotPoint(3);
    const QPoint to = regionPoint(19);
    QTest::mouseMove(canvas(), from);
    QTest::mousePress(canvas(), Qt::LeftButton, {}, from);
    QTest::mouseMove(canvas(), (from + to) / 2);
    QTest::mouseMove(canvas(), to);
    QTest::mouseRelease(canvas(), Qt::LeftButton, {}, to);
    QCoreApplication::processEvents();
    QTreeWidgetItem *notConsistent = tree()->groupItem(CoachSession::Group::NotConsistent);
    QVERIFY(notConsistent->childCount() > 0);
    QTreeWidgetItem *row = notConsistent->child(0);
    const CoachSession::PlanRow &why =
        session()->report().rows[std::size_t(row->data(0, PlanStatusTree::kPlanRole).toInt())];
    QVERIFY(!why.why.variants.empty());
    QCOMPARE(row->text(PlanStatusTree::ReasonColumn), why.why.variants.front().text);
    QVERIFY(row->toolTip(PlanStatusTree::ReasonColumn).contains(why.why.variants.front().text));
}

void TestCoachPanel::wideDockShowsTheDetailColumns()
{
    mWindow->resize(1920, 1050);
    showCoachDock(900);
    QVERIFY(tree()->detailColumnsShown());
    const QHeaderView *header = tree()->header();
    const int last = PlanStatusTree::StandardColumn;
    QVERIFY(header->sectionViewportPosition(last) + header->sectionSize(last) <=
            tree()->viewport()->width());
    showCoachDock(330);
    QVERIFY(!tree()->detailColumnsShown());
}

QTEST_MAIN(TestCoachPanel)
#include "tst_editor_coachpanel.moc"
