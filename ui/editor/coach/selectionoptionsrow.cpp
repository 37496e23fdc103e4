// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/selectionoptionsrow.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace sc {

SelectionOptionsRow::SelectionOptionsRow(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("selectionOptions"));
    auto *rows = new QVBoxLayout(this);
    rows->setContentsMargins(0, 0, 0, 0);
    rows->setSpacing(2);
    rows->addLayout(makeRuleRow());
    rows->addLayout(makeFactorsRow());
}

QHBoxLayout *SelectionOptionsRow::makeRuleRow()
{
    auto *row = new QHBoxLayout;
    row->setSpacing(4); // four controls in a dock 330 px wide
    mRule = new QComboBox;
    mRule->setObjectName(QStringLiteral("selectionRuleBox"));
    mRule->addItem(tr("Proportional"), int(SelectionRule::Proportional));
    mRule->addItem(tr("Thompson"), int(SelectionRule::Thompson));
    mRule->addItem(tr("Greedy"), int(SelectionRule::GreedyMode));
    mRule->setToolTip(tr("How the Coach chooses: in proportion to the scores (the paper), by "
                         "Thompson sampling of the experts' Beta 2-2 records, or always the best "
                         "score (greedy-mode)"));
    mContext = new QCheckBox(tr("Context"));
    mContext->setObjectName(QStringLiteral("contextBox"));
    mContext->setToolTip(tr("Context-aware records: dribbles, passes and shots also learn by "
                            "region, backing off to the record of their kind while a region has "
                            "few observations"));
    mDiscount = new QDoubleSpinBox;
    mDiscount->setObjectName(QStringLiteral("discountBox"));
    mDiscount->setRange(0.5, 1);
    mDiscount->setSingleStep(0.01);
    mDiscount->setDecimals(2);
    mDiscount->setValue(1);
    mDiscount->setPrefix(QStringLiteral("\u03b3 "));
    mDiscount->setKeyboardTracking(false); // a value once typed, not at every key
    mDiscount->setToolTip(tr("Forgetting: each update first multiplies a record's counts by "
                             "\u03b3 (1 keeps every count, the paper; lower follows an opponent "
                             "that changes)"));
    mDetectChange = new QCheckBox(tr("Detect"));
    mDetectChange->setObjectName(QStringLiteral("detectChangeBox"));
    mDetectChange->setToolTip(tr("Change detection: when a plan does far worse than its record "
                                 "says (a CUSUM test), every record is shrunk to 2 observations "
                                 "and the Coach explores again"));
    row->addWidget(mRule, 1);
    row->addWidget(mContext);
    row->addWidget(mDiscount);
    row->addWidget(mDetectChange);
    connect(mRule, &QComboBox::activated, this, &SelectionOptionsRow::edited);
    connect(mContext, &QCheckBox::toggled, this, &SelectionOptionsRow::edited);
    connect(mDiscount, &QDoubleSpinBox::valueChanged, this, &SelectionOptionsRow::edited);
    connect(mDetectChange, &QCheckBox::toggled, this, &SelectionOptionsRow::edited);
    return row;
}

QHBoxLayout *SelectionOptionsRow::makeFactorsRow()
{
    // The paper's success and failure factors, and the preset that sets them too.
    auto *row = new QHBoxLayout;
    row->setSpacing(4);
    auto factorBox = [this](const char *name, const QString &prefix, const QString &tip) {
        auto *box = new QDoubleSpinBox;
        box->setObjectName(QString::fromLatin1(name));
        box->setRange(0.1, 10);
        box->setSingleStep(0.5);
        box->setDecimals(1);
        box->setValue(1);
        box->setPrefix(prefix);
        box->setKeyboardTracking(false);
        box->setToolTip(tip);
        connect(box, &QDoubleSpinBox::valueChanged, this, &SelectionOptionsRow::edited);
        return box;
    };
    mSuccessFactor = factorBox("successFactorBox", tr("\u2713\u00d7"),
                               tr("Success factor: how much one observed success weighs in "
                                  "every record (1, the paper's default)"));
    mFailureFactor = factorBox("failureFactorBox", tr("\u2717\u00d7"),
                               tr("Failure factor: how much one observed failure weighs in "
                                  "every record (1, the paper's default)"));
    mSharpen = new QSpinBox;
    mSharpen->setObjectName(QStringLiteral("sharpenBox"));
    mSharpen->setRange(0, 9999);
    mSharpen->setSingleStep(50);
    mSharpen->setPrefix(tr("↗ "));
    mSharpen->setSpecialValueText(tr("↗ off"));
    mSharpen->setKeyboardTracking(false);
    mSharpen->setToolTip(tr("Thompson, sharpening with experience over N plays: a draw weighs "
                            "every count by (N + n) / 2N, n the plays the Coach remembers, so "
                            "it explores widely at first and commits as it learns (off: the "
                            "counts as they are)"));
    connect(mSharpen, &QSpinBox::valueChanged, this, &SelectionOptionsRow::edited);
    auto *preset = new QPushButton(tr("Adaptive"));
    preset->setObjectName(QStringLiteral("adaptivePresetButton"));
    preset->setToolTip(tr("The preset the adaptation benchmark found best (coach --adaptive): "
                          "Thompson, context records, change detection, sharpening over 100 "
                          "plays, factors 1, no discount"));
    connect(preset, &QPushButton::clicked, this, [this] {
        setOptions(CoachOptions::adaptive());
        emit edited();
    });
    row->addWidget(mSuccessFactor, 1);
    row->addWidget(mFailureFactor, 1);
    row->addWidget(mSharpen);
    row->addWidget(preset);
    return row;
}

CoachOptions SelectionOptionsRow::options(const CoachOptions &base) const
{
    CoachOptions o = base;
    o.selection = SelectionRule(mRule->currentData().toInt());
    o.context = mContext->isChecked();
    o.discount = mDiscount->value();
    o.detectChange = mDetectChange->isChecked();
    o.factors = {mSuccessFactor->value(), mFailureFactor->value()};
    o.sharpen = mSharpen->value();
    return o;
}

void SelectionOptionsRow::setOptions(const CoachOptions &options)
{
    const QSignalBlocker a(mRule);
    const QSignalBlocker b(mContext);
    const QSignalBlocker c(mDiscount);
    const QSignalBlocker d(mDetectChange);
    const QSignalBlocker e(mSuccessFactor);
    const QSignalBlocker f(mFailureFactor);
    const QSignalBlocker g(mSharpen);
    // Only what differs: resetting a control being edited would move its cursor.
    if (const int i = mRule->findData(int(options.selection)); i != mRule->currentIndex())
        mRule->setCurrentIndex(i);
    if (mContext->isChecked() != options.context)
        mContext->setChecked(options.context);
    if (mDiscount->value() != options.discount)
        mDiscount->setValue(options.discount);
    if (mDetectChange->isChecked() != options.detectChange)
        mDetectChange->setChecked(options.detectChange);
    if (mSuccessFactor->value() != options.factors.success)
        mSuccessFactor->setValue(options.factors.success);
    if (mFailureFactor->value() != options.factors.failure)
        mFailureFactor->setValue(options.factors.failure);
    if (mSharpen->value() != options.sharpen)
        mSharpen->setValue(int(options.sharpen));
}

} // namespace sc
