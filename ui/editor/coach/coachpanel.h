// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPointer>
#include <QWidget>

#include <optional>

class QComboBox;
class QLabel;
class QTabWidget;

class QFormLayout;

namespace sc {

class CoachMapTab;
class CoachSession;
class ExecutionPanel;
class LearningPanel;
class MemoryPanel;
class PhysicsPanel;
class PlanStatusTree;
class SelectionOptionsRow;
class SituationController;

/// The Coach panel ("what would the Coach pick here, and why?"): the
/// engine on the situation being edited. Plans grouped by applicability
/// with their experts, scores, probabilities and reasons; pick, execute and
/// learn; the memory per opponent; the Coach map; learning curves. The
/// selected plan is drawn on the field with its binding, and played there.
class CoachPanel : public QWidget
{
    Q_OBJECT
public:
    CoachPanel(CoachSession *session, SituationController *situations, QWidget *parent = nullptr);

    CoachSession *session() const { return mSession; }
    PlanStatusTree *tree() const { return mTree; }
    ExecutionPanel *execution() const { return mExecution; }
    MemoryPanel *memoryPanel() const { return mMemory; }
    LearningPanel *learning() const { return mLearning; }
    /// The Physics tab; null in a build without the simulator.
    PhysicsPanel *physics() const { return mPhysics; }
    QTabWidget *tabs() const { return mTabs; }
    QLabel *ballCarrierLabel() const { return mCarrier; }
    QComboBox *profileBox() const { return mProfile; }
    CoachMapTab *mapTab() const { return mMap; }
    SelectionOptionsRow *selectionOptions() const { return mSelection; }
    /// How the probabilities shown were made when not by the paper's rule.
    QLabel *selectionNote() const { return mSelectionNote; }
    /// Everything about the selected plan (PlanStatusTree::detailsText()).
    QLabel *detailsLabel() const { return mDetails; }

    /// Lists the `*.opponent.xml` profiles of @p directory in the profile box.
    void setProfileDirectory(const QString &directory);
    /// Chooses the profile read from @p fileName; false (with @p error) when it is invalid.
    bool selectProfile(const QString &fileName, QString *error = nullptr);

private:
    QWidget *buildHeader();
    /// The selected plan's details above the execution, scrolled apart from the list.
    QWidget *buildPlansPage();
    void connectViews();
    QWidget *buildDetailsArea();
    void updateDetails();
    void updateHeader();
    void updateOverlay();
    void profileActivated(int index);

    CoachSession *mSession;
    QPointer<SituationController> mSituations;
    QTabWidget *mTabs = nullptr;
    PlanStatusTree *mTree = nullptr;
    SelectionOptionsRow *mSelection = nullptr;
    QLabel *mSelectionNote = nullptr;
    ExecutionPanel *mExecution = nullptr;
    MemoryPanel *mMemory = nullptr;
    LearningPanel *mLearning = nullptr;
    PhysicsPanel *mPhysics = nullptr;
    QComboBox *mProfile = nullptr;
    QLabel *mCarrier = nullptr;
    QLabel *mDetails = nullptr;
    QLabel *mTiming = nullptr;
    QLabel *mUnderWay = nullptr; ///< Live mode: the live Coach's plan under way
    QFormLayout *mForm = nullptr;
    CoachMapTab *mMap = nullptr;
    std::optional<double> mPlaybackTime;
    bool mOwnsOverlay = false; ///< the plan overlay on the field is the panel's
};

} // namespace sc
