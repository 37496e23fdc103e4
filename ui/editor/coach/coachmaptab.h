// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/selection/coachmap.h"

#include <QPointer>
#include <QWidget>

#include <optional>

class QCheckBox;
class QLabel;

namespace sc {

class CoachSession;
class SituationController;

/// "What would it pick": for each of the 80 regions as the ball carrier's
/// position, the Coach's top plan and its probability, drawn on the field
/// as a heatmap with labels (the renderer's heatmap layer), following the
/// situation and the memory as they change.
class CoachMapTab : public QWidget
{
    Q_OBJECT
public:
    CoachMapTab(CoachSession *session, SituationController *situations, QWidget *parent = nullptr);

    void setShown(bool shown);
    bool isShown() const;
    /// The map last computed (nullopt when hidden or without a ball carrier).
    const std::optional<CoachMap> &map() const { return mMapData; }
    QCheckBox *showBox() const { return mShow; }
    QLabel *statusLabel() const { return mStatus; }

private:
    void recompute();

    CoachSession *mSession;
    QPointer<SituationController> mSituations;
    QCheckBox *mShow = nullptr;
    QLabel *mStatus = nullptr;
    std::optional<CoachMap> mMapData;
};

} // namespace sc
