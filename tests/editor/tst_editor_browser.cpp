// SPDX-License-Identifier: GPL-3.0-or-later
// The Strategist as a read-only browser: open planbases, walk the tree,
// see the selected element's conditions and actions, and see load errors.
#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/plan/elementlist.h"
#include "ui/editor/plan/planbasetree.h"
#include "ui/editor/shell/mainwindow.h"
#include "ui/editor/shell/problemspanel.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace sc;

namespace {

// The paper's Fig. 5: plan A dribbles, passes and shoots; plan B passes and shoots.
Planbase paperPlanbase()
{
    Planbase pb;
    pb.name = QStringLiteral("Paper Fig. 6");
    auto variant = [] {
        Variant v;
        v.conditions.push_back(BallCarrierCondition{QStringLiteral("A"), *RegionSet::parse(u"44")});
        v.conditions.push_back(PlayerCondition{QStringLiteral("B"), *RegionSet::parse(u"47 57")});
        return v;
    };
    Plan a;
    a.name = QStringLiteral("A");
    a.variants.push_back(variant());
    a.steps.push_back(Step{{}, {DribbleAction{QStringLiteral("A"), 45}}});
    a.steps.push_back(Step{{BallCarrierCondition{QStringLiteral("A"), RegionSet::single(45)}},
                           {PassAction{QStringLiteral("A"), QStringLiteral("B")}}});
    a.steps.push_back(Step{{BallCarrierCondition{QStringLiteral("B"), *RegionSet::parse(u"47 57")}},
                           {GoalshotAction{QStringLiteral("B")}}});
    Plan b;
    b.name = QStringLiteral("B");
    b.variants.push_back(variant());
    b.steps.push_back(Step{{}, {PassAction{QStringLiteral("A"), QStringLiteral("B")}}});
    b.steps.push_back(Step{{BallCarrierCondition{QStringLiteral("B"), *RegionSet::parse(u"47 57")}},
                           {GoalshotAction{QStringLiteral("B")}}});
    pb.plans = {a, b};
    return pb;
}

QStringList childTexts(const QTreeWidgetItem *item)
{
    QStringList texts;
    for (int i = 0; i < item->childCount(); ++i)
        texts << item->child(i)->text(0);
    return texts;
}

QStringList allTexts(const QTreeWidget *tree)
{
    QStringList texts;
    for (int i = 0; i < tree->topLevelItemCount(); ++i) {
        texts << tree->topLevelItem(i)->text(0);
        for (const QString &t : childTexts(tree->topLevelItem(i)))
            texts << QStringLiteral("  ") + t;
    }
    return texts;
}

} // namespace

class TestEditorBrowser : public QObject
{
    Q_OBJECT
private slots:
    void treeShowsPlansVariantsAndSteps();
    void selectingAStepListsItsElements();
    void selectingAnElementMakesItCurrent();
    void openPaperFile();
    void brokenFileShowsDiagnostics();
};

void TestEditorBrowser::treeShowsPlansVariantsAndSteps()
{
    MainWindow window;
    window.documentManager()->addDocument(std::make_unique<PlanbaseDocument>(paperPlanbase()));
    PlanbaseTree *tree = window.planbaseTree();
    QCOMPARE(tree->topLevelItemCount(), 1);
    QTreeWidgetItem *doc = tree->topLevelItem(0);
    QCOMPARE(doc->text(0), QStringLiteral("Paper Fig. 6"));
    QCOMPARE(childTexts(doc), (QStringList{QStringLiteral("A"), QStringLiteral("B")}));
    QCOMPARE(childTexts(doc->child(0)),
             (QStringList{QStringLiteral("Variant 1"), QStringLiteral("Step 1"),
                          QStringLiteral("Step 2"), QStringLiteral("Step 3")}));
    QCOMPARE(childTexts(doc->child(1)),
             (QStringList{QStringLiteral("Variant 1"), QStringLiteral("Step 1"),
                          QStringLiteral("Step 2")}));
    // The first plan is selected on open.
    QCOMPARE(window.documentManager()->currentPath(), ElementPath::ofPlan(0));
    QCOMPARE(tree->currentItem(), doc->child(0));
}

