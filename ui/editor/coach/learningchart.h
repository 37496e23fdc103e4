// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/execution/simulator.h"

#include <QtCharts/QChartView>

#include <vector>

namespace sc {

/// Success rate over episodes, one line per policy, with the oracle's
/// rate (the best plan's true probability) as a dashed line.
class LearningChart : public QChartView
{
    Q_OBJECT
public:
    explicit LearningChart(QWidget *parent = nullptr);

    /// Plots each report's success rate over @p points equal windows.
    void setReports(const std::vector<SimulationReport> &reports, int points = 50);
    /// The policies plotted, in order (for tests).
    QStringList seriesNames() const;
};

} // namespace sc
