// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/gamestatetool.h"

#include "ui/editor/documents/plancommands.h"
#include "ui/editor/plan/boardcontroller.h"

namespace sc {

GameStateTool::GameStateTool(BoardController *board)
    : AbstractTool({QStringLiteral("gameStateTool"), tr("Set play"), QKeySequence(Qt::Key_K),
                    QStringLiteral("\u2691"),
                    tr("Click the board: the variant applies in set pieces (kick-off, free kick)"),
                    true},
                   board)
{
}

int GameStateTool::gameStateIndex() const
{
    if (!board()->plan() || board()->page().step != 0)
        return -1;
    const auto &conditions = board()->conditions();
    for (int i = 0; i < int(conditions.size()); ++i)
        if (std::holds_alternative<GameStateCondition>(conditions[i]))
            return i;
    return -1;
}

void GameStateTool::mousePressed(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton || !board()->plan() || board()->page().step != 0)
        return;
    int index = gameStateIndex();
    if (index < 0) {
        index = int(board()->conditions().size());
        board()->push(
            new AddCondition(board()->document(), board()->page(),
                             GameStateCondition{GameStates::of(GameState::DirectFreeOurs)}));
    }
    board()->select(board()->page().conditionPath(index));
    updateStatus();
}

void GameStateTool::updateStatus()
{
    if (!board()->plan())
        return setStatusText(tr("Select a plan to make it a set play."));
    if (board()->page().step != 0)
        return setStatusText(tr("Set plays are chosen in a variant: show step 1."));
    if (gameStateIndex() >= 0)
        return setStatusText(
            tr("Click the board to edit this variant's game states in the Inspector."));
    setStatusText(tr("Click the board to make this variant a set play (a direct free kick of "
                     "ours; the Inspector changes the states). Without one it applies in "
                     "running play only."));
}

} // namespace sc
