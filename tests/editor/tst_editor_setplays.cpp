// SPDX-License-Identifier: GPL-3.0-or-later
// Set plays in the Strategist: the palette's Set play entry adds a
// gamestate condition to the shown variant and the Inspector edits its
// states; the board names the states; a situation gets a game state.
#include "editordriver.h"
#include "situationfixture.h"

#include "ui/editor/documents/filecontroller.h"
#include "ui/editor/plan/inspector.h"
#include "ui/editor/plan/palette.h"
#include "ui/editor/situation/situationpalette.h"

#include <QCheckBox>
#include <QComboBox>
#include <QListWidget>

using namespace sc;
using namespace sc::test;

namespace {

const std::vector<Condition> &variantConditions(EditorDriver &d)
{
    return d.document()->plan(0).variants.at(0).conditions;
}

std::optional<GameStates> gameStatesOf(EditorDriver &d)
{
    for (const Condition &c : variantConditions(d))
        if (const auto *g = std::get_if<GameStateCondition>(&c))
            return g->states;
    return std::nullopt;
}

} // namespace

class TestEditorSetPlays : public QObject
{
    Q_OBJECT

private slots:
    void init() { showTestWindow(mDir, mWindow); }
    void cleanup() { closeTestWindow(mDir, mWindow); }
    void paletteMakesAVariantASetPlay();
    void inspectorEditsTheStates();
    void boardNamesTheGameState();
    void situationHasAGameState();

private:
    void newPlanWithBallCarrier(EditorDriver &d);
    void clickPaletteEntry(const QString &tool);

    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

void TestEditorSetPlays::newPlanWithBallCarrier(EditorDriver &d)
{
    mWindow->fileController()->newDocument();
    QCoreApplication::processEvents();
    d.trigger(QStringLiteral("addPlanAction"));
    QCoreApplication::processEvents();
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(38);
    QCOMPARE(variantConditions(d).size(), std::size_t(1));
}

void TestEditorSetPlays::clickPaletteEntry(const QString &tool)
{
    QListWidget *list = mWindow->findChild<QListWidget *>(QStringLiteral("paletteList"));
    QVERIFY(list);
    for (int i = 0; i < list->count(); ++i) {
        QListWidgetItem *item = list->item(i);
        if (item->data(Qt::UserRole).toString() != tool)
            continue;
        list->scrollToItem(item);
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                          list->visualItemRect(item).center());
        QCOMPARE(mWindow->board()->tool()->objectName(), tool);
        return;
    }
    QFAIL(qPrintable(tool + QStringLiteral(" is not in the palette")));
}

void TestEditorSetPlays::paletteMakesAVariantASetPlay()
{
    EditorDriver d(mWindow.get());
    newPlanWithBallCarrier(d);
    clickPaletteEntry(QStringLiteral("gameStateTool"));
    QVERIFY(mWindow->board()->tool()->statusText().contains(u"set play"));
    d.clickRegion(60); // any place: a game state has none on the field
    QCOMPARE(gameStatesOf(d), std::optional(GameStates::of(GameState::DirectFreeOurs)));
    QCOMPARE(variantConditions(d).size(), std::size_t(2));
    // The new condition is selected: the Inspector shows its states.
    QCOMPARE(mWindow->documentManager()->currentPath(), ElementPath::ofVariantCondition(0, 0, 1));
    QVERIFY(d.field<QWidget>(QStringLiteral("gameStates")));
    // A second click edits the one there is, it adds no other.
    d.clickRegion(11);
    QCOMPARE(variantConditions(d).size(), std::size_t(2));
    // One undo step takes it away again: a running-play plan as before.
    d.document()->undoStack()->undo();
    QCOMPARE(variantConditions(d).size(), std::size_t(1));
    QVERIFY(!gameStatesOf(d));

    // On a later step there is no game state to set.
    d.useTool(QStringLiteral("dribbleTool"));
    d.drag({d.rolePoint(QStringLiteral("A")), d.regionPoint(39)});
    d.clickButton(QStringLiteral("addStepButton"));
    QCOMPARE(mWindow->board()->page().step, 1);
    d.useTool(QStringLiteral("gameStateTool"));
    QVERIFY(mWindow->board()->tool()->statusText().contains(u"step 1"));
    const auto steps = d.document()->plan(0).steps;
    d.clickRegion(60);
    QCOMPARE(d.document()->plan(0).steps, steps);
    QVERIFY(!gameStatesOf(d));
}

