// SPDX-License-Identifier: GPL-3.0-or-later
// What trips a coach up the first time: each test drives the real
// window the way the coach did when the defect showed.
#include "editordriver.h"

#include "ui/editor/documents/filecontroller.h"
#include "ui/editor/plan/elementtext.h"
#include "ui/editor/plan/inspector.h"
#include "ui/editor/plan/palette.h"
#include "ui/editor/plan/stepstrip.h"
#include "ui/editor/shell/problemspanel.h"
#include "ui/render/scene/scenelayout.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolTip>
#include <QTreeWidgetItemIterator>
#include <QUndoStack>

using namespace sc;
using namespace sc::test;

class TestEditorUsability : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init();
    void cleanup();
    void typingAfterTabDoesNotSwitchTools();
    void lettersNeverLeaveATextField();
    void regionsApplyOnEnterOnlyWhenValid();
    void paletteHighlightsTheActiveTool();
    void paintStrokeFromTheOwnCellAdds();
    void boardStaysPutWhenTheLegendAppears();
    void boardStaysPutWhenAPlanIsShown();
    void hoverGoesWhenThePointerLeaves();
    void statusFollowsThePage();
    void inspectorShowsTheSelectedVariantAndStep();
    void noStaleTextsOnANewPlan();
    void planbaseNameIsAskedOnNewAndRenamable();
    void refusedActionSaysWhyAtThePointer();
    void refusedReleaseSaysWhyAtThePointer();
    void longProblemsWrap();

private:
    void openPaper();
    void openOffense();
    /// Types @p text where a coach's keystrokes go: the focus widget.
    void typeAtFocus(const QString &text);
    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

void TestEditorUsability::init()
{
    showTestWindow(mDir, mWindow);
}

void TestEditorUsability::cleanup()
{
    closeTestWindow(mDir, mWindow);
}

void TestEditorUsability::openPaper()
{
    openBundledPlanbase(*mWindow, QStringLiteral("paper-fig6.planbase.xml"));
}

void TestEditorUsability::openOffense()
{
    openBundledPlanbase(*mWindow, QStringLiteral("ssl-offense.planbase.xml"));
}

void TestEditorUsability::typeAtFocus(const QString &text)
{
    for (const QChar c : text) {
        QWidget *target = QApplication::focusWidget();
        QTest::keyClick(target ? target : mWindow.get(), c.toLatin1());
        QCoreApplication::processEvents();
    }
}

// Rename a plan, Tab, type: the text goes into the description,
// never to the tools.
void TestEditorUsability::typingAfterTabDoesNotSwitchTools()
{
    openPaper();
    EditorDriver d(mWindow.get());
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(1));
    QCoreApplication::processEvents();
    auto *name = d.field<QLineEdit>(QStringLiteral("planName"));
    QVERIFY(name);
    name->setFocus();
    name->selectAll();
    QTest::keyClicks(name, QStringLiteral("Direct"));
    QTest::keyClick(name, Qt::Key_Tab);
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->plan(1).name, QStringLiteral("Direct"));
    typeAtFocus(QStringLiteral("d"));
    QCOMPARE(mWindow->board()->tool()->objectName(), QStringLiteral("selectTool"));
    QVERIFY2(d.document()->plan(1).description.contains(QLatin1Char('d')),
             qPrintable(d.document()->plan(1).description));
    // The letter keys still pick tools once the board has the keys.
    d.canvas()->setFocus();
    typeAtFocus(QStringLiteral("d"));
    QCOMPARE(mWindow->board()->tool()->objectName(), QStringLiteral("dribbleTool"));
}

