// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/plan/inspector.h"

#include "ui/editor/coach/coachsession.h"
#include "ui/editor/coach/planestimateview.h"
#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasecommands.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/documents/plancommands.h"
#include "ui/editor/plan/elementtext.h"
#include "ui/editor/plan/planedit.h"
#include "ui/editor/shell/formfocus.h"
#include "ui/editor/shell/multilineedit.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSpinBox>
#include <QUndoStack>
#include <QVBoxLayout>

#include <memory>
#include <utility>

namespace sc {

namespace {

// A plain-text editor that reports each change; used for descriptions.
QPlainTextEdit *descriptionEditor(const QString &text,
                                  const std::function<void(const QString &)> &apply)
{
    auto *edit = new QPlainTextEdit(text);
    edit->setTabChangesFocus(true);
    edit->setMaximumHeight(90);
    if (apply)
        QObject::connect(edit, &QPlainTextEdit::textChanged, edit,
                         [edit, apply] { apply(edit->toPlainText()); });
    return edit;
}

/// A text field with a red error line under it, shown only with a message:
/// a typed value that is refused says why next to the field.
struct CheckedField
{
    QWidget *box = nullptr;
    std::function<void(const QString &)> showError; ///< empty message hides it
};

CheckedField checkedField(QWidget *edit, const QString &errorName)
{
    auto *box = new QWidget;
    auto *layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    auto *error = new QLabel;
    error->setObjectName(errorName);
    error->setWordWrap(true);
    error->setStyleSheet(QStringLiteral("color: #c0392b"));
    error->hide();
    layout->addWidget(edit);
    layout->addWidget(error);
    // A multi-line field may get a taller row than it grows to: keep it at
    // the top, level with its label.
    layout->addStretch();
    return {box, [edit, error](const QString &text) {
                edit->setStyleSheet(text.isEmpty() ? QString() : QStringLiteral("color: #c0392b"));
                error->setText(text);
                error->setVisible(!text.isEmpty());
            }};
}

/// Whether @p T is one of the alternatives of the variant @p V.
template <class T, class V> struct IsAlternative;
template <class T, class... Ts>
struct IsAlternative<T, std::variant<Ts...>> : std::bool_constant<(std::is_same_v<T, Ts> || ...)>
{
};

/// A distance in whole millimetres, 0 to 5 m, in steps of 50 mm.
QDoubleSpinBox *millimetreSpin(double value, const QString &toolTip)
{
    auto *spin = new QDoubleSpinBox;
    spin->setRange(0, 5000);
    spin->setSuffix(Inspector::tr(" mm"));
    spin->setDecimals(0);
    spin->setSingleStep(50);
    spin->setValue(value);
    spin->setToolTip(toolTip);
    return spin;
}

} // namespace

Inspector::Inspector(DocumentManager *manager, QWidget *parent)
    : QWidget(parent), mManager(manager), mHeading(new QLabel), mForm(new QFormLayout)
{
    setObjectName(QStringLiteral("inspector"));
    auto *layout = new QVBoxLayout(this);
    QFont headingFont = mHeading->font();
    headingFont.setBold(true);
    mHeading->setFont(headingFont);
    mHeading->setWordWrap(true);
    layout->addWidget(mHeading);
    layout->addLayout(mForm);
    layout->addStretch();
    mForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    connect(manager, &DocumentManager::currentChanged, this, &Inspector::followCurrent);
    followCurrent();
}

void Inspector::setCoachSession(CoachSession *session)
{
    if (mEstimate || !session)
        return;
    mEstimate = new PlanEstimateView(session, this);
    // Below the form, above the stretch.
    static_cast<QVBoxLayout *>(layout())->insertWidget(2, mEstimate);
    connect(session, &CoachSession::memoryChanged, this, &Inspector::updateEstimate);
    connect(session, &CoachSession::profileChanged, this, &Inspector::updateEstimate);
    updateEstimate();
}

void Inspector::updateEstimate()
{
    if (!mEstimate)
        return;
    const bool onPlan = mDocument && mPath.plan >= 0 && mPath.plan < mDocument->planCount();
    mEstimate->showPlan(onPlan ? &mDocument->plan(mPath.plan) : nullptr,
                        mDocument ? mDocument->planbase().effectiveField() : Field{},
                        std::max(0, mPath.variant));
}

void Inspector::followCurrent()
{
    mDocument.follow(mManager->currentDocument(), [this](PlanbaseDocument *document) {
        return std::vector{
            connect(document, &PlanbaseDocument::changed, this, &Inspector::documentChanged)};
    });
    mPath = mManager->currentPath();
    rebuild();
}

void Inspector::documentChanged()
{
    // An edit made here already shows in the widget being typed into. Others
    // rebuild the form later: the widget that caused the change may be
    // inside its own signal right now. The estimate is only a label.
    updateEstimate();
    if (mApplying || mRebuildPending)
        return;
    mRebuildPending = true;
    QMetaObject::invokeMethod(
        this,
        [this] {
            mRebuildPending = false;
            rebuild();
        },
        Qt::QueuedConnection);
}

void Inspector::clearForm()
{
    while (mForm->rowCount() > 0)
        mForm->removeRow(0);
}

void Inspector::rebuild()
{
    // Only a rebuild of the same element keeps the keyboard in its field.
    const bool samePath = mBuiltPath == mPath && mBuiltDocument == mDocument;
    const FormFocus focus = samePath ? formFocus(mForm) : FormFocus{};
    clearForm();
    mHeading->clear();
    updateEstimate();
    mBuiltPath = mPath;
    mBuiltDocument = mDocument;
    if (!mDocument)
        return;
    if (mPath.plan < 0 || mPath.plan >= mDocument->planCount())
        buildPlanbaseForm();
    else if (mPath.condition >= 0)
        buildConditionForm();
    else if (mPath.action >= 0)
        buildActionForm();
    // A path whose variant or step an edit has just removed shows the plan.
    else if (mPath.variant >= 0 && mPath.variant < int(mDocument->plan(mPath.plan).variants.size()))
        buildVariantForm();
    else if (mPath.step >= 0 && mPath.step < int(mDocument->plan(mPath.plan).steps.size()))
        buildStepForm();
    else
        buildPlanForm();
    restoreFormFocus(mForm, focus);
}

void Inspector::buildPlanbaseForm()
{
    mHeading->setText(tr("Planbase"));
    const Planbase &pb = mDocument->planbase();
    auto *name = new QLineEdit(pb.name);
    name->setObjectName(QStringLiteral("planbaseName"));
    auto *description = descriptionEditor(pb.description, {});
    description->setObjectName(QStringLiteral("planbaseDescription"));
    auto apply = [this, name, description] {
        mApplying = true;
        mDocument->undoStack()->push(
            new SetPlanbaseProperties(mDocument, name->text(), description->toPlainText()));
        mApplying = false;
    };
    connect(name, &QLineEdit::textEdited, this, apply);
    connect(description, &QPlainTextEdit::textChanged, this, apply);
    mForm->addRow(tr("Name"), name);
    mForm->addRow(tr("Description"), description);
}

void Inspector::buildPlanForm()
{
    const int planIndex = mPath.plan;
    const Plan &plan = mDocument->plan(planIndex);
    mHeading->setText(tr("Plan \u201c%1\u201d").arg(plan.name));
    auto *name = new QLineEdit(plan.name);
    name->setObjectName(QStringLiteral("planName"));
    name->setToolTip(tr("A name no other plan of this planbase has"));
    connect(name, &QLineEdit::editingFinished, this, [this, name, planIndex] {
        const QString wanted = name->text().trimmed();
        const int other = mDocument->planbase().indexOfPlan(wanted);
        if (wanted.isEmpty() || (other >= 0 && other != planIndex)) {
            name->setText(mDocument->plan(planIndex).name);
            return;
        }
        if (wanted != mDocument->plan(planIndex).name)
            mDocument->undoStack()->push(new RenamePlan(mDocument, planIndex, wanted));
    });
    auto *description = descriptionEditor(plan.description, [this, planIndex](const QString &text) {
        mApplying = true;
        mDocument->undoStack()->push(new SetPlanDescription(mDocument, planIndex, text));
        mApplying = false;
    });
    description->setObjectName(QStringLiteral("planDescription"));
    mForm->addRow(tr("Name"), name);
    mForm->addRow(tr("Description"), description);
    mForm->addRow(tr("Tags"), tagsEditor(plan.tags, planIndex));
    auto *summary =
        new QLabel(tr("%n variant(s)", nullptr, int(plan.variants.size())) + QStringLiteral(", ") +
                   tr("%n step(s)", nullptr, int(plan.steps.size())));
    mForm->addRow(tr("Contents"), summary);
}

void Inspector::addListRow(const QString &label, const QString &objectName,
                           const QStringList &lines)
{
    QStringList escaped;
    for (const QString &line : lines)
        escaped << line.toHtmlEscaped();
    auto *list = new QLabel(escaped.isEmpty() ? tr("<i>none</i>") : escaped.join(u"<br>"));
    list->setObjectName(objectName);
    list->setTextFormat(Qt::RichText);
    list->setWordWrap(true);
    list->setTextInteractionFlags(Qt::TextSelectableByMouse);
    mForm->addRow(label, list);
}

void Inspector::buildVariantForm()
{
    const Plan &plan = mDocument->plan(mPath.plan);
    mHeading->setText(tr("Variant %1 of \u201c%2\u201d").arg(mPath.variant + 1).arg(plan.name));
    QStringList conditions;
    for (const Condition &c : plan.variants[std::size_t(mPath.variant)].conditions)
        conditions << describeCondition(c);
    addListRow(tr("Conditions"), QStringLiteral("variantConditions"), conditions);
    // Named after the panel it points to, and wrapped: the dock may be narrow.
    auto *hint = new QLabel(tr("Select a condition on the board or in the Conditions and "
                               "actions panel to edit it."));
    hint->setObjectName(QStringLiteral("variantHint"));
    hint->setWordWrap(true);
    mForm->addRow(QString(), hint);
}

void Inspector::buildStepForm()
{
    const Plan &plan = mDocument->plan(mPath.plan);
    const Step &step = plan.steps[std::size_t(mPath.step)];
    mHeading->setText(tr("Step %1 of \u201c%2\u201d").arg(mPath.step + 1).arg(plan.name));
    QStringList conditions, actions;
    for (const Condition &c : step.conditions)
        conditions << describeCondition(c);
    for (const Action &a : step.actions)
        actions << describeAction(a);
    if (mPath.step == 0)
        conditions = {tr("those of the variant")};
    addListRow(tr("Conditions"), QStringLiteral("stepConditions"), conditions);
    addListRow(tr("Actions"), QStringLiteral("stepActions"), actions);
    mForm->addRow(tr("Note"), noteEditor(step.note));
}

QWidget *Inspector::tagsEditor(const QStringList &tags, int planIndex)
{
    auto *edit = new QLineEdit(tags.join(u' '));
    edit->setObjectName(QStringLiteral("planTags"));
    edit->setPlaceholderText(tr("e.g. corner left-wing"));
    edit->setToolTip(tr("Words that label the plan, separated by spaces; Enter applies"));
    const CheckedField field = checkedField(edit, QStringLiteral("planTagsError"));
    // Like the Name field: one undo step when typing is done, never a
    // half-typed or refused list.
    connect(edit, &QLineEdit::editingFinished, this,
            [this, edit, showError = field.showError, planIndex] {
                const QStringList wanted = splitTags(edit->text());
                const QString problem = tagsProblem(wanted);
                showError(problem);
                if (problem.isEmpty() && wanted != mDocument->plan(planIndex).tags)
                    mDocument->undoStack()->push(new SetPlanTags(mDocument, planIndex, wanted));
            });
    return field.box;
}

QWidget *Inspector::noteEditor(const QString &note)
{
    auto *edit = new MultiLineEdit(note);
    edit->setObjectName(QStringLiteral("stepNote"));
    edit->setMaximumHeight(90);
    edit->setPlaceholderText(tr("A note for the board, e.g. \u201cB calls for the ball\u201d"));
    edit->setToolTip(tr("Shown on the board and in the playbook; Ctrl+Enter or leaving the "
                        "field applies"));
    const CheckedField field = checkedField(edit, QStringLiteral("stepNoteError"));
    const int planIndex = mPath.plan;
    const int stepIndex = mPath.step;
    // Like the Regions and Tags fields: one undo step when typing is done,
    // never a half-typed or refused note.
    connect(edit, &MultiLineEdit::editingFinished, this,
            [this, edit, showError = field.showError, planIndex, stepIndex] {
                showError(applyNote(edit->toPlainText(), planIndex, stepIndex));
            });
    return field.box;
}

QString Inspector::applyNote(const QString &text, int planIndex, int stepIndex)
{
    if (!mDocument || planIndex >= mDocument->planCount() ||
        stepIndex >= int(mDocument->plan(planIndex).steps.size()))
        return {};
    if (text.size() > Step::kMaxNoteLength)
        return tr("At most %1 characters (%2 now)").arg(Step::kMaxNoteLength).arg(text.size());
    // Blank is no note: the file leaves the element out.
    const QString wanted = text.trimmed().isEmpty() ? QString() : text;
    if (wanted != mDocument->plan(planIndex).steps.at(std::size_t(stepIndex)).note)
        mDocument->undoStack()->push(new SetStepNote(mDocument, planIndex, stepIndex, wanted));
    return {};
}

QWidget *Inspector::roleEditor(const QString &role,
                               const std::function<void(const QString &)> &apply)
{
    auto *combo = new QComboBox;
    combo->setEditable(true);
    for (const QString &r : planedit::planRoles(mDocument->plan(mPath.plan)))
        combo->addItem(r);
    combo->setCurrentText(role);
    combo->setToolTip(tr("A role of this plan, or a new name (Enter to apply)"));
    // Applied when chosen or when typing is done, not on every keystroke:
    // half-typed names are not roles.
    // Enter both finishes the edit and activates the item: apply once.
    auto applied = std::make_shared<QString>(role);
    auto commit = [combo, applied, apply] {
        const QString text = combo->currentText().trimmed();
        if (text.isEmpty() || text == *applied)
            return;
        *applied = text;
        apply(text);
    };
    connect(combo, &QComboBox::activated, this, commit);
    connect(combo->lineEdit(), &QLineEdit::editingFinished, this, commit);
    return combo;
}

QWidget *Inspector::regionsEditor(const RegionSet &regions,
                                  const std::function<void(const RegionSet &)> &apply)
{
    auto *edit = new QLineEdit(regions.toString());
    edit->setObjectName(QStringLiteral("regionsEdit"));
    edit->setToolTip(tr("Region numbers 1\u201380, e.g. \u201c23 24 33\u201d or "
                        "\u201c58-60\u201d; Enter applies"));
    const CheckedField field = checkedField(edit, QStringLiteral("regionsError"));
    const auto showError = field.showError;
    // Half-typed values never reach the plan: Enter or leaving the field
    // applies, and only a valid, non-empty set.
    connect(edit, &QLineEdit::editingFinished, this, [edit, apply, showError] {
        QString message;
        const auto parsed = RegionSet::parse(edit->text(), &message);
        if (parsed && parsed->isEmpty())
            message = tr("At least one region");
        showError(parsed && !parsed->isEmpty() ? QString() : message);
        if (parsed && !parsed->isEmpty())
            apply(*parsed);
    });
    return field.box;
}

QWidget *Inspector::regionEditor(int region, std::function<void(int)> apply)
{
    auto *spin = new QSpinBox;
    spin->setRange(1, kRegionCount);
    spin->setValue(std::max(1, region));
    spin->setToolTip(tr("Target region 1\u201380"));
    connect(spin, &QSpinBox::valueChanged, this, std::move(apply));
    return spin;
}

void Inspector::pushCondition(const Condition &condition, int mergeKey)
{
    if (condition == planedit::conditionAt(mDocument->planbase(), mPath))
        return;
    mApplying = true;
    mDocument->undoStack()->push(new SetCondition(mDocument, mPath, condition, mergeKey));
    mApplying = false;
}

void Inspector::pushAction(const Action &action, int mergeKey)
{
    if (action == planedit::actionAt(mDocument->planbase(), mPath))
        return;
    mApplying = true;
    mDocument->undoStack()->push(new SetAction(mDocument, mPath, action, mergeKey));
    mApplying = false;
}

template <class T> T Inspector::selected() const
{
    if constexpr (IsAlternative<T, Condition>::value)
        return std::get<T>(planedit::conditionAt(mDocument->planbase(), mPath));
    else
        return std::get<T>(planedit::actionAt(mDocument->planbase(), mPath));
}

template <class T, class Member> auto Inspector::fieldSetter(Member member, int mergeKey)
{
    using Value = std::remove_cvref_t<decltype(std::declval<T &>().*member)>;
    return [this, member, mergeKey](const Value &value) {
        T next = selected<T>();
        next.*member = value;
        if constexpr (IsAlternative<T, Condition>::value)
            pushCondition(next, mergeKey);
        else
            pushAction(next, mergeKey);
    };
}

int Inspector::fieldMergeKey()
{
    return EditPlan::newMergeKey();
}

void Inspector::buildConditionForm()
{
    const Condition condition = planedit::conditionAt(mDocument->planbase(), mPath);
    mHeading->setText(conditionTitle(condition));
    std::visit(
        [this](const auto &c) {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, PassLineFreeCondition>)
                addPassLineFreeRows(c);
            else if constexpr (std::is_same_v<T, FreeCondition>)
                addFreeRows(c);
            else if constexpr (std::is_same_v<T, GameStateCondition>)
                addGameStateRows(c);
            else if constexpr (std::is_base_of_v<CountCondition, T>)
                addCountRows(c); // opponents, teammates
            else
                addRoleAndRegionsRows(c); // ball carrier, player
        },
        condition);
}

