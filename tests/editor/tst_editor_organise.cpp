// SPDX-License-Identifier: GPL-3.0-or-later
// Finding and organising plans: the filter box over the tree,
// tags on plans, notes on steps, plans dragged between open planbases and
// steps reordered in the strip, each through the real window.
#include "editordriver.h"

#include "engine/model/planfilter.h"
#include "ui/editor/documents/filecontroller.h"
#include "ui/editor/documents/planbasecommands.h"
#include "ui/editor/plan/planbasetree.h"
#include "ui/editor/plan/stepstrip.h"

#include <QListWidget>

#include <QDropEvent>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QStandardPaths>
#include <QTreeWidgetItem>
#include <QUndoStack>

using namespace sc;
using namespace sc::test;

class TestEditorOrganise : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { showTestWindow(mDir, mWindow); }
    void cleanup() { closeTestWindow(mDir, mWindow); }
    void typingInTheFilterHidesPlans();
    void filterKeepsItsPlansAcrossEdits();
    void tagsAreEditedAsOneUndoStepAndShownInTheTree();
    void badTagsAreRefusedWithAReason();
    void noteIsEditedAsOneUndoStepAndDrawnOnTheBoard();
    void noteTravelsWithItsStepWhenTheStripReorders();
    void noteAppliesOnceWhenTheFieldIsLeft();
    void tooLongANoteIsRefusedWithAReason();
    void aNoteBeingTypedIsAskedAboutOnClose();
    void planDraggedOntoAnotherPlanbaseMoves();
    void ctrlDragCopiesUnderAUniqueName();
    void undoingAMoveRestoresBothPlanbases_data();
    void undoingAMoveRestoresBothPlanbases();
    void undoingAMoveAfterLaterEditsUndoesThemFirst();

private:
    void openOffense()
    {
        openBundledPlanbase(*mWindow, QStringLiteral("ssl-offense.planbase.xml"));
    }
    /// The names of the plans the tree shows for the first planbase.
    QStringList visiblePlans() const;
    /// Opens the paper's planbase and shows step @p step of plan A.
    void showPaperStep(int step);
    /// Pixels of the note box's paper colour in the board's top right quarter.
    int notePixels() const;
    /// Drops the current plan of the tree on @p target, as a drag ends.
    void dropOn(QTreeWidgetItem *target, Qt::KeyboardModifiers modifiers);
    /// Opens a copy of a bundled planbase from the test's folder, so that
    /// saving it writes there.
    PlanbaseDocument *openCopy(const QString &fileName);
    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

QStringList TestEditorOrganise::visiblePlans() const
{
    QStringList names;
    const QTreeWidgetItem *docItem = mWindow->planbaseTree()->topLevelItem(0);
    for (int i = 0; docItem && i < docItem->childCount(); ++i)
        if (!docItem->child(i)->isHidden())
            names << docItem->child(i)->text(0);
    return names;
}

void TestEditorOrganise::typingInTheFilterHidesPlans()
{
    openOffense();
    EditorDriver d(mWindow.get());
    auto *filter = d.field<QLineEdit>(QStringLiteral("planFilter"));
    QVERIFY(filter);
    QCOMPARE(filter->placeholderText(), QStringLiteral("Filter: name, tag, region 19, pass\u2026"));
    const int all = d.document()->planCount();
    QCOMPARE(visiblePlans().size(), all);

    d.typeInto(filter, QStringLiteral("left-wing"));
    const QStringList leftWing = visiblePlans();
    QVERIFY(!leftWing.isEmpty() && leftWing.size() < all);
    for (const QString &name : leftWing)
        QVERIFY2(name.contains(u"left-wing"), qPrintable(name));

    // Region and action words: what the engine's filter says, row by row.
    filter->clear();
    d.typeInto(filter, QStringLiteral("region 19 pass"));
    QStringList expected;
    for (const Plan &plan : d.document()->planbase().plans)
        if (planMatchesFilter(plan, u"region 19 pass"))
            expected << plan.name;
    QVERIFY(!expected.isEmpty() && expected.size() < all);
    QCOMPARE(visiblePlans(), expected);

    filter->clear();
    QCOMPARE(visiblePlans().size(), all);
}

void TestEditorOrganise::filterKeepsItsPlansAcrossEdits()
{
    openOffense();
    EditorDriver d(mWindow.get());
    d.typeInto(d.field<QLineEdit>(QStringLiteral("planFilter")),
               QStringLiteral("right-wing-cross"));
    QCOMPARE(visiblePlans(), QStringList{QStringLiteral("right-wing-cross")});
    // An edit rebuilds the tree: the filter still applies.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(1));
    d.typeLine(QStringLiteral("planTags"), QStringLiteral("wide"));
    QCoreApplication::processEvents();
    QCOMPARE(visiblePlans(), QStringList{QStringLiteral("right-wing-cross")});
}

