// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/scene/situationscene.h"

#include "ui/render/scene/renderstyle.h"

namespace sc {

QString ballCarrierText(const Situation &situation)
{
    const int carrier = situation.ballCarrierIndex();
    if (situation.ballCarrierId) {
        if (carrier < 0)
            return QStringLiteral("ball carrier: robot %1 is set but not on the field")
                .arg(*situation.ballCarrierId);
        return QStringLiteral("ball carrier: robot %1 (set explicitly)")
            .arg(situation.own[std::size_t(carrier)].id);
    }
    if (!situation.ball)
        return QStringLiteral("no ball carrier: there is no ball");
    if (carrier < 0)
        return QStringLiteral("no ball carrier: no own robot within %1 mm of the ball")
            .arg(Situation::kBallCarrierDistance);
    return QStringLiteral("ball carrier: robot %1 (automatic: nearest the ball, within %2 mm)")
        .arg(situation.own[std::size_t(carrier)].id)
        .arg(Situation::kBallCarrierDistance);
}

FieldScene buildSituationScene(const Situation &situation, const Field &field, const QString &title)
{
    FieldScene scene;
    scene.field = field;
    scene.title = title;
    scene.subtitle = ballCarrierText(situation);
    if (situation.gameState != GameState::Running) // running play is the usual case
        scene.subtitle +=
            QStringLiteral(" \u00b7 game state: ") + gameStateName(situation.gameState);
    const int carrier = situation.ballCarrierIndex();
    for (std::size_t i = 0; i < situation.own.size(); ++i) {
        SceneRobot r;
        r.position = situation.own[i].position;
        r.id = situation.own[i].id;
        r.ballCarrier = int(i) == carrier;
        scene.robots.push_back(r);
    }
    for (const Robot &robot : situation.opponents) {
        SceneRobot r;
        r.team = SceneTeam::Opponent;
        r.position = robot.position;
        r.id = robot.id;
        scene.robots.push_back(r);
    }
    scene.ball = situation.ball;
    scene.legend.push_back({style::kOwnTeam, QStringLiteral("own robots"), false});
    scene.legend.push_back({style::kOpponent, QStringLiteral("opponents"), false});
    return scene;
}

} // namespace sc
