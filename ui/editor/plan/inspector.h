// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"
#include "ui/editor/documents/documentfollower.h"

#include <QPointer>
#include <QWidget>

class QCheckBox;
class QFormLayout;
class QLabel;

namespace sc {

class CoachSession;
class DocumentManager;
class PlanbaseDocument;
class PlanEstimateView;

/// Every parameter of the selected element, edited in place: the planbase's
/// and a plan's name and description, a condition's role, regions,
/// clearance, radius and bounds, an action's roles and target. Each edit is
/// an undo command; typing into one field is one undo step.
class Inspector : public QWidget
{
    Q_OBJECT
public:
    explicit Inspector(DocumentManager *manager, QWidget *parent = nullptr);

    /// Shows, for a plan being edited, its true chance against the Coach
    /// panel's opponent profile and the Coach's estimate from memory.
    void setCoachSession(CoachSession *session);
    PlanEstimateView *estimateView() const { return mEstimate; }

private:
    void followCurrent();
    void documentChanged();
    void rebuild();
    void clearForm();
    void buildPlanbaseForm();
    void buildPlanForm();
    void buildVariantForm();
    void buildStepForm();
    /// The plan's tags as words; Enter or focus-out applies a valid list.
    QWidget *tagsEditor(const QStringList &tags, int planIndex);
    /// The selected step's note, a few lines; focus-out or Ctrl+Enter
    /// applies it, as one undo step, when it changed.
    QWidget *noteEditor(const QString &note);
    /// Pushes @p text as the note of step @p stepIndex of plan @p planIndex
    /// if it changes it; returns why it is refused, if it is.
    QString applyNote(const QString &text, int planIndex, int stepIndex);
    /// A read-only list of what a variant or step holds, one line each.
    void addListRow(const QString &label, const QString &objectName, const QStringList &lines);
    void buildConditionForm();
    /// Ball carrier and player: the role and its regions.
    template <class T> void addRoleAndRegionsRows(const T &condition);
    void addPassLineFreeRows(const PassLineFreeCondition &condition);
    void addFreeRows(const FreeCondition &condition);
    /// Opponents and teammates: the regions and the head count.
    template <class T> void addCountRows(const T &condition);
    /// Check boxes for the states of a gamestate condition, ours beside theirs.
    void addGameStateRows(const GameStateCondition &condition);
    /// @p box of @p state turned @p on or off; the last state stays on.
    void toggleGameState(QCheckBox *box, GameState state, bool on);
    void buildActionForm();
    /// Dribble, goal shot and move: the role and, if it has one, the target.
    template <class T> void addRoleActionRows(const T &action);
    void addPassActionRows(const PassAction &action);
    /// The selected condition or action, as the kind @p T it is.
    template <class T> T selected() const;
    /// A slot for one field's widget: sets @p member of the selected element
    /// (of kind @p T) to the value it is given and pushes the edit; edits
    /// with the same @p mergeKey (0: none) are one undo step.
    template <class T, class Member> auto fieldSetter(Member member, int mergeKey);
    /// A new merge key, one per field: typing into it is one undo step.
    static int fieldMergeKey();
    void updateEstimate();
    QWidget *roleEditor(const QString &role, const std::function<void(const QString &)> &apply);
    QWidget *regionsEditor(const RegionSet &regions,
                           const std::function<void(const RegionSet &)> &apply);
    QWidget *regionEditor(int region, std::function<void(int)> apply);
    void pushCondition(const Condition &condition, int mergeKey);
    void pushAction(const Action &action, int mergeKey);

    DocumentManager *mManager;
    DocumentFollower<PlanbaseDocument> mDocument;
    ElementPath mPath;
    ElementPath mBuiltPath; ///< what the form shows, to keep the focus across rebuilds
    QPointer<PlanbaseDocument> mBuiltDocument;
    QLabel *mHeading;
    QFormLayout *mForm;
    bool mApplying = false; ///< our own edit is going through: keep the widgets
    bool mRebuildPending = false;
    PlanEstimateView *mEstimate = nullptr;
};

} // namespace sc