template <class T> void Inspector::addRoleAndRegionsRows(const T &condition)
{
    const QString oldRole = condition.role;
    mForm->addRow(tr("Role"),
                  roleEditor(condition.role, [this, oldRole,
                                              setRole = fieldSetter<T>(&T::role, fieldMergeKey())](
                                                 const QString &role) {
                      const auto roles = planedit::planRoles(mDocument->plan(mPath.plan));
                      if (std::find(roles.begin(), roles.end(), role) == roles.end()) {
                          // A new name renames the role throughout the plan.
                          mDocument->undoStack()->push(
                              new RenameRole(mDocument, mPath.plan, oldRole, role));
                          return;
                      }
                      setRole(role);
                  }));
    // Each applied set of regions is one step.
    mForm->addRow(tr("Regions"), regionsEditor(condition.regions, fieldSetter<T>(&T::regions, 0)));
}

void Inspector::addPassLineFreeRows(const PassLineFreeCondition &condition)
{
    using T = PassLineFreeCondition;
    mForm->addRow(tr("From"),
                  roleEditor(condition.from, fieldSetter<T>(&T::from, fieldMergeKey())));
    mForm->addRow(tr("To"), roleEditor(condition.to, fieldSetter<T>(&T::to, fieldMergeKey())));
    auto *clearance = millimetreSpin(condition.clearance,
                                     tr("No opponent centre may come this close to the pass line"));
    connect(clearance, &QDoubleSpinBox::valueChanged, this,
            fieldSetter<T>(&T::clearance, fieldMergeKey()));
    mForm->addRow(tr("Clearance"), clearance);
}

