// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

class QAction;
class QMenu;

namespace sc {

class DocumentManager;
class PlanbaseTree;

/// The Plan menu: add, duplicate, rename, delete and reorder plans; add and
/// delete variants; mirror a plan in place or as a new plan. Each action pushes one undo command on
/// the current document, and is enabled only where it applies.
class PlanActions : public QObject
{
    Q_OBJECT
public:
    PlanActions(DocumentManager *manager, PlanbaseTree *tree, QObject *parent = nullptr);

    void populate(QMenu *menu) const;

    QAction *addPlan() const { return mAddPlan; }
    QAction *duplicatePlan() const { return mDuplicate; }
    QAction *renamePlan() const { return mRename; }
    QAction *deletePlan() const { return mDelete; }
    QAction *mirrorPlan() const { return mMirror; }
    QAction *mirrorPlanAsNew() const { return mMirrorAsNew; }
    QAction *addVariant() const { return mAddVariant; }
    QAction *deleteVariant() const { return mDeleteVariant; }
    QAction *movePlanUp() const { return mMoveUp; }
    QAction *movePlanDown() const { return mMoveDown; }

private:
    QAction *make(const QString &text, const QString &objectName, const QString &tip,
                  void (PlanActions::*slot)());
    void updateEnabled();
    void doAddPlan();
    void doDuplicate();
    void doRename();
    void doDelete();
    void doMirror();
    void doMirrorAsNew();
    void doAddVariant();
    void doDeleteVariant();
    void doMoveUp();
    void doMoveDown();
    void move(int delta);

    DocumentManager *mManager;
    PlanbaseTree *mTree;
    QAction *mAddPlan, *mDuplicate, *mRename, *mDelete, *mMirror, *mMirrorAsNew, *mAddVariant,
        *mDeleteVariant, *mMoveUp, *mMoveDown;
};

} // namespace sc