// Every field: whatever text field of the Inspector has the
// keyboard (line edit, description, editable role box, spin box), a tool's
// letter goes into it and never switches the tool.
void TestEditorUsability::lettersNeverLeaveATextField()
{
    openOffense();
    EditorDriver d(mWindow.get());
    QUndoStack *stack = d.document()->undoStack();
    auto isTextInput = [](QWidget *w) {
        auto *combo = qobject_cast<QComboBox *>(w);
        return qobject_cast<QLineEdit *>(w) || qobject_cast<QPlainTextEdit *>(w) ||
               qobject_cast<QAbstractSpinBox *>(w) || (combo && combo->isEditable());
    };
    // The fields a coach types into, in Tab order.
    auto fields = [this] {
        QList<QWidget *> found;
        for (QWidget *w : mWindow->inspector()->findChildren<QWidget *>()) {
            if (!w->isVisible() || !w->isEnabled())
                continue;
            auto *combo = qobject_cast<QComboBox *>(w);
            const bool inner = qobject_cast<QAbstractSpinBox *>(w->parentWidget()) ||
                               qobject_cast<QComboBox *>(w->parentWidget());
            if ((combo && combo->isEditable()) || qobject_cast<QAbstractSpinBox *>(w) ||
                qobject_cast<QPlainTextEdit *>(w) || (qobject_cast<QLineEdit *>(w) && !inner))
                found << w;
        }
        return found;
    };
    // Planbase, plan, the four kinds of condition form, two action forms.
    const QList<ElementPath> paths = {
        ElementPath{},
        ElementPath::ofPlan(0),
        ElementPath::ofVariantCondition(0, 0, 0), // ball carrier: role, regions
        ElementPath::ofVariantCondition(0, 0, 2), // opponents: regions, at least, at most
        ElementPath::ofVariantCondition(0, 1, 2), // free: role, radius
        ElementPath::ofStepCondition(0, 1, 2),    // pass line free: from, to, clearance
        ElementPath::ofAction(0, 0, 0),           // dribble: role, target
        ElementPath::ofAction(0, 1, 0),           // pass: from, to
        ElementPath::ofStep(0, 1),                // step: the note (several lines)
    };
    auto pathText = [](const ElementPath &p) {
        return QStringLiteral("path %1/%2/%3/%4/%5")
            .arg(p.plan)
            .arg(p.variant)
            .arg(p.step)
            .arg(p.condition)
            .arg(p.action);
    };
    int tried = 0;
    QStringList triedNames;
    for (const ElementPath &path : paths) {
        mWindow->documentManager()->setCurrentPath(path);
        QCoreApplication::processEvents();
        QTRY_VERIFY2(!fields().isEmpty(), qPrintable(pathText(path)));
        const int count = int(fields().size());
        for (int i = 0; i < count; ++i) {
            QWidget *field = fields().value(i);
            QVERIFY2(field, qPrintable(pathText(path) + QStringLiteral(" field %1 of %2, now %3")
                                                            .arg(i)
                                                            .arg(count)
                                                            .arg(fields().size())));
            const QString what =
                pathText(path) + QStringLiteral(" field %1 (%2)")
                                     .arg(i)
                                     .arg(QLatin1String(field->metaObject()->className()));
            triedNames << field->objectName(); // typing may rebuild the form
            field->setFocus(Qt::TabFocusReason);
            QCoreApplication::processEvents();
            QVERIFY2(isTextInput(QApplication::focusWidget()), qPrintable(what));
            typeAtFocus(QStringLiteral("dx"));
            QVERIFY2(
                mWindow->board()->tool()->objectName() == QStringLiteral("selectTool"),
                qPrintable(what + QStringLiteral(": ") + mWindow->board()->tool()->objectName()));
            QVERIFY2(isTextInput(QApplication::focusWidget()), qPrintable(what));
            ++tried;
            // Leave the field and take back whatever the letters did.
            d.canvas()->setFocus();
            QCoreApplication::processEvents();
            stack->setIndex(0);
            mWindow->documentManager()->setCurrentPath(path);
            // The undo's rebuild is queued, and its new fields show later.
            QTRY_COMPARE(int(fields().size()), count);
        }
    }
    QVERIFY(tried >= 16);
    QVERIFY2(triedNames.contains(QStringLiteral("stepNote")), qPrintable(triedNames.join(u' ')));
    // The panels' fields (Coach, Simulation, Memory, ...) alike.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    int panelFields = 0;
    for (QWidget *field : mWindow->findChildren<QWidget *>()) {
        const bool inner = qobject_cast<QAbstractSpinBox *>(field->parentWidget()) ||
                           qobject_cast<QComboBox *>(field->parentWidget());
        if (inner || !isTextInput(field) || !field->isVisible() || !field->isEnabled() ||
            mWindow->inspector()->isAncestorOf(field))
            continue;
        field->setFocus(Qt::TabFocusReason);
        QCoreApplication::processEvents();
        typeAtFocus(QStringLiteral("dx"));
        QVERIFY2(mWindow->board()->tool()->objectName() == QStringLiteral("selectTool"),
                 qPrintable(field->objectName()));
        ++panelFields;
    }
    QVERIFY(panelFields >= 5);
}

