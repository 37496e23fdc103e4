// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/diagnostic.h"
#include "engine/model/field.h"
#include "engine/model/situation.h"
#include "ui/editor/documents/document.h"

#include <QString>

#include <memory>
#include <optional>

namespace sc {

class SituationCommand;

/// Which side of a situation a robot plays on.
enum class Team
{
    Own,
    Opponent
};

/// A robot of a situation, by team and id (stable across undo).
struct RobotRef
{
    Team team = Team::Own;
    int id = -1;
    bool operator==(const RobotRef &) const = default;
};

/// One open situation: own robots, opponents and the ball, with the file,
/// undo stack and save of every Document (like PlanbaseDocument). Robots are named by team and id,
/// which stay stable across undo.
///
/// Views read through the const accessors and listen to changed(), which is
/// emitted after every change, including every mouse move of a drag (a drag
/// is one merged undo command, but the views follow it live). Only undo
/// commands call the mutators: each takes an EditKey, which only
/// SituationCommand can make.
class SituationDocument : public Document
{
    Q_OBJECT
public:
    explicit SituationDocument(Situation situation = {}, const QString &fileName = {},
                               QObject *parent = nullptr);
    ~SituationDocument() override;

    /// Reads @p fileName through the engine's situation reader. On failure
    /// returns nullptr and fills @p diagnostics (FILE:LINE:COLUMN messages).
    static std::unique_ptr<SituationDocument> load(const QString &fileName,
                                                   Diagnostics *diagnostics);
    /// A kick-off on @p field: six own robots at their usual places with
    /// robot 4 at the ball on the centre spot, six opponents in their half.
    static Situation kickOff(const Field &field = {});

    const Situation &situation() const { return mSituation; }
    /// The robots of @p team.
    const std::vector<Robot> &robots(Team team) const;
    /// Index of robot @p id of @p team, -1 if there is none.
    int indexOf(Team team, int id) const;
    const Robot *robot(Team team, int id) const;
    /// The smallest id >= 0 that no robot of @p team has.
    int lowestFreeId(Team team) const;

    /// The file's name without ".situation.xml", or "New situation".
    QString displayName() const override;
    /// The engine's situation writer.
    QByteArray toXml() const override;

    /// The pass to the mutators: only undo commands (SituationCommand) hold one.
    class EditKey
    {
        friend class SituationCommand;
        EditKey() = default;
    };

    // Mutators, for undo commands only. Robots are named by team and id.
    /// Places the robot at @p position (it is no longer placed by region).
    void setRobotPosition(EditKey, Team team, int id, const Vec2 &position);
    /// Replaces the robot @p robot.id of @p team as a whole (undo of a move).
    void setRobot(EditKey, Team team, const Robot &robot);
    /// Inserts at @p index (clamped to the list) of @p team.
    void addRobot(EditKey, Team team, const Robot &robot, int index);
    /// Removes robot @p id of @p team and returns it with its index.
    std::pair<Robot, int> removeRobot(EditKey, Team team, int id);
    void setBall(EditKey, std::optional<Vec2> ball);
    /// An own robot id to hold the ball explicitly, nullopt for the automatic rule.
    void setBallCarrier(EditKey, std::optional<int> id);
    /// Running play or a set piece: which plans may apply.
    void setGameState(EditKey, GameState state);

    /// Holds changed() back while it lives: a command that calls several
    /// mutators is announced once, when the last batch ends.
    class Batch
    {
    public:
        explicit Batch(SituationDocument *document);
        ~Batch();
        Batch(const Batch &) = delete;
        Batch &operator=(const Batch &) = delete;

    private:
        SituationDocument *mDocument;
    };

signals:
    /// After every change, including every mouse move of a drag.
    void changed();

protected:
    QString fileSuffix() const override;

private:
    std::vector<Robot> &robotsOf(Team team);
    void notifyChanged();

    Situation mSituation;
    int mBatchDepth = 0;
    bool mChangePending = false;
};

} // namespace sc
