// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/coachmaptab.h"

#include "ui/editor/coach/coachsession.h"
#include "ui/editor/situation/situationcontroller.h"
#include "ui/render/scene/coachmapscene.h"

#include <QCheckBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QVBoxLayout>

namespace sc {

CoachMapTab::CoachMapTab(CoachSession *session, SituationController *situations, QWidget *parent)
    : QWidget(parent), mSession(session), mSituations(situations)
{
    auto *layout = new QVBoxLayout(this);
    mShow = new QCheckBox(tr("Show the Coach map on the field"));
    mShow->setObjectName(QStringLiteral("showMapBox"));
    mShow->setToolTip(
        tr("For each region as the ball carrier's position: the plan the Coach would most "
           "likely pick, and its probability"));
    connect(mShow, &QCheckBox::toggled, this, &CoachMapTab::recompute);
    layout->addWidget(mShow);
    mStatus = new QLabel(
        tr("The ball carrier and the ball are moved to each region in turn; everything else "
           "stays where it is."));
    mStatus->setObjectName(QStringLiteral("mapStatus"));
    mStatus->setWordWrap(true);
    mStatus->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    layout->addWidget(mStatus);
    layout->addStretch(1);
    // The memory changes the picks as much as the situation does.
    connect(session, &CoachSession::reportChanged, this, [this] {
        if (isShown())
            recompute();
    });
}

void CoachMapTab::setShown(bool shown)
{
    mShow->setChecked(shown); // toggled() recomputes
}

bool CoachMapTab::isShown() const
{
    return mShow->isChecked();
}

void CoachMapTab::recompute()
{
    mMapData.reset();
    if (!isShown() || !mSession->coach()) {
        if (mSituations)
            mSituations->setMapScene(std::nullopt);
        return;
    }
    QElapsedTimer timer;
    timer.start();
    QString error;
    mMapData = computeCoachMap(*mSession->coach(), mSession->situation(), &error);
    const double ms = double(timer.nsecsElapsed()) / 1e6;
    if (!mMapData) {
        mStatus->setText(error);
        if (mSituations)
            mSituations->setMapScene(std::nullopt);
        return;
    }
    int covered = 0;
    for (const CoachMapCell &cell : mMapData->cells)
        covered += cell.top >= 0;
    mStatus->setText(tr("Ball carrier: robot %1. Some plan applies in %2 of 80 regions. "
                        "Engine time %3 ms.")
                         .arg(mMapData->ballCarrierId)
                         .arg(covered)
                         .arg(ms, 0, 'f', 2));
    if (mSituations)
        mSituations->setMapScene(buildCoachMapScene(mSession->planbase(), *mMapData));
}

} // namespace sc