void Inspector::addFreeRows(const FreeCondition &condition)
{
    using T = FreeCondition;
    mForm->addRow(tr("Role"),
                  roleEditor(condition.role, fieldSetter<T>(&T::role, fieldMergeKey())));
    auto *radius =
        millimetreSpin(condition.radius, tr("No opponent centre may come this close to the robot"));
    connect(radius, &QDoubleSpinBox::valueChanged, this,
            fieldSetter<T>(&T::radius, fieldMergeKey()));
    mForm->addRow(tr("Radius"), radius);
}

template <class T> void Inspector::addCountRows(const T &condition)
{
    // Each applied set of regions is one step.
    mForm->addRow(tr("Regions"), regionsEditor(condition.regions, fieldSetter<T>(&T::regions, 0)));
    auto *min = new QSpinBox;
    min->setRange(0, 11);
    min->setValue(condition.min);
    min->setObjectName(QStringLiteral("minSpin"));
    auto *max = new QSpinBox;
    max->setRange(CountCondition::kUnbounded, 11);
    max->setSpecialValueText(tr("no limit"));
    max->setValue(condition.max);
    max->setObjectName(QStringLiteral("maxSpin"));
    connect(min, &QSpinBox::valueChanged, this, fieldSetter<T>(&T::min, fieldMergeKey()));
    connect(max, &QSpinBox::valueChanged, this, fieldSetter<T>(&T::max, fieldMergeKey()));
    mForm->addRow(tr("At least"), min);
    mForm->addRow(tr("At most"), max);
}