void TestEditorOrganise::tagsAreEditedAsOneUndoStepAndShownInTheTree()
{
    openOffense();
    EditorDriver d(mWindow.get());
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    QUndoStack *undo = d.document()->undoStack();
    const int before = undo->count();
    d.typeLine(QStringLiteral("planTags"), QStringLiteral("corner  left-wing"));
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->plan(0).tags,
             (QStringList{QStringLiteral("corner"), QStringLiteral("left-wing")}));
    QCOMPARE(undo->count(), before + 1);
    const QTreeWidgetItem *item = mWindow->planbaseTree()->topLevelItem(0)->child(0);
    const QString shown = item->data(0, PlanbaseTree::TagsRole).toString();
    QVERIFY(shown.contains(u"corner") && shown.contains(u"left-wing"));
    QCOMPARE(item->text(0), QStringLiteral("left-wing-cross")); // renaming edits the name only

    // The filter finds plans by tag.
    d.typeInto(d.field<QLineEdit>(QStringLiteral("planFilter")), QStringLiteral("corner"));
    QCOMPARE(visiblePlans(), QStringList{QStringLiteral("left-wing-cross")});

    undo->undo();
    QCoreApplication::processEvents();
    QVERIFY(d.document()->plan(0).tags.isEmpty());
    QVERIFY(mWindow->planbaseTree()
                ->topLevelItem(0)
                ->child(0)
                ->data(0, PlanbaseTree::TagsRole)
                .toString()
                .isEmpty());
    QVERIFY(visiblePlans().isEmpty());
}

void TestEditorOrganise::badTagsAreRefusedWithAReason()
{
    openOffense();
    EditorDriver d(mWindow.get());
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    const int before = d.document()->undoStack()->count();
    d.typeLine(QStringLiteral("planTags"), QStringLiteral("corner wide corner"));
    QCoreApplication::processEvents();
    QVERIFY(d.document()->plan(0).tags.isEmpty());
    QCOMPARE(d.document()->undoStack()->count(), before);
    auto *error = d.field<QLabel>(QStringLiteral("planTagsError"));
    QVERIFY(error && error->isVisible());
    QCOMPARE(error->text(), QStringLiteral("tag 'corner' appears twice"));
}

int TestEditorOrganise::notePixels() const
{
    const QImage image = mWindow->canvas()->grabFrame();
    int count = 0;
    for (int y = 0; y < image.height() / 2; ++y)
        for (int x = image.width() / 2; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - 0xf6) < 30 && std::abs(c.green() - 0xe7) < 30 &&
                std::abs(c.blue() - 0xa1) < 30)
                ++count;
        }
    return count;
}

void TestEditorOrganise::showPaperStep(int step)
{
    openBundledPlanbase(*mWindow, QStringLiteral("paper-fig6.planbase.xml"));
    mWindow->documentManager()->setCurrentPath(ElementPath::ofStep(0, step));
    QCoreApplication::processEvents();
}

void TestEditorOrganise::noteIsEditedAsOneUndoStepAndDrawnOnTheBoard()
{
    showPaperStep(1);
    EditorDriver d(mWindow.get());
    QVERIFY(mWindow->board()->scene().note.isEmpty());
    const int without = notePixels();
    QUndoStack *undo = d.document()->undoStack();
    const int before = undo->count();
    // Two lines: Enter breaks the line, Ctrl+Enter applies.
    const QString note = QStringLiteral("B calls for the ball\nonce A turns");
    d.typeText(QStringLiteral("stepNote"), note);
    d.finishText(QStringLiteral("stepNote"));
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->plan(0).steps[1].note, note);
    QCOMPARE(undo->count(), before + 1); // the whole note, one step
    QCOMPARE(mWindow->board()->scene().note, note);
    QTRY_VERIFY(notePixels() > without + 200);

    // Another step has no note; the board shows none.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofStep(0, 0));
    QCoreApplication::processEvents();
    QVERIFY(mWindow->board()->scene().note.isEmpty());

    // Clearing the field removes the note.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofStep(0, 1));
    QCoreApplication::processEvents();
    d.typeText(QStringLiteral("stepNote"), QStringLiteral("   "));
    d.finishText(QStringLiteral("stepNote"));
    QCoreApplication::processEvents();
    QVERIFY(d.document()->plan(0).steps[1].note.isEmpty());
    undo->undo();
    QCOMPARE(d.document()->plan(0).steps[1].note, note);
}

