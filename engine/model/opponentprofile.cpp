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
            r.readChildren(u"rule", [&] { readRule(r, profile); });
            r.finish();
            return profile;
        });
    return {std::move(profile), std::move(diagnostics)};
}

OpponentReadResult readOpponentFile(const QString &path)
{
    return readXmlFile<OpponentReadResult>(path, readOpponent);
}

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
    return w.finish();
}

} // namespace sc
