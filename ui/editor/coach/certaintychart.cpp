// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/certaintychart.h"

#include <QtCharts/QAreaSeries>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

namespace sc {

namespace {
constexpr int kSamples = 200;
} // namespace

CertaintyChart::CertaintyChart(QWidget *parent) : QChartView(parent)
{
    setObjectName(QStringLiteral("certaintyChart"));
    setRenderHint(QPainter::Antialiasing);
    setMinimumHeight(150);
    auto *chart = new QChart;
    chart->legend()->hide();
    chart->setTitle(tr("Select a record to see how sure the Coach is"));
    chart->setMargins(QMargins(2, 2, 2, 2));
    setChart(chart);
}

// Over 60 lines before .clang-tidy set the limit; split it when it next changes.
// NOLINTNEXTLINE(readability-function-size)
void CertaintyChart::showRecord(const QString &key, const Record &record, Factors factors)
{
    QChart *chart = this->chart();
    chart->removeAllSeries();
    for (QAbstractAxis *axis : chart->axes())
        chart->removeAxis(axis);
    mKey = key;
    if (key.isEmpty()) {
        chart->setTitle(tr("Select a record to see how sure the Coach is"));
        return;
    }
    const Beta22 beta(record, factors);
    mMode = beta.mode();
    mInterval = beta.credibleInterval(0.9);

    auto *curve = new QLineSeries;
    auto *inside = new QLineSeries;
    auto *base = new QLineSeries;
    double top = 0;
    for (int i = 0; i <= kSamples; ++i) {
        const double x = double(i) / kSamples;
        const double y = beta.density(x);
        top = std::max(top, y);
        curve->append(x, y);
        if (x >= mInterval.first && x <= mInterval.second) {
            inside->append(x, y);
            base->append(x, 0);
        }
    }
    auto *area = new QAreaSeries(inside, base);
    QColor shade = palette().color(QPalette::Highlight);
    shade.setAlpha(80);
    area->setBrush(shade);
    area->setPen(Qt::NoPen);
    auto *modeLine = new QLineSeries;
    modeLine->append(mMode, 0);
    modeLine->append(mMode, beta.density(mMode));
    QPen dashed(palette().color(QPalette::Text));
    dashed.setStyle(Qt::DashLine);
    modeLine->setPen(dashed);

    chart->addSeries(area);
    chart->addSeries(curve);
    chart->addSeries(modeLine);
    auto *x = new QValueAxis;
    x->setRange(0, 1);
    x->setTitleText(tr("chance of success"));
    auto *y = new QValueAxis;
    y->setRange(0, top * 1.08);
    y->setLabelFormat(QStringLiteral("%.1f"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (QAbstractSeries *s : chart->series()) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
    chart->setTitle(tr("%1: %2 succeeded, %3 failed \u00b7 mode %4 \u00b7 90% in [%5, %6]")
                        .arg(key)
                        .arg(Record::countText(record.success))
                        .arg(Record::countText(record.failure))
                        .arg(mMode, 0, 'f', 3)
                        .arg(mInterval.first, 0, 'f', 2)
                        .arg(mInterval.second, 0, 'f', 2));
    setToolTip(tr("Beta(%1, %2): the Beta 2-2 distribution of this record")
                   .arg(beta.alpha())
                   .arg(beta.beta()));
}

} // namespace sc