void TestEditorOrganise::noteTravelsWithItsStepWhenTheStripReorders()
{
    showPaperStep(2);
    EditorDriver d(mWindow.get());
    d.typeText(QStringLiteral("stepNote"), QStringLiteral("shoot low"));
    d.finishText(QStringLiteral("stepNote"));
    QCoreApplication::processEvents();
    QUndoStack *undo = d.document()->undoStack();
    const int before = undo->count();
    // What a drag inside the strip does to its model: step 3 before step 2.
    QVERIFY(mWindow->stepStrip()->list()->model()->moveRow({}, 2, {}, 1));
    QTRY_COMPARE(undo->count(), before + 1);
    QCOMPARE(d.document()->plan(0).steps[1].note, QStringLiteral("shoot low"));
    QVERIFY(d.document()->plan(0).steps[2].note.isEmpty());
    undo->undo();
    QCOMPARE(d.document()->plan(0).steps[2].note, QStringLiteral("shoot low"));
}

// The note is a few lines: typing (Enter too) changes nothing until the
// field is left, leaving it is one undo step, and leaving it unchanged is none.
void TestEditorOrganise::noteAppliesOnceWhenTheFieldIsLeft()
{
    showPaperStep(1);
    EditorDriver d(mWindow.get());
    QUndoStack *undo = d.document()->undoStack();
    const int before = undo->count();
    const QString note = QStringLiteral("shoot low\nnear post");
    d.typeText(QStringLiteral("stepNote"), note);
    QCoreApplication::processEvents();
    QCOMPARE(undo->count(), before);
    QVERIFY(d.document()->plan(0).steps[1].note.isEmpty());

    d.canvas()->setFocus();
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->plan(0).steps[1].note, note);
    QCOMPARE(undo->count(), before + 1);

    // In and out again, and Ctrl+Enter, with the same text: no step.
    auto *edit = d.field<QPlainTextEdit>(QStringLiteral("stepNote"));
    QVERIFY(edit);
    edit->setFocus();
    QCoreApplication::processEvents();
    d.finishText(QStringLiteral("stepNote"));
    d.canvas()->setFocus();
    QCoreApplication::processEvents();
    QCOMPARE(undo->count(), before + 1);

    // Ctrl+Enter, then leaving: the edit applies once.
    d.typeText(QStringLiteral("stepNote"), QStringLiteral("shoot high"));
    d.finishText(QStringLiteral("stepNote"));
    QCoreApplication::processEvents();
    QCOMPARE(undo->count(), before + 2);
    d.canvas()->setFocus();
    QCoreApplication::processEvents();
    QCOMPARE(undo->count(), before + 2);
    QCOMPARE(d.document()->plan(0).steps[1].note, QStringLiteral("shoot high"));
    undo->undo();
    QCOMPARE(d.document()->plan(0).steps[1].note, note);
}

// A note past Step::kMaxNoteLength is refused beside the field, not cut.
void TestEditorOrganise::tooLongANoteIsRefusedWithAReason()
{
    showPaperStep(1);
    EditorDriver d(mWindow.get());
    QUndoStack *undo = d.document()->undoStack();
    const int before = undo->count();
    auto *edit = d.field<QPlainTextEdit>(QStringLiteral("stepNote"));
    QVERIFY(edit);
    edit->setFocus();
    edit->setPlainText(QString(Step::kMaxNoteLength + 1, u'x'));
    d.canvas()->setFocus();
    QCoreApplication::processEvents();
    QCOMPARE(undo->count(), before);
    QVERIFY(d.document()->plan(0).steps[1].note.isEmpty());
    auto *error = d.field<QLabel>(QStringLiteral("stepNoteError"));
    QVERIFY(error);
    QVERIFY(error->isVisible());
    QVERIFY2(error->text().contains(QString::number(Step::kMaxNoteLength)),
             qPrintable(error->text()));
    // Cut to the limit, it applies and the error goes.
    edit->setFocus();
    edit->setPlainText(QString(Step::kMaxNoteLength, u'x'));
    d.canvas()->setFocus();
    QCoreApplication::processEvents();
    QCOMPARE(undo->count(), before + 1);
    QCOMPARE(d.document()->plan(0).steps[1].note.size(), Step::kMaxNoteLength);
}

