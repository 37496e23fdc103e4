// SPDX-License-Identifier: GPL-3.0-or-later
// sc-adaptationplot: the learning curves of docs/adaptation.md, drawn with
// QPainter. For each policy, the chosen plans' true success probability as
// a fraction of the oracle's, episode by episode, averaged over every
// (situation x opponent) case and seed, smoothed over 10 episodes; a second
// panel does the same against opponents that switch half-way.
//
//   sc-adaptationplot PLANBASE --situations S1,S2,.. --opponents DIR --seeds N
//                     --episodes N --output FILE.png
#include "engine/execution/simulator.h"
#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "engine/model/opponentprofile.h"

#include <QCommandLineParser>
#include <QDir>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QTextStream>

using namespace sc;

namespace {

struct Policy
{
    QString name;
    SimulationPolicy policy;
    CoachOptions options;
    QColor colour;
};

std::vector<Policy> policies()
{
    CoachOptions thompson;
    thompson.selection = SelectionRule::Thompson;
    CoachOptions context = thompson;
    context.context = true;
    return {
        {QStringLiteral("paper"), SimulationPolicy::Coach, {}, QColor(0xd6, 0x27, 0x28)},
        {QStringLiteral("thompson"), SimulationPolicy::Coach, thompson, QColor(0xff, 0x7f, 0x0e)},
        {QStringLiteral("thompson+context"), SimulationPolicy::Coach, context,
         QColor(0x2c, 0xa0, 0x2c)},
        {QStringLiteral("adaptive"), SimulationPolicy::Coach, CoachOptions::adaptive(),
         QColor(0x1f, 0x77, 0xb4)},
        {QStringLiteral("weights"), SimulationPolicy::Weights, {}, QColor(0x94, 0x67, 0xbd)},
        {QStringLiteral("uniform"), SimulationPolicy::Uniform, {}, QColor(0x7f, 0x7f, 0x7f)}};
}

/// The mean curve of one policy over the cases; @p after: the opponent of
/// each case switches to the next one at half-time.
std::vector<double> meanCurve(const Planbase &pb, const std::vector<Situation> &situations,
                              const std::vector<OpponentProfile> &opponents, const Policy &p,
                              int seeds, int episodes, bool switching)
{
    std::vector<double> sum(std::size_t(episodes), 0);
    int runs = 0;
    for (const Situation &s : situations) {
        for (std::size_t o = 0; o < opponents.size(); ++o) {
            for (int seed = 1; seed <= seeds; ++seed) {
                Coach coach(pb);
                coach.setOptions(p.options);
                Simulator sim(coach, s, opponents[o]);
                if (switching)
                    sim.setSwitch(opponents[(o + 1) % opponents.size()], episodes / 2);
                sim.setRecordChosen(true);
                const SimulationReport r = sim.run(p.policy, episodes, std::uint64_t(seed));
                if (r.chosenProbabilities.empty())
                    continue;
                ++runs;
                for (int e = 0; e < episodes; ++e) {
                    const double best =
                        switching && e >= episodes / 2 ? r.oracleRateAfter : r.oracleRate;
                    sum[std::size_t(e)] +=
                        best > 0 ? r.chosenProbabilities[std::size_t(e)] / best : 0;
                }
            }
        }
    }
    for (double &v : sum)
        v /= std::max(runs, 1);
    return sum;
}

void drawPanel(QPainter &g, const QRectF &area, const QString &title,
               const std::vector<std::vector<double>> &curves, const std::vector<Policy> &ps)
{
    const QRectF plot = area.adjusted(60, 36, -20, -44);
    g.setPen(Qt::black);
    g.drawText(area.adjusted(0, 6, 0, 0), Qt::AlignHCenter | Qt::AlignTop, title);
    const double lo = 0.4;
    auto y = [&](double v) {
        return plot.bottom() - (std::clamp(v, lo, 1.05) - lo) / (1.05 - lo) * plot.height();
    };
    const int episodes = int(curves.front().size());
    auto x = [&](double e) { return plot.left() + e / episodes * plot.width(); };
    g.setPen(QColor(0xdd, 0xdd, 0xdd));
    for (double v = 0.5; v <= 1.0001; v += 0.1) {
        g.drawLine(QPointF(plot.left(), y(v)), QPointF(plot.right(), y(v)));
        g.setPen(Qt::black);
        g.drawText(QRectF(area.left(), y(v) - 8, 54, 16), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(v, 'f', 1));
        g.setPen(QColor(0xdd, 0xdd, 0xdd));
    }
    g.setPen(Qt::black);
    for (int e = 0; e <= episodes; e += 100)
        g.drawText(QRectF(x(e) - 30, plot.bottom() + 4, 60, 16), Qt::AlignCenter,
                   QString::number(e));
    g.drawText(QRectF(plot.left(), plot.bottom() + 20, plot.width(), 16), Qt::AlignCenter,
               QStringLiteral("episode  (y: chosen plan's true rate / oracle, 10-episode mean)"));
    g.drawRect(plot);
    constexpr int kSmooth = 10;
    for (std::size_t c = 0; c < curves.size(); ++c) {
        QPainterPath path;
        for (int e = 0; e + kSmooth <= episodes; e += kSmooth) {
            double m = 0;
            for (int k = 0; k < kSmooth; ++k)
                m += curves[c][std::size_t(e + k)];
            const QPointF pt(x(e + kSmooth / 2.0), y(m / kSmooth));
            e == 0 ? path.moveTo(pt) : path.lineTo(pt);
        }
        g.setPen(QPen(ps[c].colour, 2));
        g.drawPath(path);
        g.drawText(QPointF(plot.left() + 10, plot.top() + 16 + 16 * double(c)), ps[c].name);
    }
}

} // namespace