// Typing into a role's regions changes nothing until Enter, and an
// invalid value is refused with the error shown beside the field.
void TestEditorUsability::regionsApplyOnEnterOnlyWhenValid()
{
    openPaper();
    EditorDriver d(mWindow.get());
    PlanbaseDocument *document = d.document();
    QUndoStack *stack = document->undoStack();
    // Plan A, variant 1, A has the ball in 35 36 45 46.
    const ElementPath path = ElementPath::ofVariantCondition(0, 0, 0);
    mWindow->documentManager()->setCurrentPath(path);
    QCoreApplication::processEvents();
    const Condition before = planedit::conditionAt(document->planbase(), path);
    auto *edit = d.field<QLineEdit>(QStringLiteral("regionsEdit"));
    QVERIFY(edit);
    edit->setFocus();
    edit->selectAll();
    QTest::keyClicks(edit, QStringLiteral("6-8 16-18 99 abc"));
    QCOMPARE(stack->count(), 0);
    QTest::keyClick(edit, Qt::Key_Return);
    QCoreApplication::processEvents();
    QCOMPARE(stack->count(), 0);
    QCOMPARE(planedit::conditionAt(document->planbase(), path), before);
    auto *error = d.field<QLabel>(QStringLiteral("regionsError"));
    QVERIFY(error);
    QVERIFY(error->isVisible());
    QVERIFY2(error->text().contains(QStringLiteral("99")), qPrintable(error->text()));

    // A valid value: one undo step on Enter, and the error goes.
    edit->selectAll();
    QTest::keyClicks(edit, QStringLiteral("6-8 16-18"));
    QCOMPARE(stack->count(), 0);
    QTest::keyClick(edit, Qt::Key_Return);
    QCoreApplication::processEvents();
    QCOMPARE(stack->count(), 1);
    QCOMPARE(std::get<BallCarrierCondition>(planedit::conditionAt(document->planbase(), path))
                 .regions.toString(),
             QStringLiteral("6-8 16-18"));
    QVERIFY(!d.field<QLabel>(QStringLiteral("regionsError"))->isVisible());
    // Focus leaving the field applies too, still as one step per edit.
    edit = d.field<QLineEdit>(QStringLiteral("regionsEdit"));
    edit->setFocus();
    edit->selectAll();
    QTest::keyClicks(edit, QStringLiteral("6 7"));
    d.canvas()->setFocus();
    QCoreApplication::processEvents();
    QCOMPARE(stack->count(), 2);
    QCOMPARE(std::get<BallCarrierCondition>(planedit::conditionAt(document->planbase(), path))
                 .regions.toString(),
             QStringLiteral("6 7"));
    // An invalid value left by focus is refused the same way, the error
    // beside the field, and nothing reaches the plan or History.
    edit = d.field<QLineEdit>(QStringLiteral("regionsEdit"));
    edit->setFocus();
    edit->selectAll();
    QTest::keyClicks(edit, QStringLiteral("6 7 abc"));
    d.canvas()->setFocus();
    QCoreApplication::processEvents();
    QCOMPARE(stack->count(), 2);
    QCOMPARE(std::get<BallCarrierCondition>(planedit::conditionAt(document->planbase(), path))
                 .regions.toString(),
             QStringLiteral("6 7"));
    error = d.field<QLabel>(QStringLiteral("regionsError"));
    QVERIFY(error && error->isVisible());
    QVERIFY2(error->text().contains(QStringLiteral("abc")), qPrintable(error->text()));
}

