// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/documents/situationdocument.h"

#include "engine/io/situationio.h"

#include <QFileInfo>

#include <algorithm>
#include <utility>

namespace sc {

SituationDocument::SituationDocument(Situation situation, const QString &fileName, QObject *parent)
    : Document(fileName, parent), mSituation(std::move(situation))
{
}

SituationDocument::~SituationDocument() = default;

std::unique_ptr<SituationDocument> SituationDocument::load(const QString &fileName,
                                                           Diagnostics *diagnostics)
{
    SituationReadResult result = readSituationFile(fileName);
    if (diagnostics)
        *diagnostics = result.diagnostics;
    if (!result.value)
        return nullptr;
    return std::make_unique<SituationDocument>(std::move(*result.value), fileName);
}

Situation SituationDocument::kickOff(const Field &field)
{
    // Places as fractions of the half length and half width, own goal on the left.
    const double hx = field.length / 2, hy = field.width / 2;
    auto at = [hx, hy](int id, double fx, double fy) {
        return Robot{id, Vec2(fx * hx, fy * hy), 0};
    };
    Situation s;
    s.ball = Vec2::Zero();
    s.own = {at(0, -0.955, 0),   at(1, -0.667, 0.333), at(2, -0.667, -0.333),
             at(3, -0.333, 0.6), at(4, -150 / hx, 0),  at(5, -0.333, -0.6)};
    s.opponents = {at(0, 0.955, 0),   at(1, 0.667, 0.333), at(2, 0.667, -0.333),
                   at(3, 0.333, 0.6), at(4, 0.333, -0.6),  at(5, 0.178, 0)};
    return s;
}

const std::vector<Robot> &SituationDocument::robots(Team team) const
{
    return team == Team::Own ? mSituation.own : mSituation.opponents;
}

std::vector<Robot> &SituationDocument::robotsOf(Team team)
{
    return team == Team::Own ? mSituation.own : mSituation.opponents;
}

int SituationDocument::indexOf(Team team, int id) const
{
    const auto &list = robots(team);
    for (int i = 0; i < int(list.size()); ++i)
        if (list[std::size_t(i)].id == id)
            return i;
    return -1;
}

const Robot *SituationDocument::robot(Team team, int id) const
{
    const int index = indexOf(team, id);
    return index < 0 ? nullptr : &robots(team)[std::size_t(index)];
}

int SituationDocument::lowestFreeId(Team team) const
{
    int id = 0;
    while (indexOf(team, id) >= 0)
        ++id;
    return id;
}

QString SituationDocument::displayName() const
{
    if (fileName().isEmpty())
        return tr("New situation");
    QString name = QFileInfo(fileName()).fileName();
    for (const QString &suffix : {QStringLiteral(".situation.xml"), QStringLiteral(".xml")})
        if (name.endsWith(suffix) && name.size() > suffix.size())
            return name.chopped(suffix.size());
    return name;
}

QByteArray SituationDocument::toXml() const
{
    return writeSituation(mSituation);
}

QString SituationDocument::fileSuffix() const
{
    return QStringLiteral(".situation.xml");
}

void SituationDocument::setRobotPosition(EditKey, Team team, int id, const Vec2 &position)
{
    const int index = indexOf(team, id);
    if (index < 0)
        return;
    Robot &r = robotsOf(team)[std::size_t(index)];
    r.position = position;
    r.givenRegion = 0;
    notifyChanged();
}

void SituationDocument::setRobot(EditKey, Team team, const Robot &robot)
{
    const int index = indexOf(team, robot.id);
    if (index < 0)
        return;
    robotsOf(team)[std::size_t(index)] = robot;
    notifyChanged();
}

void SituationDocument::addRobot(EditKey, Team team, const Robot &robot, int index)
{
    auto &list = robotsOf(team);
    index = std::clamp(index, 0, int(list.size()));
    list.insert(list.begin() + index, robot);
    notifyChanged();
}

std::pair<Robot, int> SituationDocument::removeRobot(EditKey, Team team, int id)
{
    const int index = indexOf(team, id);
    if (index < 0)
        return {Robot{}, -1};
    auto &list = robotsOf(team);
    const Robot removed = list[std::size_t(index)];
    list.erase(list.begin() + index);
    notifyChanged();
    return {removed, index};
}

void SituationDocument::setBall(EditKey, std::optional<Vec2> ball)
{
    mSituation.ball = std::move(ball);
    notifyChanged();
}

void SituationDocument::setBallCarrier(EditKey, std::optional<int> id)
{
    mSituation.ballCarrierId = id;
    notifyChanged();
}

void SituationDocument::setGameState(EditKey, GameState state)
{
    mSituation.gameState = state;
    notifyChanged();
}

void SituationDocument::notifyChanged()
{
    if (mBatchDepth > 0) {
        mChangePending = true;
        return;
    }
    emit changed();
}

SituationDocument::Batch::Batch(SituationDocument *document) : mDocument(document)
{
    ++mDocument->mBatchDepth;
}

SituationDocument::Batch::~Batch()
{
    if (--mDocument->mBatchDepth == 0 && mDocument->mChangePending) {
        mDocument->mChangePending = false;
        emit mDocument->changed();
    }
}

} // namespace sc
