// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/diagnostic.h"
#include "engine/planbase.h"

#include <QObject>
#include <QString>

#include <memory>

class QUndoStack;

namespace sc {

class PlanbaseCommand;

/// One open planbase: the model, its file and its undo stack.
///
/// Views read through the const accessors and listen to the small,
/// index-based change signals. Only undo commands call the mutators, so that
/// every change is undoable and every view hears of it: each mutator takes
/// an EditKey, which only PlanbaseCommand can make.
class PlanbaseDocument : public QObject
{
    Q_OBJECT
public:
    explicit PlanbaseDocument(Planbase planbase = {}, const QString &fileName = {},
                              QObject *parent = nullptr);
    ~PlanbaseDocument() override;

    /// Reads @p fileName through the engine's reader. On failure returns
    /// nullptr and fills @p diagnostics (FILE:LINE:COLUMN messages).
    static std::unique_ptr<PlanbaseDocument> load(const QString &fileName,
                                                  Diagnostics *diagnostics);

    const Planbase &planbase() const { return mPlanbase; }
    int planCount() const { return int(mPlanbase.plans.size()); }
    const Plan &plan(int index) const { return mPlanbase.plans.at(index); }

    QString fileName() const { return mFileName; }
    void setFileName(const QString &fileName);
    /// The planbase's name, else the file's name, else "Untitled".
    QString displayName() const;

    QUndoStack *undoStack() const { return mUndoStack; }
    bool isModified() const;

    /// The canonical XML of the engine's writer.
    QByteArray toXml() const;
    /// Writes the canonical XML atomically and marks the document clean.
    bool save(const QString &fileName, QString *error);

    /// The pass to the mutators: only undo commands (PlanbaseCommand) hold one.
    class EditKey
    {
        friend class PlanbaseCommand;
        EditKey() = default;
    };

    // Mutators, for undo commands only.
    void insertPlan(EditKey, int index, Plan plan);
    Plan takePlan(EditKey, int index);
    void setPlan(EditKey, int index, Plan plan);
    void movePlan(EditKey, int from, int to);
    void setCondition(EditKey, const ElementPath &path, Condition condition);
    void setAction(EditKey, const ElementPath &path, Action action);
    void setProperties(EditKey, const QString &name, const QString &description);

signals:
    void planAdded(int index);
    void planRemoved(int index);
    void planMoved(int from, int to);
    /// The plan's structure changed (variants, steps, elements added or removed).
    void planChanged(int index);
    /// One condition or action changed in place.
    void elementChanged(const sc::ElementPath &path);
    void propertiesChanged();
    /// After any of the above: for validation, recovery and thumbnails.
    void changed();
    void modifiedChanged(bool modified);
    void fileNameChanged(const QString &fileName);

private:
    Planbase mPlanbase;
    QString mFileName;
    QUndoStack *mUndoStack;
};

} // namespace sc