// Closing the window with a note typed and not yet applied: the note
// applies as on leaving the field, so the close asks to save it.
void TestEditorOrganise::aNoteBeingTypedIsAskedAboutOnClose()
{
    showPaperStep(1);
    EditorDriver d(mWindow.get());
    const QString note = QStringLiteral("B calls for the ball");
    d.typeText(QStringLiteral("stepNote"), note);
    QCoreApplication::processEvents();
    QVERIFY(d.document()->plan(0).steps[1].note.isEmpty()); // still in the field
    QVERIFY(!d.document()->isModified());
    int asked = 0;
    mWindow->fileController()->setUnsavedPrompt([&](PlanbaseDocument *) {
        ++asked;
        return QMessageBox::Cancel;
    });
    QVERIFY(!mWindow->close());
    QCOMPARE(asked, 1);
    QCOMPARE(d.document()->plan(0).steps[1].note, note);
}

void TestEditorOrganise::dropOn(QTreeWidgetItem *target, Qt::KeyboardModifiers modifiers)
{
    PlanbaseTree *tree = mWindow->planbaseTree();
    QVERIFY(target);
    const QPoint at = tree->visualItemRect(target).center();
    QMimeData data;
    QDropEvent drop(QPointF(at), Qt::MoveAction | Qt::CopyAction, &data, Qt::LeftButton, modifiers);
    // A synthetic drop never reaches an item view without a drag of its
    // own: hand it to the view's handler as the drag's end would.
    tree->dropPlan(&drop);
    QVERIFY(drop.isAccepted());
    QCoreApplication::processEvents();
}

