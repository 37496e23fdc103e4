// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/situationio.h"

#include "engine/io/fieldio.h"
#include "engine/io/xmldocumentreader.h"
#include "engine/io/xmldocumentwriter.h"

#include <QHash>

#include <bit>
#include <utility>

namespace sc {

namespace {

using Presence = XmlDocumentReader::Presence;
constexpr Presence kRequired = Presence::Required;

class SituationParser
{
public:
    explicit SituationParser(XmlDocumentReader &reader) : r(reader) {}

    void read();
    Situation situation;

private:
    void readTeam(std::vector<Robot> &team, QStringView teamName);
    void readRobot(std::vector<Robot> &team, QHash<int, qint64> &lines, QStringView teamName);

    XmlDocumentReader &r;
    SourcePosition mBallCarrierAt;
};

void SituationParser::read()
{
    if (!r.readRootElement(u"situation"))
        return;
    r.checkAttributes({u"gamestate"});
    GameStates state;
    if (r.readGameStates(u"gamestate", &state, XmlDocumentReader::Presence::Optional, true))
        situation.gameState = GameState(std::countr_zero(state.bits()));
    bool field = false, ball = false, own = false, opponent = false, ballCarrier = false;
    const auto once = [&](bool &seen) {
        if (seen)
            r.repeatedElement();
        return !std::exchange(seen, true);
    };
    while (r.readNextChild()) {
        const QStringView name = r.name();
        if (name == u"field") {
            if (once(field))
                situation.field = readFieldElement(r);
        } else if (name == u"ball") {
            if (!once(ball))
                continue;
            r.checkAttributes({u"x", u"y"});
            Vec2 p = Vec2::Zero();
            r.readNumber(u"x", &p.x(), kRequired, -Field::kMaxCoordinate, Field::kMaxCoordinate);
            r.readNumber(u"y", &p.y(), kRequired, -Field::kMaxCoordinate, Field::kMaxCoordinate);
            situation.ball = p;
            r.readEmptyElement();
        } else if (name == u"own") {
            if (once(own))
                readTeam(situation.own, u"own");
        } else if (name == u"opponent") {
            if (once(opponent))
                readTeam(situation.opponents, u"opponent");
        } else if (name == u"ballcarrier") {
            if (!once(ballCarrier))
                continue;
            mBallCarrierAt = r.position();
            r.checkAttributes({u"id"});
            int id = 0;
            if (r.readInteger(u"id", &id, kRequired, 0))
                situation.ballCarrierId = id;
            r.readEmptyElement();
        } else {
            r.unknownElement(u"field, ball, own, opponent, ballcarrier");
        }
    }
    r.finish();
    if (r.hasStopped())
        return;
    if (situation.ballCarrierId && situation.indexOfOwn(*situation.ballCarrierId) < 0)
        r.error(mBallCarrierAt, QStringLiteral("ballcarrier id %1 is not one of the own robots")
                                    .arg(*situation.ballCarrierId));
    // Robots given by region stand at its centre on this situation's field,
    // which may be declared after them.
    const Field onField = situation.field.value_or(Field{});
    for (std::vector<Robot> *team : {&situation.own, &situation.opponents})
        for (Robot &robot : *team)
            if (robot.givenRegion)
                robot.position = onField.regionCenter(robot.givenRegion);
}

void SituationParser::readTeam(std::vector<Robot> &team, QStringView teamName)
{
    r.checkAttributes({});
    QHash<int, qint64> lines; // robot id -> line of its first <robot>
    r.readChildren(u"robot", [&] { readRobot(team, lines, teamName); });
}

void SituationParser::readRobot(std::vector<Robot> &team, QHash<int, qint64> &lines,
                                QStringView teamName)
{
    const SourcePosition at = r.position();
    r.checkAttributes({u"id", u"x", u"y", u"region"});
    Robot robot;
    if (r.readInteger(u"id", &robot.id, kRequired, 0)) {
        if (const auto first = lines.constFind(robot.id); first != lines.constEnd())
            r.error(at, QStringLiteral("%1 robot id %2 is given twice (first on line %3)")
                            .arg(teamName, QString::number(robot.id), QString::number(*first)));
        else
            lines.insert(robot.id, at.line);
    }
    const bool byRegion = r.hasAttribute(u"region");
    const bool byPosition = r.hasAttribute(u"x") || r.hasAttribute(u"y");
    if (byRegion && byPosition) {
        r.error(at, QStringLiteral("<robot> gives both x/y and region; give one of them"));
    } else if (byRegion) {
        int region = 0;
        if (r.readInteger(u"region", &region, kRequired)) {
            if (region < 1 || region > kRegionCount)
                r.error(at,
                        QStringLiteral("attribute 'region' on <robot>: region %1 is outside 1-%2")
                            .arg(QString::number(region), QString::number(kRegionCount)));
            else
                robot.givenRegion = region;
        }
    } else if (byPosition) {
        r.readNumber(u"x", &robot.position.x(), kRequired, -Field::kMaxCoordinate,
                     Field::kMaxCoordinate);
        r.readNumber(u"y", &robot.position.y(), kRequired, -Field::kMaxCoordinate,
                     Field::kMaxCoordinate);
    } else {
        r.error(at, QStringLiteral("<robot> needs a position: x and y, or region"));
    }
    team.push_back(robot);
    r.readEmptyElement();
}

void writeTeam(XmlDocumentWriter &w, const QString &element, const std::vector<Robot> &team)
{
    if (team.empty())
        return;
    w.startElement(element);
    for (const Robot &robot : team) {
        w.emptyElement(QStringLiteral("robot"));
        w.attribute(QStringLiteral("id"), robot.id);
        if (robot.givenRegion) {
            w.attribute(QStringLiteral("region"), robot.givenRegion);
        } else {
            w.attribute(QStringLiteral("x"), robot.position.x());
            w.attribute(QStringLiteral("y"), robot.position.y());
        }
    }
    w.endElement();
}

} // namespace

SituationReadResult readSituation(const QByteArray &data, const QString &fileName)
{
    auto [situation, diagnostics] =
        readXmlDocument<Situation>(data, fileName, [](XmlDocumentReader &reader) {
            SituationParser parser(reader);
            parser.read();
            return std::move(parser.situation);
        });
    return {std::move(situation), std::move(diagnostics)};
}

SituationReadResult readSituationFile(const QString &path)
{
    return readXmlFile<SituationReadResult>(path, readSituation);
}

QByteArray writeSituation(const Situation &situation)
{
    XmlDocumentWriter w;
    w.startElement(QStringLiteral("situation"));
    if (situation.gameState != GameState::Running)
        w.attribute(QStringLiteral("gamestate"), gameStateName(situation.gameState));
    writeFieldElement(w, situation.field);
    if (situation.ball) {
        w.emptyElement(QStringLiteral("ball"));
        w.attribute(QStringLiteral("x"), situation.ball->x());
        w.attribute(QStringLiteral("y"), situation.ball->y());
    }
    writeTeam(w, QStringLiteral("own"), situation.own);
    writeTeam(w, QStringLiteral("opponent"), situation.opponents);
    if (situation.ballCarrierId) {
        w.emptyElement(QStringLiteral("ballcarrier"));
        w.attribute(QStringLiteral("id"), *situation.ballCarrierId);
    }
    return w.finish();
}

} // namespace sc
