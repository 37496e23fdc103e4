// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

#include <vector>

class QAction;
class QActionGroup;

namespace sc {

class AbstractTool;
class BoardController;
class PlaceRoleTool;
class SelectTool;

/// The board's tools, one checkable action each, and which one is active.
/// Each action shows what its tool says of itself (AbstractTool's name,
/// shortcut, icon and help), so a new tool needs only add().
class ToolManager : public QObject
{
    Q_OBJECT
public:
    explicit ToolManager(BoardController *board, QObject *parent = nullptr);

    const std::vector<AbstractTool *> &tools() const { return mTools; }
    QList<QAction *> actions() const;
    QAction *actionFor(const AbstractTool *tool) const;
    AbstractTool *tool(const QString &objectName) const;
    AbstractTool *activeTool() const;
    SelectTool *selectTool() const { return mSelect; }
    PlaceRoleTool *playerTool() const { return mPlayer; }

    /// Appends @p tool (parented to the board) with a checkable action
    /// built from the tool's own name, shortcut, icon and help.
    void add(AbstractTool *tool);
    void activate(AbstractTool *tool);

signals:
    /// After @p tool became the board's tool (from any toolbar, key or palette).
    void toolActivated(sc::AbstractTool *tool);

private:
    BoardController *mBoard;
    QActionGroup *mGroup;
    std::vector<AbstractTool *> mTools;
    std::vector<QAction *> mActions;
    SelectTool *mSelect = nullptr;
    PlaceRoleTool *mPlayer = nullptr;
};

} // namespace sc
