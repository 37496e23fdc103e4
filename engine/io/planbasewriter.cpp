// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/planbasewriter.h"

#include "engine/io/fieldio.h"
#include "engine/io/xmldocumentwriter.h"

namespace sc {

namespace {

template <class... Ts> struct Overloaded : Ts...
{
    using Ts::operator()...;
};
// Clang 14 does not deduce aggregate template arguments (P1816): say how.
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

void writeCount(XmlDocumentWriter &w, const QString &element, const CountCondition &c)
{
    w.emptyElement(element);
    w.attribute(QStringLiteral("regions"), c.regions.toString());
    if (c.min != 0)
        w.attribute(QStringLiteral("min"), c.min);
    if (c.max != CountCondition::kUnbounded)
        w.attribute(QStringLiteral("max"), c.max);
}

void writeCondition(XmlDocumentWriter &w, const Condition &condition)
{
    const QString element = conditionElementName(condition);
    std::visit(Overloaded{
                   [&](const BallCarrierCondition &c) {
                       w.emptyElement(element);
                       w.attribute(QStringLiteral("role"), c.role);
                       w.attribute(QStringLiteral("regions"), c.regions.toString());
                   },
                   [&](const PlayerCondition &c) {
                       w.emptyElement(element);
                       w.attribute(QStringLiteral("role"), c.role);
                       w.attribute(QStringLiteral("regions"), c.regions.toString());
                   },
                   [&](const PassLineFreeCondition &c) {
                       w.emptyElement(element);
                       w.attribute(QStringLiteral("from"), c.from);
                       w.attribute(QStringLiteral("to"), c.to);
                       if (c.clearance != PassLineFreeCondition::kDefaultClearance)
                           w.attribute(QStringLiteral("clearance"), c.clearance);
                   },
                   [&](const FreeCondition &c) {
                       w.emptyElement(element);
                       w.attribute(QStringLiteral("role"), c.role);
                       if (c.radius != FreeCondition::kDefaultRadius)
                           w.attribute(QStringLiteral("radius"), c.radius);
                   },
                   [&](const CountCondition &c) { writeCount(w, element, c); },
                   [&](const GameStateCondition &c) {
                       w.emptyElement(element);
                       w.attribute(QStringLiteral("is"), c.states.toString());
                   },
               },
               condition);
}

void writeAction(XmlDocumentWriter &w, const Action &action)
{
    w.emptyElement(actionElementName(action));
    std::visit(Overloaded{
                   [&](const DribbleAction &a) {
                       w.attribute(QStringLiteral("role"), a.role);
                       w.attribute(QStringLiteral("to"), a.to);
                   },
                   [&](const PassAction &a) {
                       w.attribute(QStringLiteral("from"), a.from);
                       w.attribute(QStringLiteral("to"), a.to);
                   },
                   [&](const GoalshotAction &a) { w.attribute(QStringLiteral("role"), a.role); },
                   [&](const MoveAction &a) {
                       w.attribute(QStringLiteral("role"), a.role);
                       w.attribute(QStringLiteral("to"), a.to);
                   },
               },
               action);
}

void writeStep(XmlDocumentWriter &w, const Step &step)
{
    w.startElement(QStringLiteral("step"));
    if (!step.note.isEmpty())
        w.textElement(QStringLiteral("note"), step.note);
    if (!step.conditions.empty()) {
        w.startElement(QStringLiteral("conditions"));
        for (const Condition &c : step.conditions)
            writeCondition(w, c);
        w.endElement();
    }
    if (!step.actions.empty()) {
        w.startElement(QStringLiteral("actions"));
        for (const Action &a : step.actions)
            writeAction(w, a);
        w.endElement();
    }
    w.endElement();
}

void writePlan(XmlDocumentWriter &w, const Plan &plan)
{
    w.startElement(QStringLiteral("plan"));
    w.attribute(QStringLiteral("name"), plan.name);
    if (!plan.tags.isEmpty())
        w.attribute(QStringLiteral("tags"), plan.tags.join(u' '));
    if (!plan.description.isEmpty())
        w.textElement(QStringLiteral("description"), plan.description);
    for (const Variant &variant : plan.variants) {
        w.startElement(QStringLiteral("variant"));
        for (const Condition &c : variant.conditions)
            writeCondition(w, c);
        w.endElement();
    }
    for (const Step &step : plan.steps)
        writeStep(w, step);
    w.endElement();
}

} // namespace

QByteArray writePlanbase(const Planbase &planbase)
{
    XmlDocumentWriter w;
    w.startElement(QStringLiteral("planbase"));
    if (!planbase.name.isEmpty())
        w.attribute(QStringLiteral("name"), planbase.name);
    w.attribute(QStringLiteral("format"), Planbase::kFormat);
    if (!planbase.description.isEmpty())
        w.textElement(QStringLiteral("description"), planbase.description);
    writeFieldElement(w, planbase.field);
    for (const Plan &plan : planbase.plans)
        writePlan(w, plan);
    return w.finish();
}

} // namespace sc
