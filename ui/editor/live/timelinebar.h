// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;

namespace sc {

class LiveActions;
class LiveController;

/// Live mode's bar under the board: previous event, step back, play/pause,
/// step forward, next event; a slider over the log's frames; the time, the
/// referee command in force, our colour and "Copy as situation". Connected
/// to a game, the slider is off and the labels follow the newest frame.
class TimelineBar : public QWidget
{
    Q_OBJECT
public:
    TimelineBar(LiveController *live, LiveActions *actions, QWidget *parent = nullptr);

    QSlider *slider() const { return mSlider; }
    QLabel *timeLabel() const { return mTime; }
    QLabel *refereeLabel() const { return mReferee; }
    QComboBox *teamBox() const { return mTeam; }

private:
    void sourceChanged();
    void frameChanged();

    LiveController *mLive;
    QSlider *mSlider = nullptr;
    QLabel *mSource = nullptr;
    QLabel *mTime = nullptr;
    QLabel *mReferee = nullptr;
    QComboBox *mTeam = nullptr;
};

} // namespace sc