// The palette highlights the tool just picked, not the one before.
void TestEditorUsability::paletteHighlightsTheActiveTool()
{
    openPaper();
    QListWidget *list = mWindow->palette()->list();
    auto pick = [&](const QString &tool) {
        for (int i = 0; i < list->count(); ++i)
            if (list->item(i)->data(Qt::UserRole).toString() == tool) {
                const QRect rect = list->visualItemRect(list->item(i));
                QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, rect.center());
                return;
            }
        QFAIL(qPrintable(tool));
    };
    auto highlighted = [&] {
        const auto selected = list->selectedItems();
        return selected.size() == 1 ? selected.front()->data(Qt::UserRole).toString() : QString();
    };
    pick(QStringLiteral("passTool"));
    QCOMPARE(mWindow->board()->tool()->objectName(), QStringLiteral("passTool"));
    QCOMPARE(highlighted(), QStringLiteral("passTool"));
    pick(QStringLiteral("ballCarrierTool"));
    QCOMPARE(mWindow->board()->tool()->objectName(), QStringLiteral("ballCarrierTool"));
    QCOMPARE(highlighted(), QStringLiteral("ballCarrierTool"));
    // The toolbar or a key picks a tool: the palette follows.
    EditorDriver d(mWindow.get());
    d.useTool(QStringLiteral("dribbleTool"));
    QCOMPARE(highlighted(), QStringLiteral("dribbleTool"));
    d.useTool(QStringLiteral("selectTool"));
    QCOMPARE(highlighted(), QString());
}

// The README's gesture, R and a drag that starts on A's own cell,
// widens A; right-drag or Alt removes; the mode shows before the press.
void TestEditorUsability::paintStrokeFromTheOwnCellAdds()
{
    mWindow->fileController()->newDocument();
    QCoreApplication::processEvents();
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("addPlanAction"));
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(35);
    d.useTool(QStringLiteral("paintTool"));
    auto regions = [&] {
        return std::get<BallCarrierCondition>(d.document()->plan(0).variants[0].conditions[0])
            .regions.toString();
    };
    QUndoStack *stack = d.document()->undoStack();
    const int before = stack->count();
    // Before the press: the hover cell and the cursor say "add".
    QTest::mouseMove(d.canvas(), d.regionPoint(45));
    QTest::mouseMove(d.canvas(), d.regionPoint(35));
    QCOMPARE(d.canvas()->scene().hoverCell, 35);
    QCOMPARE(d.canvas()->scene().hoverCellMark, SceneCellMark::Add);
    const QCursor addCursor = d.canvas()->cursor();
    d.paint({35, 36, 46});
    QCOMPARE(regions(), QStringLiteral("35 36 46"));
    QCOMPARE(stack->count(), before + 1);
    // A click on a cell of the set does not take it away either.
    d.clickRegion(36);
    QCOMPARE(regions(), QStringLiteral("35 36 46"));
    QCOMPARE(stack->count(), before + 1);

    // Alt held: the hover and the cursor say "remove" before the press.
    QTest::mouseMove(d.canvas(), d.regionPoint(46));
    QTest::keyPress(d.canvas(), Qt::Key_Alt, Qt::AltModifier);
    QCOMPARE(d.canvas()->scene().hoverCellMark, SceneCellMark::Remove);
    QVERIFY(d.canvas()->cursor().pixmap().toImage() != addCursor.pixmap().toImage());
    QTest::keyRelease(d.canvas(), Qt::Key_Alt, {});
    QCOMPARE(d.canvas()->scene().hoverCellMark, SceneCellMark::Add);
    d.drag({d.regionPoint(46)}, Qt::AltModifier);
    QCOMPARE(regions(), QStringLiteral("35 36"));
    // Right-drag removes too, one undo step per stroke.
    const int count = stack->count();
    QTest::mouseMove(d.canvas(), d.regionPoint(36));
    QTest::mousePress(d.canvas(), Qt::RightButton, {}, d.regionPoint(36));
    QTest::mouseMove(d.canvas(), d.regionPoint(35));
    QTest::mouseRelease(d.canvas(), Qt::RightButton, {}, d.regionPoint(35));
    // The set never becomes empty: 35 stays.
    QCOMPARE(regions(), QStringLiteral("35"));
    QCOMPARE(stack->count(), count + 1);
}

