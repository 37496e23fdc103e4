// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/opponentprofile.h"

#include "engine/io/messagetext.h"
#include "engine/io/xmldocumentreader.h"
#include "engine/io/xmldocumentwriter.h"

namespace sc {

double OpponentProfile::successFor(ActionKind kind, int targetRegion, int fromRegion) const
{
    if (kind == ActionKind::Move)
        return 1;
    for (const Rule &rule : rules)
        if (rule.kind == kind && (!rule.regions || rule.regions->contains(targetRegion)) &&
            (!rule.from || (fromRegion > 0 && rule.from->contains(fromRegion))))
            return rule.success;
    return kDefaultSuccess;
}

QString roleName(OpponentProfile::Role role)
{
    using Role = OpponentProfile::Role;
    switch (role) {
    case Role::Keeper:
        return QStringLiteral("keeper");
    case Role::Mark:
        return QStringLiteral("mark");
    case Role::Zone:
        return QStringLiteral("zone");
    case Role::Press:
        return QStringLiteral("press");
    case Role::Stand:
        break;
    }
    return QStringLiteral("stand");
}

namespace {

using Presence = XmlDocumentReader::Presence;

void readRule(XmlDocumentReader &r, OpponentProfile &profile)
{
    r.checkAttributes({u"kind", u"regions", u"success", u"from"});
    OpponentProfile::Rule rule;
    bool ok = true;
    QString kind;
    if (r.readString(u"kind", &kind, Presence::Required)) {
        if (kind == u"dribble") {
            rule.kind = ActionKind::Dribble;
        } else if (kind == u"pass") {
            rule.kind = ActionKind::Pass;
        } else if (kind == u"goalshot") {
            rule.kind = ActionKind::Goalshot;
        } else {
            r.error(QStringLiteral("attribute 'kind' on <rule>: expected dribble, pass or "
                                   "goalshot, got %1%2")
                        .arg(quoted(kind), kind == u"move" ? QStringLiteral(" (a move always "
                                                                            "succeeds)")
                                                           : QString()));
            ok = false;
        }
    } else {
        ok = false;
    }
    if (r.hasAttribute(u"regions")) {
        RegionSet regions;
        if (r.readRegions(u"regions", &regions, Presence::Required))
            rule.regions = regions;
        else
            ok = false;
    }
    if (r.hasAttribute(u"from")) {
        RegionSet from;
        if (r.readRegions(u"from", &from, Presence::Required))
            rule.from = from;
        else
            ok = false;
    }
    if (r.readNumber(u"success", &rule.success, Presence::Required)) {
        if (rule.success < 0 || rule.success > 1) {
            r.error(QStringLiteral("attribute 'success' on <rule>: %1 is outside 0-1")
                        .arg(XmlDocumentWriter::formatNumber(rule.success)));
            ok = false;
        }
    } else {
        ok = false;
    }
    if (ok)
        profile.rules.push_back(rule);
    r.readEmptyElement();
}

using Role = OpponentProfile::Role;

std::optional<Role> parseRole(QStringView text)
{
    for (Role role : {Role::Keeper, Role::Mark, Role::Zone, Role::Press, Role::Stand})
        if (text == roleName(role))
            return role;
    return std::nullopt;
}

/// The attributes every behaviour element shares, besides its own.
constexpr std::initializer_list<QStringView> kBehaviourAttributes = {
    u"behaviour", u"speed", u"reaction", u"distance", u"target", u"regions"};

/// An attribute @p name that @p role has no use for is an error: a typo in
/// the role would otherwise go unnoticed.
bool refuseFor(XmlDocumentReader &r, Role role, QStringView name, const QString &why)
{
    if (!r.hasAttribute(name))
        return true;
    r.error(QStringLiteral("attribute '%1' on %2: %3 (behaviour %4)")
                .arg(name, r.elementLabel(), why, roleName(role)));
    return false;
}

/// Which attributes make sense for which role (docs/formats.md).
bool checkRoleAttributes(XmlDocumentReader &r, Role role)
{
    bool ok = true;
    if (role == Role::Stand) {
        ok &= refuseFor(r, role, u"speed", QStringLiteral("a robot that stands does not move"));
        ok &= refuseFor(r, role, u"reaction", QStringLiteral("a robot that stands does not react"));
    }
    if (role == Role::Zone || role == Role::Stand)
        ok &= refuseFor(r, role, u"distance",
                        QStringLiteral("only keeper, mark and press keep a distance"));
    if (role != Role::Mark)
        ok &= refuseFor(r, role, u"target", QStringLiteral("only a marker has a target"));
    if (role != Role::Zone)
        ok &= refuseFor(r, role, u"regions", QStringLiteral("only a zone holds regions"));
    return ok;
}

/// One optional number attribute into @p out.
bool readOptionalNumber(XmlDocumentReader &r, QStringView name, std::optional<double> &out,
                        double minimum, double maximum)
{
    if (!r.hasAttribute(name))
        return true;
    double value = 0;
    if (!r.readNumber(name, &value, Presence::Required, minimum, maximum))
        return false;
    out = value;
    return true;
}

/// The behaviour attributes of the current element; false (reported) if any is bad.
bool readBehaviour(XmlDocumentReader &r, OpponentProfile::Behaviour &b)
{
    QString name;
    if (!r.readString(u"behaviour", &name, Presence::Required))
        return false;
    const std::optional<Role> role = parseRole(name);
    if (!role) {
        r.error(QStringLiteral("attribute 'behaviour' on %1: expected keeper, mark, zone, press "
                               "or stand, got %2")
                    .arg(r.elementLabel(), quoted(name)));
        return false;
    }
    b.role = *role;
    bool ok = checkRoleAttributes(r, b.role);
    ok &= readOptionalNumber(r, u"speed", b.speed, 1, OpponentProfile::kMaxSpeed);
    ok &= readOptionalNumber(r, u"reaction", b.reaction, 0, OpponentProfile::kMaxReaction);
    ok &= readOptionalNumber(r, u"distance", b.distance, 0, OpponentProfile::kMaxDistance);
    if (b.role == Role::Mark && r.hasAttribute(u"target")) {
        qint64 target = 0;
        if (r.readInteger(u"target", &target, Presence::Required, 0, OpponentProfile::kMaxRobotId))
            b.target = int(target);
        else
            ok = false;
    }
    if (b.role == Role::Zone) {
        RegionSet regions;
        if (r.readRegions(u"regions", &regions, Presence::Required) && !regions.isEmpty())
            b.regions = regions;
        else
            ok = false;
    }
    return ok;
}

void readRobot(XmlDocumentReader &r, OpponentProfile::Defence &defence)
{
    r.checkAttributes(
        {u"id", u"behaviour", u"speed", u"reaction", u"distance", u"target", u"regions"});
    OpponentProfile::RobotBehaviour robot;
    qint64 id = 0;
    bool ok = r.readInteger(u"id", &id, Presence::Required, 0, OpponentProfile::kMaxRobotId);
    robot.id = int(id);
    ok &= readBehaviour(r, robot.behaviour);
    for (const OpponentProfile::RobotBehaviour &other : defence.robots)
        if (ok && other.id == robot.id) {
            r.error(QStringLiteral("attribute 'id' on <robot>: robot %1 has a behaviour already")
                        .arg(robot.id));
            ok = false;
        }
    if (ok)
        defence.robots.push_back(robot);
    r.readEmptyElement();
}

void readAssign(XmlDocumentReader &r, OpponentProfile::Defence &defence)
{
    r.checkAttributes(
        {u"count", u"behaviour", u"speed", u"reaction", u"distance", u"target", u"regions"});
    OpponentProfile::AssignRule rule;
    bool ok = true;
    if (r.hasAttribute(u"count")) {
        qint64 count = 1;
        ok = r.readInteger(u"count", &count, Presence::Required, 1,
                           OpponentProfile::kMaxRobotId + 1);
        rule.count = int(count);
    }
    ok &= readBehaviour(r, rule.behaviour);
    if (ok)
        defence.rules.push_back(rule);
    r.readEmptyElement();
}

void readOthers(XmlDocumentReader &r, OpponentProfile::Defence &defence)
{
    r.checkAttributes(kBehaviourAttributes);
    OpponentProfile::Behaviour others;
    if (readBehaviour(r, others))
        defence.others = others;
    r.readEmptyElement();
}

void readDefence(XmlDocumentReader &r, OpponentProfile &profile)
{
    r.checkAttributes({});
    OpponentProfile::Defence defence;
    bool othersSeen = false;
    while (r.readNextChild()) {
        if (r.name() == u"robot") {
            readRobot(r, defence);
        } else if (r.name() == u"assign") {
            readAssign(r, defence);
        } else if (r.name() == u"others") {
            if (othersSeen) {
                r.repeatedElement();
                continue;
            }
            othersSeen = true;
            readOthers(r, defence);
        } else {
            r.unknownElement(u"robot, assign, others");
        }
    }
    profile.defence = std::move(defence);
}

} // namespace

OpponentReadResult readOpponent(const QByteArray &data, const QString &fileName)
{
    auto [profile, diagnostics] =
        readXmlDocument<OpponentProfile>(data, fileName, [](XmlDocumentReader &r) {
            OpponentProfile profile;
            if (!r.readRootElement(u"opponent"))
                return profile;
            r.checkAttributes({u"name"});
            r.readString(u"name", &profile.name, Presence::Optional);
            bool defenceSeen = false;
            while (r.readNextChild()) {
                if (r.name() == u"rule") {
                    readRule(r, profile);
                } else if (r.name() != u"defence") {
                    r.unknownElement(u"rule, defence");
                } else if (defenceSeen) {
                    r.repeatedElement();
                } else {
                    defenceSeen = true;
                    readDefence(r, profile);
                }
            }
            r.finish();
            return profile;
        });
    return {std::move(profile), std::move(diagnostics)};
}

OpponentReadResult readOpponentFile(const QString &path)
{
    return readXmlFile<OpponentReadResult>(path, readOpponent);
}

namespace {

/// The behaviour attributes in canonical order (the numbers only when set).
void writeBehaviour(XmlDocumentWriter &w, const OpponentProfile::Behaviour &b)
{
    w.attribute(QStringLiteral("behaviour"), roleName(b.role));
    if (b.target)
        w.attribute(QStringLiteral("target"), *b.target);
    if (b.regions)
        w.attribute(QStringLiteral("regions"), b.regions->toString());
    if (b.distance)
        w.attribute(QStringLiteral("distance"), *b.distance);
    if (b.speed)
        w.attribute(QStringLiteral("speed"), *b.speed);
    if (b.reaction)
        w.attribute(QStringLiteral("reaction"), *b.reaction);
}

void writeDefence(XmlDocumentWriter &w, const OpponentProfile::Defence &defence)
{
    w.startElement(QStringLiteral("defence"));
    for (const OpponentProfile::RobotBehaviour &robot : defence.robots) {
        w.emptyElement(QStringLiteral("robot"));
        w.attribute(QStringLiteral("id"), robot.id);
        writeBehaviour(w, robot.behaviour);
    }
    for (const OpponentProfile::AssignRule &rule : defence.rules) {
        w.emptyElement(QStringLiteral("assign"));
        if (rule.count != 1)
            w.attribute(QStringLiteral("count"), rule.count);
        writeBehaviour(w, rule.behaviour);
    }
    if (defence.others) {
        w.emptyElement(QStringLiteral("others"));
        writeBehaviour(w, *defence.others);
    }
    w.endElement();
}

} // namespace

QByteArray writeOpponent(const OpponentProfile &profile)
{
    XmlDocumentWriter w;
    w.startElement(QStringLiteral("opponent"));
    if (!profile.name.isEmpty())
        w.attribute(QStringLiteral("name"), profile.name);
    for (const OpponentProfile::Rule &rule : profile.rules) {
        w.emptyElement(QStringLiteral("rule"));
        w.attribute(QStringLiteral("kind"), actionKindName(rule.kind));
        if (rule.regions)
            w.attribute(QStringLiteral("regions"), rule.regions->toString());
        w.attribute(QStringLiteral("success"), rule.success);
        if (rule.from)
            w.attribute(QStringLiteral("from"), rule.from->toString());
    }
    if (profile.defence)
        writeDefence(w, *profile.defence);
    return w.finish();
}

} // namespace sc