int main(int argc, char **argv)
{
    QGuiApplication app(argc, argv); // text needs a GUI application (offscreen is fine)
    QCommandLineParser parser;
    const QCommandLineOption situationsOpt(QStringLiteral("situations"), QStringLiteral("Paths."),
                                           QStringLiteral("S,..."));
    const QCommandLineOption opponentsOpt(QStringLiteral("opponents"), QStringLiteral("Paths."),
                                          QStringLiteral("P,..."));
    const QCommandLineOption seedsOpt(QStringLiteral("seeds"), QStringLiteral("Seeds."),
                                      QStringLiteral("N"), QStringLiteral("5"));
    const QCommandLineOption episodesOpt(QStringLiteral("episodes"), QStringLiteral("Episodes."),
                                         QStringLiteral("N"), QStringLiteral("500"));
    const QCommandLineOption outputOpt(QStringLiteral("output"), QStringLiteral("PNG."),
                                       QStringLiteral("FILE"));
    parser.addOptions({situationsOpt, opponentsOpt, seedsOpt, episodesOpt, outputOpt});
    parser.addPositionalArgument(QStringLiteral("PLANBASE"), QStringLiteral("The planbase."));
    parser.addHelpOption();
    parser.process(app);
    QTextStream err(stderr);
    if (parser.positionalArguments().size() != 1 || !parser.isSet(outputOpt)) {
        err << "usage: sc-adaptationplot PLANBASE --situations S,.. --opponents P,.. --output "
               "FILE.png\n";
        return 2;
    }
    const PlanbaseReadResult pb = readPlanbaseFile(parser.positionalArguments().first());
    if (!pb.value) {
        err << "cannot read the planbase\n";
        return 1;
    }
    std::vector<Situation> situations;
    for (const QString &f : parser.value(situationsOpt).split(u',')) {
        SituationReadResult s = readSituationFile(f);
        if (!s.value) {
            err << f << ": cannot read\n";
            return 1;
        }
        situations.push_back(*s.value);
    }
    std::vector<OpponentProfile> opponents;
    for (const QString &f : parser.value(opponentsOpt).split(u',')) {
        OpponentReadResult o = readOpponentFile(f);
        if (!o.value) {
            err << f << ": cannot read\n";
            return 1;
        }
        opponents.push_back(*o.value);
    }
    const int seeds = parser.value(seedsOpt).toInt();
    const int episodes = std::max(100, parser.value(episodesOpt).toInt());
    const auto ps = policies();
    QImage image(1400, 560, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter g(&image);
    g.setRenderHint(QPainter::Antialiasing);
    for (int panel = 0; panel < 2; ++panel) {
        std::vector<std::vector<double>> curves;
        for (const Policy &p : ps)
            curves.push_back(
                meanCurve(*pb.value, situations, opponents, p, seeds, episodes, panel == 1));
        drawPanel(g, QRectF(700 * panel, 0, 700, 560),
                  panel == 0 ? QStringLiteral("fixed opponents")
                             : QStringLiteral("opponent switches at episode %1").arg(episodes / 2),
                  curves, ps);
    }
    g.end();
    if (!image.save(parser.value(outputOpt))) {
        err << parser.value(outputOpt) << ": cannot write\n";
        return 1;
    }
    return 0;
}