void Inspector::addGameStateRows(const GameStateCondition &condition)
{
    auto *grid = new QWidget;
    grid->setObjectName(QStringLiteral("gameStates"));
    auto *layout = new QGridLayout(grid);
    layout->setContentsMargins(0, 0, 0, 0);
    // Running first, then each set piece in a row: ours, theirs.
    for (int i = 0; i < kGameStateCount; ++i) {
        const GameState state = GameState(i);
        auto *box = new QCheckBox(gameStateName(state));
        box->setObjectName(gameStateName(state));
        box->setChecked(condition.states.contains(state));
        layout->addWidget(box, (i + 1) / 2, i == 0 ? 0 : (i + 1) % 2);
        connect(box, &QCheckBox::toggled, this,
                [this, box, state](bool on) { toggleGameState(box, state, on); });
    }
    grid->setToolTip(tr("The variant applies in these game states only; a variant without a "
                        "game state applies in running play"));
    mForm->addRow(grid); // the heading says what they are
}

void Inspector::toggleGameState(QCheckBox *box, GameState state, bool on)
{
    auto next = selected<GameStateCondition>();
    GameStates states;
    for (int s = 0; s < kGameStateCount; ++s)
        if (GameState(s) == state ? on : next.states.contains(GameState(s)))
            states.insert(GameState(s));
    if (states.isEmpty()) { // a condition names at least one state
        const QSignalBlocker block(box);
        box->setChecked(true);
        return;
    }
    next.states = states;
    pushCondition(next, 0); // each click is one step
}

void Inspector::buildActionForm()
{
    const Action action = planedit::actionAt(mDocument->planbase(), mPath);
    mHeading->setText(actionTitle(actionKind(action)));
    std::visit(
        [this](const auto &a) {
            if constexpr (std::is_same_v<std::decay_t<decltype(a)>, PassAction>)
                addPassActionRows(a);
            else
                addRoleActionRows(a); // dribble, goal shot, move
        },
        action);
}

template <class T> void Inspector::addRoleActionRows(const T &action)
{
    mForm->addRow(tr("Role"), roleEditor(action.role, fieldSetter<T>(&T::role, fieldMergeKey())));
    if constexpr (requires { action.to; })
        mForm->addRow(tr("Target"),
                      regionEditor(action.to, fieldSetter<T>(&T::to, fieldMergeKey())));
}

void Inspector::addPassActionRows(const PassAction &action)
{
    using T = PassAction;
    mForm->addRow(tr("From"), roleEditor(action.from, fieldSetter<T>(&T::from, fieldMergeKey())));
    mForm->addRow(tr("To"), roleEditor(action.to, fieldSetter<T>(&T::to, fieldMergeKey())));
}

} // namespace sc