// The first role adds the legend; the field must not move, or a
// click aimed before lands in the wrong row.
void TestEditorUsability::boardStaysPutWhenTheLegendAppears()
{
    mWindow->fileController()->newDocument();
    QCoreApplication::processEvents();
    EditorDriver d(mWindow.get());
    d.trigger(QStringLiteral("addPlanAction"));
    QCoreApplication::processEvents();
    QVERIFY(d.canvas()->scene().legend.empty());
    const FieldScene before = d.canvas()->scene();
    const QSize canvasBefore = d.canvas()->size();
    const QPoint aimed = d.regionPoint(25);
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(35);
    const FieldScene after = d.canvas()->scene();
    QCOMPARE(after.legend.size(), size_t(1));
    // The Inspector's new form does not widen its dock and squeeze the board.
    QCOMPARE(d.canvas()->size(), canvasBefore);
    QCOMPARE(d.regionPoint(25), aimed);
    // The same canvas fits both boards alike (the docks beside it may move
    // in the offscreen test; the board must not move by itself).
    const QSizeF size(d.canvas()->size());
    const Vec2 center = mWindow->board()->field().regionCenter(25);
    for (const QSizeF viewport : {size, QSizeF(800, 600), QSizeF(1200, 500)}) {
        const QPointF was = fitSceneView(before, viewport).fieldToView(center);
        const QPointF is = fitSceneView(after, viewport).fieldToView(center);
        QVERIFY2((was - is).manhattanLength() < 0.5, qPrintable(QStringLiteral("%1,%2 -> %3,%4")
                                                                    .arg(was.x())
                                                                    .arg(was.y())
                                                                    .arg(is.x())
                                                                    .arg(is.y())));
    }
}

// The title band: the board without a plan (a new planbase, the
// planbase selected) keeps the rows a plan's title and legend take, so the
// field does not move when the first plan is added or picked.
void TestEditorUsability::boardStaysPutWhenAPlanIsShown()
{
    mWindow->fileController()->newDocument();
    QCoreApplication::processEvents();
    EditorDriver d(mWindow.get());
    QVERIFY(!mWindow->board()->plan());
    const QSize canvasBefore = d.canvas()->size();
    const QPoint aimed = d.regionPoint(25);
    // The empty board says what to do instead of nothing.
    QVERIFY2(d.canvas()->scene().subtitle.contains(QStringLiteral("plan")),
             qPrintable(d.canvas()->scene().subtitle));
    d.trigger(QStringLiteral("addPlanAction"));
    QCoreApplication::processEvents();
    QVERIFY(mWindow->board()->plan());
    QCOMPARE(d.canvas()->size(), canvasBefore);
    QCOMPARE(d.regionPoint(25), aimed);
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(25);
    QCOMPARE(d.regionPoint(25), aimed);
    // Back to the planbase: the field stays where it was.
    mWindow->documentManager()->setCurrentPath(ElementPath{});
    QCoreApplication::processEvents();
    QVERIFY(!mWindow->board()->plan());
    QCOMPARE(d.regionPoint(25), aimed);
}

// Seen while checking the history by hand: the pointer left the board for the
// History panel and the hover cell stayed shaded on the board, on a cell no
// click was aimed at any more.
void TestEditorUsability::hoverGoesWhenThePointerLeaves()
{
    openPaper();
    EditorDriver d(mWindow.get());
    d.useTool(QStringLiteral("ballCarrierTool"));
    QTest::mouseMove(d.canvas(), d.regionPoint(22));
    QCOMPARE(d.canvas()->scene().hoverCell, 22);
    QEvent leave(QEvent::Leave);
    QCoreApplication::sendEvent(d.canvas(), &leave);
    QCOMPARE(d.canvas()->scene().hoverCell, 0);
    // The select tool's hovered role goes too.
    d.useTool(QStringLiteral("selectTool"));
    auto hoveredRobots = [&] {
        int n = 0;
        for (const SceneRobot &robot : d.canvas()->scene().robots)
            n += robot.hovered ? 1 : 0;
        return n;
    };
    QTest::mouseMove(d.canvas(), d.rolePoint(QStringLiteral("A")));
    QCOMPARE(hoveredRobots(), 1);
    QCoreApplication::sendEvent(d.canvas(), &leave);
    QCOMPARE(hoveredRobots(), 0);
    // Back on the board: the hover shows again.
    QTest::mouseMove(d.canvas(), d.rolePoint(QStringLiteral("B")));
    QCOMPARE(hoveredRobots(), 1);
}