void TestEditorOrganise::planDraggedOntoAnotherPlanbaseMoves()
{
    openBundledPlanbase(*mWindow, QStringLiteral("paper-fig6.planbase.xml"));
    openBundledPlanbase(*mWindow, QStringLiteral("ssl-setplays.planbase.xml"));
    DocumentManager *manager = mWindow->documentManager();
    PlanbaseDocument *paper = manager->document(0);
    PlanbaseDocument *setplays = manager->document(1);
    const Plan moved = paper->plan(0);
    const int paperPlans = paper->planCount();
    const int setplayPlans = setplays->planCount();
    manager->setCurrent(paper, ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    dropOn(mWindow->planbaseTree()->topLevelItem(1), {});
    QCOMPARE(paper->planCount(), paperPlans - 1);
    QCOMPARE(setplays->planCount(), setplayPlans + 1);
    QCOMPARE(setplays->plan(setplayPlans), moved);
    QCOMPARE(manager->currentDocument(), setplays);
    QCOMPARE(manager->currentPath(), ElementPath::ofPlan(setplayPlans));
    // One undo step in each planbase.
    QCOMPARE(paper->undoStack()->count(), 1);
    QCOMPARE(setplays->undoStack()->count(), 1);
    // A move is one user action: one undo puts the plan back in both.
    paper->undoStack()->undo();
    QCOMPARE(paper->plan(0), moved);
    QCOMPARE(setplays->planCount(), setplayPlans);
}

PlanbaseDocument *TestEditorOrganise::openCopy(const QString &fileName)
{
    const QString copy = mDir->filePath(fileName);
    if (!QFile::exists(copy))
        QFile::copy(QStringLiteral(SC_SOURCE_DIR "/planbases/") + fileName, copy);
    QFile(copy).setPermissions(QFile::ReadOwner | QFile::WriteOwner);
    if (mWindow->openFiles({copy}) != 1)
        return nullptr;
    QCoreApplication::processEvents();
    DocumentManager *manager = mWindow->documentManager();
    return manager->document(manager->documentCount() - 1);
}

void TestEditorOrganise::undoingAMoveRestoresBothPlanbases_data()
{
    QTest::addColumn<bool>("focusOnSource");
    QTest::newRow("focus on the destination") << false;
    QTest::newRow("focus on the source") << true;
}

// Ctrl+Z after a move between planbases took the plan out of the
// destination and never gave it back to the source; saving both lost it.
void TestEditorOrganise::undoingAMoveRestoresBothPlanbases()
{
    QFETCH(bool, focusOnSource);
    PlanbaseDocument *paper = openCopy(QStringLiteral("paper-fig6.planbase.xml"));
    PlanbaseDocument *setplays = openCopy(QStringLiteral("ssl-setplays.planbase.xml"));
    QVERIFY(paper && setplays && paper != setplays);
    DocumentManager *manager = mWindow->documentManager();
    const Plan moved = paper->plan(0);
    const Planbase paperBefore = paper->planbase();
    const Planbase setplaysBefore = setplays->planbase();
    manager->setCurrent(paper, ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    dropOn(mWindow->planbaseTree()->topLevelItem(manager->indexOf(setplays)), {});
    QCOMPARE(setplays->plan(setplays->planCount() - 1), moved);
    EditorDriver d(mWindow.get());
    manager->setCurrent(focusOnSource ? paper : setplays, ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    d.trigger(QStringLiteral("undoAction")); // Ctrl+Z, once
    QCoreApplication::processEvents();
    QCOMPARE(paper->planbase(), paperBefore);
    QCOMPARE(setplays->planbase(), setplaysBefore);
    QVERIFY(!paper->isModified());
    QVERIFY(!setplays->isModified());
    // Redo moves it again, in both.
    d.trigger(QStringLiteral("redoAction"));
    QCoreApplication::processEvents();
    QCOMPARE(paper->planCount(), int(paperBefore.plans.size()) - 1);
    QCOMPARE(setplays->plan(setplays->planCount() - 1), moved);
    // Undo once more, save both, reopen: each file as it was.
    d.trigger(QStringLiteral("undoAction"));
    QCoreApplication::processEvents();
    QString error;
    QVERIFY2(paper->save(paper->fileName(), &error), qPrintable(error));
    QVERIFY2(setplays->save(setplays->fileName(), &error), qPrintable(error));
    const PlanbaseReadResult paperRead = readPlanbaseFile(paper->fileName(), PlanbaseRules::Report);
    const PlanbaseReadResult setplaysRead =
        readPlanbaseFile(setplays->fileName(), PlanbaseRules::Report);
    QVERIFY(paperRead.value && setplaysRead.value);
    QCOMPARE(paperRead.value->plans.size(), paperBefore.plans.size());
    QCOMPARE(paperRead.value->plans.front(), moved);
    QCOMPARE(setplaysRead.value->plans.size(), setplaysBefore.plans.size());
}

void TestEditorOrganise::ctrlDragCopiesUnderAUniqueName()
{
    openBundledPlanbase(*mWindow, QStringLiteral("paper-fig6.planbase.xml"));
    openBundledPlanbase(*mWindow, QStringLiteral("ssl-setplays.planbase.xml"));
    DocumentManager *manager = mWindow->documentManager();
    PlanbaseDocument *paper = manager->document(0);
    PlanbaseDocument *setplays = manager->document(1);
    const Plan copied = paper->plan(1);
    for (int i = 0; i < 2; ++i) {
        manager->setCurrent(paper, ElementPath::ofPlan(1));
        QCoreApplication::processEvents();
        // Dropped on the other planbase's first plan: it goes before it.
        dropOn(mWindow->planbaseTree()->topLevelItem(1)->child(0), Qt::ControlModifier);
    }
    QCOMPARE(paper->plan(1), copied); // a copy leaves the source alone
    QCOMPARE(paper->undoStack()->count(), 0);
    QCOMPARE(setplays->undoStack()->count(), 2);
    QCOMPARE(setplays->plan(1), copied);
    Plan again = copied;
    again.name = copied.name + QStringLiteral(" 2"); // the name was taken by then
    QCOMPARE(setplays->plan(0), again);
}

// The destination was edited after the move: undoing the move from the
// source undoes that edit first (as one shared history would), and redo
// brings back the move alone.
void TestEditorOrganise::undoingAMoveAfterLaterEditsUndoesThemFirst()
{
    PlanbaseDocument *paper = openCopy(QStringLiteral("paper-fig6.planbase.xml"));
    PlanbaseDocument *setplays = openCopy(QStringLiteral("ssl-setplays.planbase.xml"));
    QVERIFY(paper && setplays);
    DocumentManager *manager = mWindow->documentManager();
    const Plan moved = paper->plan(0);
    const Planbase paperBefore = paper->planbase();
    const Planbase setplaysBefore = setplays->planbase();
    manager->setCurrent(paper, ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    dropOn(mWindow->planbaseTree()->topLevelItem(manager->indexOf(setplays)), {});
    const int at = setplays->planCount() - 1;
    setplays->undoStack()->push(new RenamePlan(setplays, at, QStringLiteral("renamed")));
    QCOMPARE(setplays->plan(at).name, QStringLiteral("renamed"));
    manager->setCurrent(paper, ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("undoAction"));
    QCoreApplication::processEvents();
    QCOMPARE(paper->planbase(), paperBefore);
    QCOMPARE(setplays->planbase(), setplaysBefore);
    d.trigger(QStringLiteral("redoAction"));
    QCoreApplication::processEvents();
    QCOMPARE(setplays->plan(at), moved); // moved again, not renamed
    QCOMPARE(paper->planCount(), int(paperBefore.plans.size()) - 1);
    QVERIFY(setplays->undoStack()->canRedo()); // the rename, to redo there
}

QTEST_MAIN(TestEditorOrganise)
#include "tst_editor_organise.moc"
