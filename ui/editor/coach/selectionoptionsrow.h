// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/selection/coachoptions.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QHBoxLayout;
class QSpinBox;

namespace sc {

/// Two compact rows of the adaptive options (CoachOptions): the selection
/// rule, context-aware records, the discount and change detection; then the
/// success and failure factors, Thompson's sharpening and the Adaptive
/// preset (CoachOptions::adaptive(), what `coach --adaptive` stands for). It only edits the
/// options; the Coach panel hands them to the CoachSession.
class SelectionOptionsRow : public QWidget
{
    Q_OBJECT
public:
    explicit SelectionOptionsRow(QWidget *parent = nullptr);

    /// The rule, context, discount, detection, factors and sharpening
    /// shown; the samples and their seed from @p base.
    CoachOptions options(const CoachOptions &base) const;
    void setOptions(const CoachOptions &options);

signals:
    /// The coach changed one of the controls.
    void edited();

private:
    QHBoxLayout *makeRuleRow();
    QHBoxLayout *makeFactorsRow();

    QComboBox *mRule;
    QCheckBox *mContext;
    QDoubleSpinBox *mDiscount;
    QCheckBox *mDetectChange;
    QDoubleSpinBox *mSuccessFactor;
    QDoubleSpinBox *mFailureFactor;
    QSpinBox *mSharpen;
};

} // namespace sc