// Seen by hand too: with the ball carrier tool, picking the planbase in the
// tree (or a planbase without plans) kept "Click region 22 to move ball
// carrier A there." in the status bar. Each tool's text follows the page.
void TestEditorUsability::statusFollowsThePage()
{
    openPaper();
    EditorDriver d(mWindow.get());
    const QStringList tools = {QStringLiteral("ballCarrierTool"),  QStringLiteral("playerTool"),
                               QStringLiteral("opponentZoneTool"), QStringLiteral("passTool"),
                               QStringLiteral("paintTool"),        QStringLiteral("deleteTool"),
                               QStringLiteral("selectTool")};
    for (const QString &tool : tools) {
        mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
        QCoreApplication::processEvents();
        d.useTool(tool);
        QTest::mouseMove(d.canvas(), d.regionPoint(22));
        const QString onPlan = mWindow->board()->tool()->statusText();
        mWindow->documentManager()->setCurrentPath(ElementPath{});
        QCoreApplication::processEvents();
        const QString onPlanbase = mWindow->board()->tool()->statusText();
        QVERIFY2(onPlanbase != onPlan, qPrintable(tool + QStringLiteral(": ") + onPlan));
        QVERIFY2(onPlanbase.contains(QStringLiteral("plan")) && !onPlanbase.contains(u'A'),
                 qPrintable(tool + QStringLiteral(": ") + onPlanbase));
    }
}

// A selected variant or step shows its own contents, not the
// plan's name and description; the step thumbnails draw the variant.
void TestEditorUsability::inspectorShowsTheSelectedVariantAndStep()
{
    openOffense();
    EditorDriver d(mWindow.get());
    std::vector<int> drawnVariants;
    mWindow->stepStrip()->setThumbnailRenderer(
        [&drawnVariants](const Planbase &, int, int variant, int, QSize size) {
            drawnVariants.push_back(variant);
            QImage image(size, QImage::Format_ARGB32);
            image.fill(Qt::darkGreen);
            return image;
        });
    const Plan &plan = d.document()->plan(0); // left-wing-cross: two variants
    QCOMPARE(plan.variants.size(), size_t(2));
    drawnVariants.clear();
    mWindow->documentManager()->setCurrentPath(ElementPath::ofVariant(0, 1));
    QCoreApplication::processEvents();
    QVERIFY(!d.field<QLineEdit>(QStringLiteral("planName")));
    QVERIFY(!d.field<QPlainTextEdit>(QStringLiteral("planDescription")));
    auto *conditions = d.field<QLabel>(QStringLiteral("variantConditions"));
    QVERIFY(conditions);
    for (const Condition &c : plan.variants[1].conditions)
        QVERIFY2(conditions->text().contains(describeCondition(c).toHtmlEscaped()),
                 qPrintable(describeCondition(c)));
    QCOMPARE(drawnVariants, std::vector<int>(plan.steps.size(), 1));
    // The hint names the panel by its title and wraps in a narrow dock.
    auto *hint = d.field<QLabel>(QStringLiteral("variantHint"));
    QVERIFY(hint);
    QVERIFY(hint->wordWrap());
    QVERIFY(hint->text().contains(
        mWindow->findChild<QDockWidget *>(QStringLiteral("elementsDock"))->windowTitle()));

    mWindow->documentManager()->setCurrentPath(ElementPath::ofStep(0, 1));
    QCoreApplication::processEvents();
    QVERIFY(!d.field<QLineEdit>(QStringLiteral("planName")));
    auto *stepConditions = d.field<QLabel>(QStringLiteral("stepConditions"));
    auto *stepActions = d.field<QLabel>(QStringLiteral("stepActions"));
    QVERIFY(stepConditions && stepActions);
    for (const Condition &c : plan.steps[1].conditions)
        QVERIFY(stepConditions->text().contains(describeCondition(c).toHtmlEscaped()));
    for (const Action &a : plan.steps[1].actions)
        QVERIFY(stepActions->text().contains(describeAction(a).toHtmlEscaped()));
    // The plan itself still has its name and description.
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    QVERIFY(d.field<QLineEdit>(QStringLiteral("planName")));
}

