// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

class QComboBox;
class QListWidget;

namespace sc {

class BoardController;
class DocumentManager;
class ToolManager;

/// What a coach can put on the board: the ball carrier, a player role, an
/// opponent or teammate zone, and each kind of action and dependent
/// condition. Click an item to draw with it, or drag it onto the board.
class Palette : public QWidget
{
    Q_OBJECT
public:
    static const QString kMimeType;

    Palette(ToolManager *tools, BoardController *board, QWidget *parent = nullptr);

    QListWidget *list() const { return mList; }
    /// Lets palette items be dropped on the board's canvas.
    void acceptDropsOn(QWidget *canvas);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void updateRoles();
    void syncWithActiveTool();

    ToolManager *mTools;
    BoardController *mBoard;
    QComboBox *mRole;
    QListWidget *mList;
    QWidget *mCanvas = nullptr;
};

} // namespace sc
