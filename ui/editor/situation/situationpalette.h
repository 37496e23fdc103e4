// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

class QComboBox;
class QListWidget;

namespace sc {

class SituationController;

/// Situation mode's palette: move, own robot, opponent robot, ball. Click
/// an item and then the field to add one there (new robots get the lowest
/// free id of their team), or drag the item onto the field. Below, the
/// situation's game state: running play or a set piece.
class SituationPalette : public QWidget
{
    Q_OBJECT
public:
    static const QString kMimeType;

    explicit SituationPalette(SituationController *controller, QWidget *parent = nullptr);

    QListWidget *list() const { return mList; }
    QComboBox *gameStateBox() const { return mGameState; }
    /// Lets items be dropped on the canvas.
    void acceptDropsOn(QWidget *canvas);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void syncWithTool();
    void syncGameState();

    SituationController *mController;
    QListWidget *mList;
    QComboBox *mGameState;
    QWidget *mCanvas = nullptr;
};

} // namespace sc
