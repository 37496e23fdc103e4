// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/diagnostic.h"
#include "engine/model/planbase.h"
#include "ui/editor/documents/document.h"

#include <QString>

#include <memory>

namespace sc {

class PlanbaseCommand;

/// What one mutator of a PlanbaseDocument did, in the document's terms:
/// views that follow plans (the tree, the selection) read the kind and the
/// indices; views that redraw everything ignore them.
struct PlanbaseChange
{
    enum class Kind
    {
        PlanAdded,   ///< at @c plan
        PlanRemoved, ///< from @c plan
        PlanMoved,   ///< from @c plan to @c to
        /// The plan's structure or fields changed (variants, steps, elements
        /// added or removed, name, tags, notes).
        PlanChanged,
        ElementChanged,   ///< the condition or action at @c path, in place
        PropertiesChanged ///< the planbase's name or description
    };
    Kind kind = Kind::PlanChanged;
    int plan = -1;         ///< the plan concerned; -1 for PropertiesChanged
    int to = -1;           ///< PlanMoved only: the plan's new index
    ElementPath path = {}; ///< ElementChanged only

    bool operator==(const PlanbaseChange &) const = default;
};

/// One open planbase: the model, with the file, undo stack and save of
/// every Document.
///
/// Views read through the const accessors and listen to changed(), one
/// typed signal for every change. Only undo commands call the mutators, so that
/// every change is undoable and every view hears of it: each mutator takes
/// an EditKey, which only PlanbaseCommand can make.
class PlanbaseDocument : public Document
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

    /// The planbase's name, else the file's name, else "Untitled".
    QString displayName() const override;
    /// The engine's planbase writer.
    QByteArray toXml() const override;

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
    /// After every mutator, once, with what it did. One signal rather than
    /// one per kind: most views (validation, recovery, the board, the
    /// thumbnails) redraw on any change and ignore the argument, and the
    /// few that follow plans switch on the kind in one place, in the order
    /// the change happened.
    void changed(const sc::PlanbaseChange &change);

protected:
    QString fileSuffix() const override;

private:
    Planbase mPlanbase;
};

} // namespace sc
