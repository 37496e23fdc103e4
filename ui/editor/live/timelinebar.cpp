// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/live/timelinebar.h"

#include "ui/editor/live/liveactions.h"
#include "ui/editor/live/livecontroller.h"

#include <QAction>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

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
    // Two rows, so that the slider keeps its length beside the Steps dock:
    // the transport and the slider; then what the frame is.
    auto *rows = new QVBoxLayout(this);
    rows->setContentsMargins(6, 2, 6, 2);
    rows->setSpacing(2);
    auto *transport = new QHBoxLayout;
    rows->addLayout(transport);
    for (QAction *a :
         {actions->previousEventAction(), actions->stepBackAction(), actions->playAction(),
          actions->stepForwardAction(), actions->nextEventAction()})
        transport->addWidget(transportButton(a));
    mSlider = new QSlider(Qt::Horizontal);
    mSlider->setObjectName(QStringLiteral("timelineSlider"));
    mSlider->setToolTip(tr("The log's frames: drag to scrub"));
    mSlider->setMinimumWidth(120);
    transport->addWidget(mSlider, 1);
    mTime = new QLabel;
    mTime->setObjectName(QStringLiteral("timelineTime"));
    // Room for the longest time: the label does not jitter while playing.
    mTime->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("00:00.00 / 00:00.00")));
    mTime->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    transport->addWidget(mTime);

    auto *about = new QHBoxLayout;
    rows->addLayout(about);
    mReferee = new QLabel;
    mReferee->setObjectName(QStringLiteral("timelineReferee"));
    QFont bold = mReferee->font();
    bold.setBold(true);
    mReferee->setFont(bold);
    about->addWidget(mReferee);
    about->addSpacing(fontMetrics().averageCharWidth() * 3);
    mSource = new QLabel;
    mSource->setObjectName(QStringLiteral("timelineSource"));
    mSource->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    about->addWidget(mSource, 1);
    mTeam = new QComboBox;
    mTeam->setObjectName(QStringLiteral("timelineTeam"));
    mTeam->setToolTip(tr("Our colour: our robots, and the side we attack (the world is turned so "
                         "that we attack +x)"));
    mTeam->addItem(tr("We are blue"), int(ssl::TeamColor::Blue));
    mTeam->addItem(tr("We are yellow"), int(ssl::TeamColor::Yellow));
    about->addWidget(mTeam);
    auto *copy = new QToolButton;
    copy->setObjectName(QStringLiteral("copyAsSituationButton"));
    copy->setDefaultAction(actions->copyAsSituationAction());
    about->addWidget(copy);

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
    const ssl::TeamColor ours = mLive->team();
    const ssl::TeamColor theirs =
        ours == ssl::TeamColor::Blue ? ssl::TeamColor::Yellow : ssl::TeamColor::Blue;
    auto colour = [](ssl::TeamColor c) {
        return c == ssl::TeamColor::Blue ? tr("blue") : tr("yellow");
    };
    mReferee->setText(tr("%1 \u00b7 %2 %3 : %4 %5")
                          .arg(r.commandName(), colour(ours))
                          .arg(r.team(ours).score)
                          .arg(r.team(theirs).score)
                          .arg(colour(theirs)));
    mReferee->setToolTip(tr("The referee command in force and the score, ours first%1")
                             .arg(frame->turn.turned
                                      ? tr("; the world is turned by 180\u00b0 (our goal "
                                           "is on +x in the vision coordinates)")
                                      : QString()));
}

} // namespace sc
