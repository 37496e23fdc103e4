// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/canvas/canvasinputhandler.h"
#include "ui/render/scene/fieldscene.h"

#include <QCursor>
#include <QIcon>
#include <QKeySequence>
#include <QObject>
#include <QString>

namespace sc {

class BoardController;

/// What the toolbar, the palette, the key map and the tooltips show of a
/// tool. Each tool says it of itself, so that adding a tool touches no
/// table elsewhere.
struct ToolInfo
{
    /// The tool's QObject name ("passTool"); its action is this + "Action".
    /// Tests and the README find tools by it.
    QString objectName;
    QString name;
    QKeySequence shortcut;
    /// The one symbol its icon is drawn from (symbolIcon()).
    QString iconText;
    /// One line on what to do with it: tooltip and status tip.
    QString help;
    /// Whether the palette offers it (what can be put on the board).
    bool inPalette = false;
};

/// A way of editing the board with the mouse (Tiled's AbstractTool): the
/// board hands it the canvas's input while it is active; it pushes undo
/// commands, says in the status bar what a click would do and decorates the
/// scene with what it would hit.
class AbstractTool : public QObject, public CanvasInputHandler
{
    Q_OBJECT
public:
    AbstractTool(ToolInfo info, BoardController *board);

    QString name() const { return mInfo.name; }
    QKeySequence shortcut() const { return mInfo.shortcut; }
    QString iconText() const { return mInfo.iconText; }
    QIcon icon() const;
    QString help() const { return mInfo.help; }
    bool inPalette() const { return mInfo.inPalette; }
    /// "Pass (S) — Drag from the ball carrier to a teammate": the
    /// tooltip of the tool's action and palette item.
    QString toolTip() const;
    QString statusText() const { return mStatusText; }
    virtual QCursor cursor() const { return Qt::ArrowCursor; }

    virtual void activate();
    virtual void deactivate();
    /// Drops the gesture in progress, if any (Esc).
    virtual void cancel() {}
    /// Draws hover, previews and rubber bands into the scene about to be shown.
    virtual void decorate(FieldScene &scene) const { Q_UNUSED(scene); }

    /// A palette item of this tool dropped on the board: by default a click there.
    virtual void dropAt(const CanvasMouseEvent &event);

    bool keyPressed(QKeyEvent *event) override;
    void hoverLeft() override;

signals:
    void statusTextChanged(const QString &text);
    /// Esc with no drag under way: the coach is done with this tool, and
    /// the ToolManager goes back to Select (every tool alike).
    void leaveRequested();

protected:
    /// Says in the status bar what a click would do now. Called while the
    /// tool is active whenever the board's page or content changes.
    virtual void updateStatus() {}
    void setStatusText(const QString &text);
    BoardController *board() const { return mBoard; }
    /// Marks the robot, shade and hover cell of @p role / @p region as hovered.
    static void hoverRole(FieldScene &scene, const QString &role);
    static void hoverCell(FieldScene &scene, int region) { scene.hoverCell = region; }

private:
    ToolInfo mInfo;
    QString mStatusText;
    BoardController *mBoard;
};

} // namespace sc
