// SPDX-License-Identifier: GPL-3.0-or-later
// Situation files and what the Coach panel draws: situations load (also
// from the command line), save in the engine's format and ask about
// unsaved changes; a plan overlay puts a bound plan on the situation.
#include "situationfixture.h"

#include "engine/io/situationio.h"
#include "ui/editor/situation/situationactions.h"

#include <QFile>

using namespace sc;
using namespace sc::test;

class TestEditorSituationFiles : public QObject, public SituationFixture
{
    Q_OBJECT
private slots:
    void init() { open(); }
    void cleanup() { close(); }
    void saveLoadRoundTrip();
    void planOverlayDrawsTheBoundPlan();
    void unsavedChangesArePrompted();
};

void TestEditorSituationFiles::saveLoadRoundTrip()
{
    // From the command line: a situation file opens in Situation mode.
    QCOMPARE(mWindow->openFiles({kBylineCutback}), 1);
    QCOMPARE(mWindow->mode(), EditorMode::Situation);
    const SituationReadResult original = readSituationFile(kBylineCutback);
    QVERIFY(original.value);
    QCOMPARE(document()->situation(), *original.value);
    QCOMPARE(document()->displayName(), QStringLiteral("byline-cutback"));
    QVERIFY(mWindow->windowTitle().startsWith(QStringLiteral("byline-cutback")));

    EditorDriver d(mWindow.get());
    d.drag({robotPoint(Team::Opponent, 5), robotPoint(Team::Opponent, 5) + QPoint(-80, 40)});
    // An opponent is selected: it cannot hold our ball.
    QVERIFY(!mWindow->situationActions()->makeBallCarrierAction()->isEnabled());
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
    QCOMPARE(readSituationFile(copy).value, std::optional<Situation>(saved));
    // Robot 7 was placed by region and keeps it; the dragged opponent has x/y now.
    QCOMPARE(document()->robot(Team::Own, 7)->givenRegion, 46);
    QCOMPARE(document()->robot(Team::Opponent, 5)->givenRegion, 0);
}

void TestEditorSituationFiles::planOverlayDrawsTheBoundPlan()
{
    QCOMPARE(mWindow->openFiles({kBylineCutback}), 1);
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
    overlay = PlanOverlay{plan, 0, {}, std::nullopt, std::nullopt, std::nullopt};
    controller()->setPlanOverlay(overlay);
    QVERIFY(canvas()->scene().subtitle.contains(QStringLiteral("no consistent variant")));
    controller()->setPlanOverlay(std::nullopt);
    QCOMPARE(canvas()->scene().title, QStringLiteral("byline-cutback"));
    QVERIFY(canvas()->scene().arrows.empty());
}

void TestEditorSituationFiles::unsavedChangesArePrompted()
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
    QVERIFY(kept.value);
    QCOMPARE(kept.value->own.size(), size_t(5));
    // Discard drops the changes.
    QTest::mouseMove(canvas(), robotPoint(Team::Own, 1));
    QTest::keyClick(canvas(), Qt::Key_Delete);
    answer = QMessageBox::Discard;
    QVERIFY(actions->open(target));
    QCOMPARE(asked, 4);
    QCOMPARE(document()->situation(), *kept.value);
}

QTEST_MAIN(TestEditorSituationFiles)
#include "tst_editor_situationfiles.moc"