void TestEditorSetPlays::inspectorEditsTheStates()
{
    EditorDriver d(mWindow.get());
    newPlanWithBallCarrier(d);
    d.useTool(QStringLiteral("gameStateTool"));
    d.clickRegion(60);
    QCoreApplication::processEvents();
    // click(): as a user's click, whether or not the Inspector's dock is shown.
    auto box = [&](const char *name) { return d.field<QCheckBox>(QString::fromLatin1(name)); };
    QVERIFY(box("direct-free-ours") && box("kickoff-ours") && box("running"));
    QVERIFY(box("direct-free-ours")->isChecked());
    QVERIFY(!box("running")->isChecked());
    box("kickoff-ours")->click();
    GameStates both = GameStates::of(GameState::DirectFreeOurs);
    both.insert(GameState::KickoffOurs);
    QCOMPARE(gameStatesOf(d), std::optional(both));
    box("direct-free-ours")->click();
    QCOMPARE(gameStatesOf(d), std::optional(GameStates::of(GameState::KickoffOurs)));
    // The last state cannot go: a gamestate condition names at least one.
    box("kickoff-ours")->click();
    QVERIFY(box("kickoff-ours")->isChecked());
    QCOMPARE(gameStatesOf(d), std::optional(GameStates::of(GameState::KickoffOurs)));
    // Each click is one undo step.
    d.document()->undoStack()->undo();
    QCOMPARE(gameStatesOf(d), std::optional(both));
    QCoreApplication::processEvents();
    QVERIFY(box("direct-free-ours")->isChecked());
}

void TestEditorSetPlays::boardNamesTheGameState()
{
    openBundledPlanbase(*mWindow, QStringLiteral("ssl-setplays.planbase.xml"));
    const int plan = mWindow->documentManager()->currentDocument()->planbase().indexOfPlan(
        QStringLiteral("corner-left-cross"));
    QVERIFY(plan >= 0);
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(plan));
    QCoreApplication::processEvents();
    const auto &legend = mWindow->board()->scene().legend;
    QVERIFY(std::any_of(legend.begin(), legend.end(), [](const SceneLegendEntry &e) {
        return e.text == u"game state: direct-free-ours indirect-free-ours";
    }));
}

void TestEditorSetPlays::situationHasAGameState()
{
    QCOMPARE(mWindow->openFiles({kSslOffense}), 1);
    QTest::keyClick(mWindow.get(), Qt::Key_E, Qt::ControlModifier);
    SituationDocument *situation = mWindow->situationController()->document();
    QVERIFY(situation);
    QComboBox *box = mWindow->situationPalette()->gameStateBox();
    QVERIFY(box->isEnabled());
    QCOMPARE(box->currentText(), QStringLiteral("running"));
    box->setFocus();
    const int index = box->findText(QStringLiteral("kickoff-ours"));
    QVERIFY(index > 0);
    // As a user picks an entry (activated, not just a changed index).
    box->setCurrentIndex(index);
    emit box->activated(index);
    QCOMPARE(situation->situation().gameState, GameState::KickoffOurs);
    QVERIFY(situation->toXml().contains(R"(gamestate="kickoff-ours")"));
    QCoreApplication::processEvents();
    QVERIFY2(mWindow->situationController()->scene().subtitle.endsWith(
                 u" \u00b7 game state: kickoff-ours"),
             qPrintable(mWindow->situationController()->scene().subtitle));
    situation->undoStack()->undo();
    QCOMPARE(situation->situation().gameState, GameState::Running);
    QCOMPARE(box->currentText(), QStringLiteral("running"));
    situation->undoStack()->setClean();
}

QTEST_MAIN(TestEditorSetPlays)
#include "tst_editor_setplays.moc"
