// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/planbasereader.h"

#include "engine/io/fieldio.h"
#include "engine/io/planbasevalidator.h"
#include "engine/io/xmldocumentreader.h"

#include <QVarLengthArray>

#include <algorithm>
#include <utility>

namespace sc {

namespace {

using Presence = XmlDocumentReader::Presence;
constexpr Presence kRequired = Presence::Required;
constexpr Presence kOptional = Presence::Optional;

using Location = XmlDocumentReader::Location;

/// Where every element of the planbase is, in document order. Looked up
/// (after one sort) only when the validator has found something.
class SourceMap
{
public:
    void add(const ElementPath &path, Location location) { mEntries.push_back({path, location}); }
    void setRoot(Location location) { mRoot = location; }

    /// The element at @p path, or the nearest enclosing one.
    Location find(ElementPath path)
    {
        if (!mSorted) {
            std::sort(mEntries.begin(), mEntries.end());
            mSorted = true;
        }
        for (;;) {
            const auto it = std::lower_bound(mEntries.begin(), mEntries.end(), Entry{path, {}});
            if (it != mEntries.end() && it->path == path)
                return it->location;
            if (path.action >= 0 || path.condition >= 0)
                path.action = path.condition = -1;
            else if (path.step >= 0 || path.variant >= 0)
                path.step = path.variant = -1;
            else
                return mRoot;
        }
    }

private:
    struct Entry
    {
        ElementPath path;
        Location location;
        bool operator<(const Entry &o) const { return path < o.path; }
    };
    std::vector<Entry> mEntries;
    Location mRoot = 0;
    bool mSorted = false;
};

/// Reading problems inside a plan would make the validator repeat them in
/// other words (a role whose element was misspelt is "unbound"), so a plan
/// with reading problems is not validated, and its name only if its start
/// tag was fine.
struct PlanHealth
{
    bool tagBad = false;
    bool bad = false;
};

class PlanbaseParser
{
public:
    /// Whether to note where each element is, for locate().
    enum class Locations
    {
        Skip,
        Record
    };

    PlanbaseParser(XmlDocumentReader &reader, Locations locations)
        : r(reader), mRecord(locations == Locations::Record)
    {
    }

    /// Reads the document; with @p lastPlan >= 0, only up to that plan.
    void read(int lastPlan = -1);
    /// The semantic issues, of the plans that read cleanly.
    std::vector<ValidationIssue> issues() const;
    /// Where each of @p issues is, in document order; needs Locations::Record.
    std::vector<std::pair<SourcePosition, QString>>
    locate(const std::vector<ValidationIssue> &issues);

    Planbase planbase;

private:
    void readPlan();
    void readVariant(Plan &plan, int p);
    void readStep(Plan &plan, int p);
    std::optional<Condition> readCondition();
    std::optional<Action> readAction();
    void readDescription(QString *out, bool *seen);
    void readTags(Plan &plan);
    void readNote(Step &step, bool *seen);
    bool readRole(QStringView attribute, QString *out);

