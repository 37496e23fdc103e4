// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/coachcontroller.h"

#include "ui/editor/coach/coachpanel.h"
#include "ui/editor/coach/coachsession.h"
#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/documents/situationdocument.h"
#include "ui/editor/plan/inspector.h"
#include "ui/editor/situation/situationcontroller.h"

#include <QDir>
#include <QFileInfo>

namespace sc {

CoachController::CoachController(DocumentManager *manager, SituationController *situations,
                                 Inspector *inspector, QObject *parent)
    : QObject(parent), mManager(manager), mSituations(situations), mSession(new CoachSession),
      mPanel(new CoachPanel(mSession, situations))
{
    // The session lives as long as the panel that shows it.
    mSession->setParent(mPanel);
    connect(manager, &DocumentManager::currentChanged, this, &CoachController::followPlanbase);
    connect(situations, &SituationController::situationChanged, this,
            &CoachController::situationChanged);
    connect(situations, &SituationController::documentChanged, this,
            &CoachController::situationChanged);
    if (inspector)
        inspector->setCoachSession(mSession);
    followPlanbase();
    situationChanged();
}

CoachController::~CoachController() = default;

CoachSession *CoachController::session() const
{
    return mSession;
}

CoachPanel *CoachController::panel() const
{
    return mPanel;
}

void CoachController::followPlanbase()
{
    const bool followed =
        mDocument.follow(mManager->currentDocument(), [this](PlanbaseDocument *document) {
            return std::vector{connect(document, &PlanbaseDocument::changed, this,
                                       &CoachController::planbaseChanged)};
        });
    if (!followed)
        return;
    if (mDocument) {
        // Opponent profiles are kept next to the planbase, as the bundled ones are.
        const QString dir = QFileInfo(mDocument->fileName()).absolutePath();
        if (!mDocument->fileName().isEmpty() && mPanel)
            mPanel->setProfileDirectory(QDir(dir).filePath(QStringLiteral("opponents")));
    }
    planbaseChanged();
}

void CoachController::planbaseChanged()
{
    if (!mSession)
        return;
    mSession->setPlanbase(mDocument ? mDocument->planbase() : Planbase{});
}

void CoachController::setShownSituation(std::optional<Situation> situation,
                                        std::optional<CoachSession::LiveState> live)
{
    mShown = std::move(situation);
    mLive = std::move(live);
    situationChanged();
}

void CoachController::situationChanged()
{
    if (!mSession)
        return;
    if (mShown) {
        mSession->setSituation(*mShown, mLive);
        return;
    }
    SituationDocument *document = mSituations ? mSituations->document() : nullptr;
    mSession->setSituation(document ? document->situation() : Situation{}, std::nullopt);
}

} // namespace sc
