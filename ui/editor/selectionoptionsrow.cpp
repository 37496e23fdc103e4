// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/selectionoptionsrow.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QSignalBlocker>

namespace sc {

SelectionOptionsRow::SelectionOptionsRow(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("selectionOptions"));
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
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
}

CoachOptions SelectionOptionsRow::options(const CoachOptions &base) const
{
    CoachOptions o = base;
    o.selection = SelectionRule(mRule->currentData().toInt());
    o.context = mContext->isChecked();
    o.discount = mDiscount->value();
    o.detectChange = mDetectChange->isChecked();
    return o;
}

void SelectionOptionsRow::setOptions(const CoachOptions &options)
{
    const QSignalBlocker a(mRule);
    const QSignalBlocker b(mContext);
    const QSignalBlocker c(mDiscount);
    const QSignalBlocker d(mDetectChange);
    // Only what differs: resetting a control being edited would move its cursor.
    if (const int i = mRule->findData(int(options.selection)); i != mRule->currentIndex())
        mRule->setCurrentIndex(i);
    if (mContext->isChecked() != options.context)
        mContext->setChecked(options.context);
    if (mDiscount->value() != options.discount)
        mDiscount->setValue(options.discount);
    if (mDetectChange->isChecked() != options.detectChange)
        mDetectChange->setChecked(options.detectChange);
}

} // namespace sc