// A new plan's board and status bar say nothing about what is not
// there: no "step 1 of 1:" with nothing after it, no role of another plan.
void TestEditorUsability::noStaleTextsOnANewPlan()
{
    openPaper();
    EditorDriver d(mWindow.get());
    d.useTool(QStringLiteral("selectTool"));
    QTest::mouseMove(d.canvas(), d.rolePoint(QStringLiteral("A")));
    QVERIFY(mWindow->board()->tool()->statusText().contains(QStringLiteral("role A")));
    d.trigger(QStringLiteral("addPlanAction"));
    QCoreApplication::processEvents();
    QVERIFY(mWindow->board()->plan());
    QVERIFY(mWindow->board()->plan()->steps[0].actions.empty());
    const QString status = mWindow->board()->tool()->statusText();
    QVERIFY2(!status.contains(QStringLiteral("role A")), qPrintable(status));
    const QString subtitle = d.canvas()->scene().subtitle;
    QVERIFY2(!subtitle.contains(QStringLiteral(":")), qPrintable(subtitle));
    QVERIFY2(subtitle.startsWith(QStringLiteral("step 1 of 1")), qPrintable(subtitle));
}

// New asks for the planbase's name (it goes into files and
// playbook footers), and the Inspector renames it later.
void TestEditorUsability::planbaseNameIsAskedOnNewAndRenamable()
{
    EditorDriver d(mWindow.get());
    bool asked = false;
    QTimer::singleShot(0, this, [&asked] {
        auto *dialog = qobject_cast<QInputDialog *>(QApplication::activeModalWidget());
        QVERIFY(dialog);
        asked = true;
        dialog->setTextValue(QStringLiteral("Kick-off drills"));
        dialog->accept();
    });
    d.trigger(QStringLiteral("newAction"));
    QVERIFY(asked);
    QVERIFY(d.document());
    QCOMPARE(d.document()->planbase().name, QStringLiteral("Kick-off drills"));
    QVERIFY(mWindow->windowTitle().contains(QStringLiteral("Kick-off drills")));
    // Cancel: no new planbase.
    const int count = mWindow->documentManager()->documentCount();
    QTimer::singleShot(0, this, [] {
        if (auto *dialog = qobject_cast<QInputDialog *>(QApplication::activeModalWidget()))
            dialog->reject();
    });
    d.trigger(QStringLiteral("newAction"));
    QCOMPARE(mWindow->documentManager()->documentCount(), count);
    // The Inspector of the planbase renames it, as one undo step.
    d.trigger(QStringLiteral("addPlanAction"));
    mWindow->documentManager()->setCurrentPath(ElementPath{});
    QCoreApplication::processEvents();
    const int steps = d.document()->undoStack()->count();
    d.typeLine(QStringLiteral("planbaseName"), QStringLiteral("Set pieces"));
    QCoreApplication::processEvents();
    QCOMPARE(d.document()->planbase().name, QStringLiteral("Set pieces"));
    QCOMPARE(d.document()->undoStack()->count(), steps + 1);
    QVERIFY(mWindow->windowTitle().contains(QStringLiteral("Set pieces")));
}

// A pass from a role that does not hold the ball is refused with
// a not-allowed cursor and the reason at the pointer.
void TestEditorUsability::refusedActionSaysWhyAtThePointer()
{
    openPaper();
    EditorDriver d(mWindow.get());
    d.useTool(QStringLiteral("passTool"));
    const QPoint a = d.rolePoint(QStringLiteral("A")), b = d.rolePoint(QStringLiteral("B"));
    QTest::mouseMove(d.canvas(), a);
    QCOMPARE(d.canvas()->cursor().shape(), Qt::PointingHandCursor);
    QTest::mouseMove(d.canvas(), b);
    QCOMPARE(d.canvas()->cursor().shape(), Qt::ForbiddenCursor);
    QTRY_VERIFY(QToolTip::isVisible());
    QVERIFY2(QToolTip::text().contains(QStringLiteral("B does not hold the ball")),
             qPrintable(QToolTip::text()));
    QVERIFY(mWindow->board()->tool()->statusText().contains(QStringLiteral("only A")));
    d.drag({b, a});
    QCOMPARE(d.document()->undoStack()->count(), 0);
    // Back on the ball carrier: allowed again, the reason goes.
    QTest::mouseMove(d.canvas(), a);
    QCOMPARE(d.canvas()->cursor().shape(), Qt::PointingHandCursor);
    QVERIFY(!QToolTip::isVisible());
}

