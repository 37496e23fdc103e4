// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/learningchart.h"

#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

namespace sc {

LearningChart::LearningChart(QWidget *parent) : QChartView(parent)
{
    setObjectName(QStringLiteral("learningChart"));
    setRenderHint(QPainter::Antialiasing);
    setMinimumHeight(200);
    auto *chart = new QChart;
    chart->setTitle(tr("Run to see how fast the Coach learns"));
    chart->setMargins(QMargins(2, 2, 2, 2));
    // Five entries share the panel's width: a smaller font keeps their
    // names whole, and a name that is still cut shows whole on hover.
    QLegend *legend = chart->legend();
    legend->setAlignment(Qt::AlignBottom);
    legend->setShowToolTips(true);
    QFont small = legend->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    legend->setFont(small);
    setChart(chart);
}

void LearningChart::setReports(const std::vector<SimulationReport> &reports, int points)
{
    QChart *c = chart();
    c->removeAllSeries();
    for (QAbstractAxis *axis : c->axes())
        c->removeAxis(axis);
    if (reports.empty())
        return;
    int episodes = 0;
    double oracle = 0;
    for (const SimulationReport &r : reports) {
        auto *series = new QLineSeries;
        series->setName(policyName(r.policy));
        const std::vector<double> rates = r.curve(points);
        const double width = rates.empty() ? 0 : double(r.episodes) / double(rates.size());
        for (int i = 0; i < int(rates.size()); ++i)
            series->append((i + 0.5) * width, rates[std::size_t(i)]);
        c->addSeries(series);
        episodes = std::max(episodes, r.episodes);
        oracle = r.oracleRate;
    }
    auto *best = new QLineSeries;
    best->setName(tr("best")); // the status line gives its rate
    best->append(0, oracle);
    best->append(episodes, oracle);
    QPen dashed = best->pen();
    dashed.setStyle(Qt::DashLine);
    best->setPen(dashed);
    c->addSeries(best);
    auto *x = new QValueAxis;
    x->setRange(0, std::max(1, episodes));
    x->setLabelFormat(QStringLiteral("%d"));
    x->setTitleText(tr("episode"));
    auto *y = new QValueAxis;
    y->setRange(0, 1); // untitled: the chart's title says it is the success rate
    c->addAxis(x, Qt::AlignBottom);
    c->addAxis(y, Qt::AlignLeft);
    for (QAbstractSeries *s : c->series()) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
    c->setTitle(tr("Success rate over %1 episodes, in %2 windows").arg(episodes).arg(points));
}

QStringList LearningChart::seriesNames() const
{
    QStringList names;
    for (QAbstractSeries *s : chart()->series())
        names << s->name();
    return names;
}

} // namespace sc
