// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/documents/planbasedocument.h"

#include "engine/io/planbasereader.h"
#include "engine/io/planbasewriter.h"

#include <QFileInfo>

namespace sc {

PlanbaseDocument::PlanbaseDocument(Planbase planbase, const QString &fileName, QObject *parent)
    : Document(fileName, parent), mPlanbase(std::move(planbase))
{
}

PlanbaseDocument::~PlanbaseDocument() = default;

std::unique_ptr<PlanbaseDocument> PlanbaseDocument::load(const QString &fileName,
                                                         Diagnostics *diagnostics)
{
    // Unfinished plans open: the Problems panel lists what is left to do.
    PlanbaseReadResult result = readPlanbaseFile(fileName, PlanbaseRules::Report);
    if (diagnostics)
        *diagnostics = result.diagnostics;
    if (!result.value)
        return nullptr;
    return std::make_unique<PlanbaseDocument>(std::move(*result.value), fileName);
}

QString PlanbaseDocument::displayName() const
{
    if (!mPlanbase.name.isEmpty())
        return mPlanbase.name;
    if (!fileName().isEmpty())
        return QFileInfo(fileName()).fileName();
    return tr("Untitled");
}

QByteArray PlanbaseDocument::toXml() const
{
    return writePlanbase(mPlanbase);
}

QString PlanbaseDocument::fileSuffix() const
{
    return QStringLiteral(".planbase.xml");
}

void PlanbaseDocument::insertPlan(EditKey, int index, Plan plan)
{
    mPlanbase.plans.insert(mPlanbase.plans.begin() + index, std::move(plan));
    emit changed({PlanbaseChange::Kind::PlanAdded, index});
}

Plan PlanbaseDocument::takePlan(EditKey, int index)
{
    Plan plan = std::move(mPlanbase.plans.at(index));
    mPlanbase.plans.erase(mPlanbase.plans.begin() + index);
    emit changed({PlanbaseChange::Kind::PlanRemoved, index});
    return plan;
}

void PlanbaseDocument::setPlan(EditKey, int index, Plan plan)
{
    mPlanbase.plans.at(index) = std::move(plan);
    emit changed({PlanbaseChange::Kind::PlanChanged, index});
}

void PlanbaseDocument::movePlan(EditKey, int from, int to)
{
    if (from == to)
        return;
    Plan plan = std::move(mPlanbase.plans.at(from));
    mPlanbase.plans.erase(mPlanbase.plans.begin() + from);
    mPlanbase.plans.insert(mPlanbase.plans.begin() + to, std::move(plan));
    emit changed({PlanbaseChange::Kind::PlanMoved, from, to});
}

void PlanbaseDocument::setCondition(EditKey, const ElementPath &path, Condition condition)
{
    Plan &plan = mPlanbase.plans.at(path.plan);
    auto &list = path.variant >= 0 ? plan.variants.at(path.variant).conditions
                                   : plan.steps.at(path.step).conditions;
    list.at(path.condition) = std::move(condition);
    emit changed({PlanbaseChange::Kind::ElementChanged, path.plan, -1, path});
}

void PlanbaseDocument::setAction(EditKey, const ElementPath &path, Action action)
{
    mPlanbase.plans.at(path.plan).steps.at(path.step).actions.at(path.action) = std::move(action);
    emit changed({PlanbaseChange::Kind::ElementChanged, path.plan, -1, path});
}

void PlanbaseDocument::setProperties(EditKey, const QString &name, const QString &description)
{
    mPlanbase.name = name;
    mPlanbase.description = description;
    emit changed({PlanbaseChange::Kind::PropertiesChanged});
}

} // namespace sc
