// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/timelinebar.h"

#include "ui/editor/liveactions.h"
#include "ui/editor/livecontroller.h"

#include <QAction>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>

namespace sc {

namespace {

QString timeText(double t)
{
    const int minutes = int(t / 60);
    return QStringLiteral("%1:%2").arg(minutes).arg(t - minutes * 60, 5, 'f', 2, u'0');
}

QToolButton *transportButton(QAction *action)
{
    auto *button = new QToolButton;
    button->setDefaultAction(action);
    button->setObjectName(action->objectName() + QStringLiteral("Button"));
    button->setAutoRaise(true);
    return button;
}

} // namespace

TimelineBar::TimelineBar(LiveController *live, LiveActions *actions, QWidget *parent)
    : QWidget(parent), mLive(live)
{
    setObjectName(QStringLiteral("timelineBar"));
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(6, 2, 6, 2);
    for (QAction *a :
         {actions->previousEventAction(), actions->stepBackAction(), actions->playAction(),
          actions->stepForwardAction(), actions->nextEventAction()})
        row->addWidget(transportButton(a));
    mSlider = new QSlider(Qt::Horizontal);
    mSlider->setObjectName(QStringLiteral("timelineSlider"));
    mSlider->setToolTip(tr("The log's frames: drag to scrub"));
    row->addWidget(mSlider, 1);
    mTime = new QLabel;
    mTime->setObjectName(QStringLiteral("timelineTime"));
    mTime->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("00:00.00 / 00:00.00")));
    row->addWidget(mTime);
    mReferee = new QLabel;
    mReferee->setObjectName(QStringLiteral("timelineReferee"));
    mReferee->setMinimumWidth(
        fontMetrics().horizontalAdvance(QStringLiteral("PREPARE_KICKOFF_YELLOW  0:0")));
    row->addWidget(mReferee);
    mSource = new QLabel;
    mSource->setObjectName(QStringLiteral("timelineSource"));
    row->addWidget(mSource);
    mTeam = new QComboBox;
    mTeam->setObjectName(QStringLiteral("timelineTeam"));
    mTeam->setToolTip(tr("Our colour: our robots, and the side we attack (the world is turned so "
                         "that we attack +x)"));
    mTeam->addItem(tr("We are blue"), int(ssl::TeamColor::Blue));
    mTeam->addItem(tr("We are yellow"), int(ssl::TeamColor::Yellow));
    row->addWidget(mTeam);
    auto *copy = new QToolButton;
    copy->setObjectName(QStringLiteral("copyAsSituationButton"));
    copy->setDefaultAction(actions->copyAsSituationAction());
    row->addWidget(copy);

    connect(mSlider, &QSlider::valueChanged, live, &LiveController::seek);
    connect(mTeam, &QComboBox::activated, this,
            [this](int index) { mLive->setTeam(ssl::TeamColor(mTeam->itemData(index).toInt())); });
    connect(live, &LiveController::sourceChanged, this, &TimelineBar::sourceChanged);
    connect(live, &LiveController::frameChanged, this, &TimelineBar::frameChanged);
    sourceChanged();
}

void TimelineBar::sourceChanged()
{
    const ssl::LogTimeline *log = mLive->timeline();
    const QSignalBlocker blocker(mSlider);
    mSlider->setEnabled(log && log->frameCount() > 1);
    mSlider->setRange(0, log ? std::max(0, log->frameCount() - 1) : 0);
    // A page is a second of a 60 Hz log.
    mSlider->setPageStep(60);
    mSource->setText(mLive->sourceName());
    mTeam->setCurrentIndex(mTeam->findData(int(mLive->team())));
    frameChanged();
}

void TimelineBar::frameChanged()
{
    const ssl::LogTimeline *log = mLive->timeline();
    const auto &frame = mLive->frame();
    {
        const QSignalBlocker blocker(mSlider);
        mSlider->setValue(std::max(0, mLive->currentFrame()));
    }
    if (!frame) {
        mTime->setText(log || mLive->isConnected() ? tr("no frame yet") : tr("no log open"));
        mReferee->clear();
        return;
    }
    mTime->setText(log ? tr("%1 / %2").arg(timeText(frame->t), timeText(log->duration()))
                       : timeText(frame->t));
    if (!frame->referee) {
        mReferee->setText(tr("no referee yet"));
        return;
    }
    const ssl::RefereeState &r = *frame->referee;
    mReferee->setText(tr("%1  %2:%3")
                          .arg(r.commandName())
                          .arg(r.team(mLive->team()).score)
                          .arg(r.team(mLive->team() == ssl::TeamColor::Blue ? ssl::TeamColor::Yellow
                                                                            : ssl::TeamColor::Blue)
                                   .score));
    mReferee->setToolTip(tr("Referee command; score ours:theirs%1")
                             .arg(frame->turned ? tr("; the world is turned by 180\u00b0 (our goal "
                                                     "is on +x in the vision coordinates)")
                                                : QString()));
}

} // namespace sc
