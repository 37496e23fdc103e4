// SPDX-License-Identifier: GPL-3.0-or-later
// The planbase document's one typed change signal: every undo
// command announces what it did, with the plan's index and the element's
// path, and its undo announces the inverse. The views that follow plans
// (the tree, the selection, the title) read nothing else.
#include "ui/editor/documents/planbasecommands.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/documents/plancommands.h"
#include "ui/editor/documents/situationdocument.h"

#include <QTest>
#include <QUndoStack>

#include <type_traits>
#include <vector>

using namespace sc;

// Nothing but a command makes the key to the mutators.
static_assert(!std::is_default_constructible_v<PlanbaseDocument::EditKey>);
static_assert(!std::is_default_constructible_v<SituationDocument::EditKey>);

namespace {

using Kind = PlanbaseChange::Kind;

PlanbaseChange change(Kind kind, int plan = -1, int to = -1, ElementPath path = {})
{
    return {kind, plan, to, path};
}

QString describe(const std::vector<PlanbaseChange> &changes)
{
    QStringList out;
    for (const PlanbaseChange &c : changes)
        out << QStringLiteral("{kind %1 plan %2 to %3 path %4/%5/%6/%7/%8}")
                   .arg(int(c.kind))
                   .arg(c.plan)
                   .arg(c.to)
                   .arg(c.path.plan)
                   .arg(c.path.variant)
                   .arg(c.path.step)
                   .arg(c.path.condition)
                   .arg(c.path.action);
    return out.join(u' ');
}

} // namespace

class TestEditorChanges : public QObject
{
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void addPlanAnnouncesTheNewIndex();
    void removePlanAnnouncesTheOldIndex();
    void movePlanAnnouncesBothIndices();
    void planEditAnnouncesItsPlan();
    void conditionEditAnnouncesItsPath();
    void actionEditAnnouncesItsPath();
    void propertiesEditAnnouncesProperties();

private:
    /// Pushes @p command, then undoes it: what the document announced each time.
    void expect(QUndoCommand *command, const std::vector<PlanbaseChange> &onRedo,
                const std::vector<PlanbaseChange> &onUndo);
    std::unique_ptr<PlanbaseDocument> mDocument;
    std::vector<PlanbaseChange> mChanges;
};

void TestEditorChanges::init()
{
    Diagnostics diagnostics;
    mDocument = PlanbaseDocument::load(
        QStringLiteral(SC_SOURCE_DIR "/planbases/paper-fig6.planbase.xml"), &diagnostics);
    QVERIFY(mDocument);
    QCOMPARE(mDocument->planCount(), 2);
    mChanges.clear();
    connect(mDocument.get(), &PlanbaseDocument::changed, this,
            [this](const PlanbaseChange &c) { mChanges.push_back(c); });
}

void TestEditorChanges::cleanup()
{
    mDocument.reset();
}

void TestEditorChanges::expect(QUndoCommand *command, const std::vector<PlanbaseChange> &onRedo,
                               const std::vector<PlanbaseChange> &onUndo)
{
    mChanges.clear();
    mDocument->undoStack()->push(command);
    QVERIFY2(mChanges == onRedo, qPrintable(QStringLiteral("redo: ") + describe(mChanges)));
    mChanges.clear();
    mDocument->undoStack()->undo();
    QVERIFY2(mChanges == onUndo, qPrintable(QStringLiteral("undo: ") + describe(mChanges)));
}

void TestEditorChanges::addPlanAnnouncesTheNewIndex()
{
    Plan plan = mDocument->plan(0);
    plan.name = QStringLiteral("C");
    expect(new AddPlan(mDocument.get(), 1, plan), {change(Kind::PlanAdded, 1)},
           {change(Kind::PlanRemoved, 1)});
    QCOMPARE(mDocument->planCount(), 2);
    mDocument->undoStack()->redo();
    QCOMPARE(mDocument->plan(1).name, QStringLiteral("C"));
}

void TestEditorChanges::removePlanAnnouncesTheOldIndex()
{
    expect(new RemovePlan(mDocument.get(), 0), {change(Kind::PlanRemoved, 0)},
           {change(Kind::PlanAdded, 0)});
    QCOMPARE(mDocument->plan(0).name, QStringLiteral("A"));
}

void TestEditorChanges::movePlanAnnouncesBothIndices()
{
    expect(new MovePlan(mDocument.get(), 0, 1), {change(Kind::PlanMoved, 0, 1)},
           {change(Kind::PlanMoved, 1, 0)});
    QCOMPARE(mDocument->plan(0).name, QStringLiteral("A"));
    mDocument->undoStack()->redo();
    QCOMPARE(mDocument->plan(1).name, QStringLiteral("A"));
}

void TestEditorChanges::planEditAnnouncesItsPlan()
{
    expect(new AddStep(mDocument.get(), 1, 0, Step{}), {change(Kind::PlanChanged, 1)},
           {change(Kind::PlanChanged, 1)});
    QCOMPARE(mDocument->plan(1).steps.size(), std::size_t(2));
}

void TestEditorChanges::conditionEditAnnouncesItsPath()
{
    const ElementPath path = ElementPath::ofStepCondition(0, 2, 0);
    const auto regions = RegionSet::parse(QStringLiteral("58 59"), nullptr);
    QVERIFY(regions);
    expect(new SetRegions(mDocument.get(), path, *regions),
           {change(Kind::ElementChanged, 0, -1, path)},
           {change(Kind::ElementChanged, 0, -1, path)});
    QCOMPARE(std::get<BallCarrierCondition>(mDocument->plan(0).steps[2].conditions[0]).regions,
             *RegionSet::parse(QStringLiteral("38 39 48 49"), nullptr));
}

void TestEditorChanges::actionEditAnnouncesItsPath()
{
    const ElementPath path = ElementPath::ofAction(0, 0, 0);
    expect(new SetAction(mDocument.get(), path, DribbleAction{QStringLiteral("A"), 47}),
           {change(Kind::ElementChanged, 0, -1, path)},
           {change(Kind::ElementChanged, 0, -1, path)});
    QCOMPARE(std::get<DribbleAction>(mDocument->plan(0).steps[0].actions[0]).to, 37);
}

void TestEditorChanges::propertiesEditAnnouncesProperties()
{
    const QString name = mDocument->planbase().name;
    expect(new SetPlanbaseProperties(mDocument.get(), QStringLiteral("Renamed"), QString()),
           {change(Kind::PropertiesChanged)}, {change(Kind::PropertiesChanged)});
    QCOMPARE(mDocument->planbase().name, name);
}

QTEST_MAIN(TestEditorChanges)
#include "tst_editor_changes.moc"
