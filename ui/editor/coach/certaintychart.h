// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/selection/beta22.h"

#include <QtCharts/QChartView>

namespace sc {

/// How sure the Coach is of one expert record: the record's Beta 2-2
/// distribution (paper §4.2) plotted over [0, 1], with its mode (the
/// expert's estimate) and the 90% credible interval shaded.
class CertaintyChart : public QChartView
{
    Q_OBJECT
public:
    explicit CertaintyChart(QWidget *parent = nullptr);

    /// Shows @p record of @p key, or an empty chart when @p key is empty.
    void showRecord(const QString &key, const Record &record, Factors factors);
    QString key() const { return mKey; }
    /// The mode and the interval drawn (for tests and the caption).
    double mode() const { return mMode; }
    std::pair<double, double> interval() const { return mInterval; }

private:
    QString mKey;
    double mMode = 0;
    std::pair<double, double> mInterval{0, 0};
};

} // namespace sc