    XmlDocumentReader &r;
    const bool mRecord;
    QVarLengthArray<QString, 16> mRoles; ///< of the current plan, shared by its elements
    SourceMap mMap;
    std::vector<PlanHealth> mHealth;
};

constexpr QStringView kConditionElements = u"ballcarrier, player, passlinefree, free, opponents, "
                                           u"teammates, gamestate";
constexpr QStringView kActionElements = u"dribble, pass, goalshot, move";

void PlanbaseParser::read(int lastPlan)
{
    if (!r.readRootElement(u"planbase"))
        return;
    if (mRecord)
        mMap.setRoot(r.location());
    r.checkAttributes({u"name", u"format"});
    r.readString(u"name", &planbase.name, kOptional);
    r.checkFormat(Planbase::kFormat, kOptional);
    bool description = false;
    bool field = false;
    while (r.readNextChild()) {
        const QStringView name = r.name();
        if (name == u"plan") {
            if (lastPlan >= 0 && int(planbase.plans.size()) > lastPlan)
                return; // locating issues: the rest does not matter
            readPlan();
        } else if (name == u"description") {
            readDescription(&planbase.description, &description);
        } else if (name == u"field") {
            if (std::exchange(field, true))
                r.repeatedElement();
            else
                planbase.field = readFieldElement(r);
        } else {
            r.unknownElement(u"description, field, plan");
        }
    }
    r.finish();
}

void PlanbaseParser::readDescription(QString *out, bool *seen)
{
    if (*seen) {
        r.repeatedElement();
        return;
    }
    *seen = true;
    r.checkAttributes({});
    *out = r.readText();
}

void PlanbaseParser::readTags(Plan &plan)
{
    const auto value = r.attributeValue(u"tags", kOptional);
    if (!value)
        return;
    plan.tags = splitTags(*value);
    // An attribute without a tag would not come back when written.
    if (plan.tags.isEmpty())
        r.error(QStringLiteral("attribute 'tags' of <plan> names no tag; leave it out instead"));
}

void PlanbaseParser::readNote(Step &step, bool *seen)
{
    if (std::exchange(*seen, true)) {
        r.repeatedElement();
        return;
    }
    r.checkAttributes({});
    const SourcePosition at = r.position();
    step.note = r.readText();
    // Blank would not come back when written; the length is the validator's.
    if (step.note.trimmed().isEmpty())
        r.error(at, QStringLiteral("<note> is empty; leave it out instead"));
}

void PlanbaseParser::readPlan()
{
    const int p = int(planbase.plans.size());
    Plan &plan = planbase.plans.emplace_back();
    PlanHealth &health = mHealth.emplace_back();
    mRoles.clear();
    if (mRecord)
        mMap.add(ElementPath::ofPlan(p), r.location());
    const int errorsBefore = r.errorCount();
    r.checkAttributes({u"name", u"tags"});
    r.readString(u"name", &plan.name, kRequired);
    health.tagBad = r.errorCount() > errorsBefore;
    readTags(plan);
    bool description = false;
    while (r.readNextChild()) {
        const QStringView name = r.name();
        if (name == u"variant")
            readVariant(plan, p);
        else if (name == u"step")
            readStep(plan, p);
        else if (name == u"description")
            readDescription(&plan.description, &description);
        else
            r.unknownElement(u"description, variant, step");
    }
    health.bad = r.errorCount() > errorsBefore;
}

void PlanbaseParser::readVariant(Plan &plan, int p)
{
    const int v = int(plan.variants.size());
    Variant &variant = plan.variants.emplace_back();
    if (mRecord)
        mMap.add(ElementPath::ofVariant(p, v), r.location());
    r.checkAttributes({});
    while (r.readNextChild()) {
        const Location at = r.location();
        if (auto c = readCondition()) {
            if (mRecord)
                mMap.add(ElementPath::ofVariantCondition(p, v, int(variant.conditions.size())), at);
            variant.conditions.push_back(std::move(*c));
        }
    }
}

void PlanbaseParser::readStep(Plan &plan, int p)
{
    const int s = int(plan.steps.size());
    Step &step = plan.steps.emplace_back();
    if (mRecord)
        mMap.add(ElementPath::ofStep(p, s), r.location());
    r.checkAttributes({});
    bool conditions = false;
    bool actions = false;
    bool note = false;
    while (r.readNextChild()) {
        const QStringView name = r.name();
        if (name == u"note") {
            readNote(step, &note);
        } else if (name == u"conditions" && !conditions) {
            conditions = true;
            r.checkAttributes({});
            while (r.readNextChild()) {
                const Location at = r.location();
                if (auto c = readCondition()) {
                    if (mRecord)
                        mMap.add(ElementPath::ofStepCondition(p, s, int(step.conditions.size())),
                                 at);
                    step.conditions.push_back(std::move(*c));
                }
            }
        } else if (name == u"actions" && !actions) {
            actions = true;
            r.checkAttributes({});
            while (r.readNextChild()) {
                const Location at = r.location();
                if (auto a = readAction()) {
                    if (mRecord)
                        mMap.add(ElementPath::ofAction(p, s, int(step.actions.size())), at);
                    step.actions.push_back(std::move(*a));
                }
            }
        } else if (name == u"conditions" || name == u"actions") {
            r.repeatedElement();
        } else {
            r.unknownElement(u"note, conditions, actions");
        }
    }
}

bool PlanbaseParser::readRole(QStringView attribute, QString *out)
{
    // A plan names its few roles over and over: share one string per role.
    const auto value = r.attributeValue(attribute, kRequired);
    if (!value)
        return false;
    const auto known = std::find(mRoles.begin(), mRoles.end(), *value);
    if (known != mRoles.end()) {
        *out = *known;
    } else {
        *out = value->toString();
        if (mRoles.size() < 16) // bounded: a hostile plan may have thousands
            mRoles.push_back(*out);
    }
    return true;
}

std::optional<Condition> PlanbaseParser::readCondition()
{
    // Elements with bad attributes are kept (with defaults), so that the
    // plan's shape stays what the file says.
    const QStringView name = r.name();
    std::optional<Condition> condition;
    if (name == u"ballcarrier" || name == u"player") {
        r.checkAttributes({u"role", u"regions"});
        QString role;
        RegionSet regions;
        readRole(u"role", &role);
        r.readRegions(u"regions", &regions, kRequired);
        if (name == u"ballcarrier")
            condition = BallCarrierCondition{role, regions};
        else
            condition = PlayerCondition{role, regions};
    } else if (name == u"passlinefree") {
        r.checkAttributes({u"from", u"to", u"clearance"});
        PassLineFreeCondition c;
        readRole(u"from", &c.from);
        readRole(u"to", &c.to);
        r.readNumber(u"clearance", &c.clearance, kOptional, -Field::kMaxCoordinate,
                     Field::kMaxCoordinate);
        condition = c;
    } else if (name == u"free") {
        r.checkAttributes({u"role", u"radius"});
        FreeCondition c;
        readRole(u"role", &c.role);
        r.readNumber(u"radius", &c.radius, kOptional, -Field::kMaxCoordinate,
                     Field::kMaxCoordinate);
        condition = c;
    } else if (name == u"opponents" || name == u"teammates") {
        r.checkAttributes({u"regions", u"min", u"max"});
        CountCondition c;
        r.readRegions(u"regions", &c.regions, kRequired);
        // Never negative in a document: -1 is how the model says "unbounded".
        r.readInteger(u"min", &c.min, kOptional, 0);
        r.readInteger(u"max", &c.max, kOptional, 0);
        if (name == u"opponents")
            condition = OpponentsCondition{c};
        else
            condition = TeammatesCondition{c};
    } else if (name == u"gamestate") {
        r.checkAttributes({u"is"});
        GameStateCondition c;
        r.readGameStates(u"is", &c.states, kRequired);
        condition = c;
    } else {
        r.unknownElement(kConditionElements);
        return std::nullopt;
    }
    r.readEmptyElement();
    return condition;
}

std::optional<Action> PlanbaseParser::readAction()
{
    const QStringView name = r.name();
    std::optional<Action> action;
    if (name == u"dribble" || name == u"move") {
        r.checkAttributes({u"role", u"to"});
        QString role;
        int to = 0;
        readRole(u"role", &role);
        r.readInteger(u"to", &to, kRequired);
        if (name == u"dribble")
            action = DribbleAction{role, to};
        else
            action = MoveAction{role, to};
    } else if (name == u"pass") {
        r.checkAttributes({u"from", u"to"});
        PassAction a;
        readRole(u"from", &a.from);
        readRole(u"to", &a.to);
        action = a;
    } else if (name == u"goalshot") {
        r.checkAttributes({u"role"});
        GoalshotAction a;
        readRole(u"role", &a.role);
        action = a;
    } else {
        r.unknownElement(kActionElements);
        return std::nullopt;
    }
    r.readEmptyElement();
    return action;
}

std::vector<ValidationIssue> PlanbaseParser::issues() const
{
    std::vector<ValidationIssue> issues;
    for (ValidationIssue &issue : validatePlanNames(planbase))
        if (!mHealth[issue.path.plan].tagBad)
            issues.push_back(std::move(issue));
    for (int p = 0; p < int(planbase.plans.size()); ++p) {
        if (mHealth[p].bad)
            continue;
        std::vector<ValidationIssue> plan = validatePlan(planbase, p);
        std::move(plan.begin(), plan.end(), std::back_inserter(issues));
    }
    return issues;
}

std::vector<std::pair<SourcePosition, QString>>
PlanbaseParser::locate(const std::vector<ValidationIssue> &issues)
{
    // Positions are cheapest to find in document order.
    std::vector<std::pair<Location, const ValidationIssue *>> located;
    located.reserve(issues.size());
    for (const ValidationIssue &issue : issues)
        located.emplace_back(mMap.find(issue.path), &issue);
    std::stable_sort(located.begin(), located.end(),
                     [](const auto &a, const auto &b) { return a.first < b.first; });
    std::vector<std::pair<SourcePosition, QString>> out;
    out.reserve(std::min<size_t>(located.size(), XmlDocumentReader::kMaxDiagnostics + 1));
    for (const auto &[location, issue] : located) {
        if (out.size() > size_t(XmlDocumentReader::kMaxDiagnostics))
            break; // too many errors anyway
        out.emplace_back(r.positionOf(location), issue->message);
    }
    return out;
}

} // namespace

PlanbaseReadResult readPlanbase(const QByteArray &data, const QString &fileName,
                                PlanbaseRules rules)
{
    auto [planbase, diagnostics] =
        readXmlDocument<Planbase>(data, fileName, [&](XmlDocumentReader &reader) {
            PlanbaseParser parser(reader, PlanbaseParser::Locations::Skip);
            parser.read();
            if (reader.hasStopped()) // the model is incomplete
                return std::move(parser.planbase);
            const std::vector<ValidationIssue> issues = parser.issues();
            if (!issues.empty()) {
                // Only now read again, noting where every element is: a valid
                // planbase needs no such table, and a big one costs time and memory.
                const auto byPlan = [](const ValidationIssue &a, const ValidationIssue &b) {
                    return a.path.plan < b.path.plan;
                };
                XmlDocumentReader again(data, fileName);
                PlanbaseParser located(again, PlanbaseParser::Locations::Record);
                located.read(std::max_element(issues.begin(), issues.end(), byPlan)->path.plan);
                for (const auto &[position, message] : located.locate(issues)) {
                    if (rules == PlanbaseRules::Enforce)
                        reader.error(position, message);
                    else
                        reader.warning(position, message);
                }
            }
            return std::move(parser.planbase);
        });
    return {std::move(planbase), std::move(diagnostics)};
}

PlanbaseReadResult readPlanbaseFile(const QString &path, PlanbaseRules rules)
{
    return readXmlFile<PlanbaseReadResult>(
        path, [rules](const QByteArray &data, const QString &fileName) {
            return readPlanbase(data, fileName, rules);
        });
}

} // namespace sc