// The other end: a pass released on open field or on its own
// passer adds nothing; the cursor and a tooltip at the pointer say why, with
// the very text of the rule that refused it.
void TestEditorUsability::refusedReleaseSaysWhyAtThePointer()
{
    openPaper();
    EditorDriver d(mWindow.get());
    d.useTool(QStringLiteral("passTool"));
    const QPoint a = d.rolePoint(QStringLiteral("A"));
    QVERIFY(mWindow->board()->roleAt(mWindow->board()->field().regionCenter(70)).isEmpty());
    d.drag({a, d.regionPoint(70)});
    QCOMPARE(d.document()->undoStack()->count(), 0);
    QCOMPARE(d.canvas()->cursor().shape(), Qt::ForbiddenCursor);
    QTRY_VERIFY(QToolTip::isVisible());
    QVERIFY2(QToolTip::text().contains(QStringLiteral("A pass ends on a teammate")),
             qPrintable(QToolTip::text()));
    QCOMPARE(mWindow->board()->tool()->statusText(), QToolTip::text());
    // Dragged back onto the passer: refused while hovering, said at the release.
    QTest::mouseMove(d.canvas(), a);
    QTest::mousePress(d.canvas(), Qt::LeftButton, {}, a);
    QTest::mouseMove(d.canvas(), d.regionPoint(70));
    QCOMPARE(d.canvas()->cursor().shape(), Qt::PointingHandCursor);
    QTest::mouseMove(d.canvas(), a);
    QCOMPARE(d.canvas()->cursor().shape(), Qt::ForbiddenCursor);
    QTest::mouseRelease(d.canvas(), Qt::LeftButton, {}, a);
    QCOMPARE(d.document()->undoStack()->count(), 0);
    QTRY_VERIFY(QToolTip::isVisible());
    QVERIFY2(QToolTip::text().contains(QStringLiteral("A cannot pass to itself")),
             qPrintable(QToolTip::text()));
    // Away from the refused cell the reason goes and passes work again.
    QTest::mouseMove(d.canvas(), d.regionPoint(60));
    QCOMPARE(d.canvas()->cursor().shape(), Qt::PointingHandCursor);
    QTRY_VERIFY(!QToolTip::isVisible());
    d.drag({a, d.rolePoint(QStringLiteral("B"))});
    QCOMPARE(d.document()->undoStack()->count(), 1);
}

// A long problem is wrapped onto more lines (rows of their own
// height), not cut with an ellipsis, and its tooltip has the whole text.
void TestEditorUsability::longProblemsWrap()
{
    ProblemsPanel *problems = mWindow->problemsPanel();
    Diagnostic diagnostic;
    diagnostic.file = QStringLiteral("team.planbase.xml");
    diagnostic.line = 12;
    diagnostic.column = 3;
    diagnostic.message = QStringLiteral("element <ballcarrier> of plan 'left-wing-cross' names "
                                        "region 99, but a field has only the regions 1 to 80");
    problems->addLoadDiagnostics(QStringLiteral("/tmp/team.planbase.xml"), {diagnostic});
    problems->parentWidget()->resize(240, 400);
    problems->resize(220, 300);
    QCoreApplication::processEvents();
    QTreeWidgetItem *item = nullptr;
    for (QTreeWidgetItemIterator it(problems); *it; ++it)
        if ((*it)->text(0) == diagnostic.toString())
            item = *it;
    QVERIFY(item);
    QCOMPARE(item->toolTip(0), diagnostic.toString());
    const int lineHeight = problems->fontMetrics().height();
    QTRY_VERIFY2(problems->visualItemRect(item).height() >= 2 * lineHeight,
                 qPrintable(QString::number(problems->visualItemRect(item).height())));
    QCOMPARE(problems->textElideMode(), Qt::ElideNone);
}

QTEST_MAIN(TestEditorUsability)
#include "tst_editor_usability.moc"