void TestEditorBrowser::selectingAStepListsItsElements()
{
    MainWindow window;
    window.documentManager()->addDocument(std::make_unique<PlanbaseDocument>(paperPlanbase()));
    PlanbaseTree *tree = window.planbaseTree();
    QTreeWidgetItem *step2 = tree->topLevelItem(0)->child(0)->child(2);
    QCOMPARE(step2->text(0), QStringLiteral("Step 2"));
    tree->setCurrentItem(step2);
    QCOMPARE(window.documentManager()->currentPath(), ElementPath::ofStep(0, 1));

    ElementList *list = window.elementList();
    QCOMPARE(list->topLevelItemCount(), 2);
    QCOMPARE(list->topLevelItem(0)->text(0), QStringLiteral("Step 2 \u2014 conditions"));
    QCOMPARE(childTexts(list->topLevelItem(0)),
             QStringList{QStringLiteral("A has the ball in 45")});
    QCOMPARE(list->topLevelItem(1)->text(0), QStringLiteral("Step 2 \u2014 actions"));
    QCOMPARE(childTexts(list->topLevelItem(1)), QStringList{QStringLiteral("A passes to B")});

    tree->setCurrentItem(tree->topLevelItem(0)->child(1)->child(0));
    QCOMPARE(window.documentManager()->currentPath(), ElementPath::ofVariant(1, 0));
    QCOMPARE(list->topLevelItemCount(), 1);
    QCOMPARE(childTexts(list->topLevelItem(0)), (QStringList{QStringLiteral("A has the ball in 44"),
                                                             QStringLiteral("B stands in 47 57")}));
}

void TestEditorBrowser::selectingAnElementMakesItCurrent()
{
    MainWindow window;
    window.documentManager()->addDocument(std::make_unique<PlanbaseDocument>(paperPlanbase()));
    // A whole plan lists every variant and step.
    ElementList *list = window.elementList();
    QCOMPARE(list->topLevelItemCount(),
             1 + 3 + 2); // variant; step 1 actions; steps 2, 3 both groups
    QTreeWidgetItem *goalshot = list->topLevelItem(5)->child(0);
    QCOMPARE(goalshot->text(0), QStringLiteral("B shoots at the goal"));
    list->setCurrentItem(goalshot);
    QCOMPARE(window.documentManager()->currentPath(), ElementPath::ofAction(0, 2, 0));
    // The plan stays listed; the tree follows to the action's step.
    QCOMPARE(list->topLevelItemCount(), 6);
    QCOMPARE(window.planbaseTree()->currentItem()->text(0), QStringLiteral("Step 3"));
}

void TestEditorBrowser::openPaperFile()
{
    const QString fileName = QStringLiteral(SC_SOURCE_DIR "/planbases/paper-fig6.planbase.xml");
    MainWindow window;
    QCOMPARE(window.openFiles({fileName}), 1);
    const QStringList texts = allTexts(window.planbaseTree());
    QVERIFY2(texts.contains(QStringLiteral("  A")), qPrintable(texts.join(u'\n')));
    QVERIFY2(texts.contains(QStringLiteral("  B")), qPrintable(texts.join(u'\n')));
    QTreeWidgetItem *planA = window.planbaseTree()->topLevelItem(0)->child(0);
    QCOMPARE(planA->child(planA->childCount() - 1)->text(0), QStringLiteral("Step 3"));
    QCOMPARE(window.problemsPanel()->problemCount(), 0);
}

void TestEditorBrowser::brokenFileShowsDiagnostics()
{
    QTemporaryDir dir;
    const QString fileName = dir.filePath(QStringLiteral("broken.planbase.xml"));
    QFile file(fileName);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(
        "<?xml version=\"1.0\"?>\n<planbase name=\"x\" format=\"1\">\n  <plan name=\"p\">\n");
    file.close();

    MainWindow window;
    QCOMPARE(window.openFiles({fileName}), 0);
    QCOMPARE(window.planbaseTree()->topLevelItemCount(), 0);
    ProblemsPanel *problems = window.problemsPanel();
    QVERIFY(problems->problemCount() >= 1);
    const QTreeWidgetItem *message = problems->topLevelItem(0)->child(0)->child(0);
    // FILE:LINE:COLUMN: error: TEXT
    QVERIFY2(message->text(0).startsWith(fileName + u':'), qPrintable(message->text(0)));
    QVERIFY2(message->text(0).contains(QStringLiteral(": error: ")), qPrintable(message->text(0)));
}

QTEST_MAIN(TestEditorBrowser)
#include "tst_editor_browser.moc"
