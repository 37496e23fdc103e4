// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/situation.h"

#include "ui/editor/coach/coachsession.h"
#include "ui/editor/documents/documentfollower.h"

#include <QObject>
#include <QPointer>

#include <optional>

namespace sc {

class CoachPanel;
class CoachSession;
class DocumentManager;
class Inspector;
class PlanbaseDocument;
class SituationController;

/// Feeds the Coach panel's session from the documents: the current
/// planbase (rebuilt as it is edited), the situation being edited (on every
/// move of a drag), and the inspector's estimate while a plan is drawn.
class CoachController : public QObject
{
    Q_OBJECT
public:
    CoachController(DocumentManager *manager, SituationController *situations, Inspector *inspector,
                    QObject *parent = nullptr);
    ~CoachController() override;

    CoachSession *session() const;
    /// The panel, created here and owned by whoever docks it.
    CoachPanel *panel() const;
    /// Live mode: the Coach runs on @p situation (a frame of a log or of a
    /// game) instead of the situation being edited; nullopt goes back to it.
    /// With @p live, the panel follows the live Coach's decision on it.
    void setShownSituation(std::optional<Situation> situation,
                           std::optional<CoachSession::LiveState> live = std::nullopt);

private:
    void followPlanbase();
    void planbaseChanged();
    void situationChanged();

    DocumentManager *mManager;
    QPointer<SituationController> mSituations;
    QPointer<CoachSession> mSession;
    QPointer<CoachPanel> mPanel;
    DocumentFollower<PlanbaseDocument> mDocument;
    std::optional<Situation> mShown;
    std::optional<CoachSession::LiveState> mLive;
};

} // namespace sc
