// SPDX-License-Identifier: GPL-3.0-or-later
// bench_render: median frame time of the field renderer through OSMesa.
//
//   bench_render [--frames N] [--write DIR] [--playbook FILE.pdf]
//
// Renders a busy plan (five roles, six steps, twelve robots and the roles
// of the plan) at 1280x800 and 1920x1080, warm (the board's instances are
// reused and only the scene changes, as when the pointer moves over the
// canvas) and cold (the view moves every frame, so the board is laid out
// again, as while panning). A frame is timed from the start of render()
// until the pixels are in the QImage; no PNG encoding. The last column is
// the CPU time of the whole process per frame (llvmpipe renders on all
// cores), which says more than the wall time on a busy machine. With --write, the first frame of
// each configuration is saved as a PNG in DIR to look at; with --playbook, the fixtures' playbook
// is written (and timed) too.
#include "tests/tst_render_fixtures.h"
#include "ui/render/gl/guiapplication.h"
#include "ui/render/gl/offscreenrenderer.h"
#include "ui/render/renderjobs.h"
#include "ui/render/scene/planscene.h"
#include "ui/render/scene/scenelayout.h"

#include <QDir>
#include <QElapsedTimer>
#include <QTextStream>

#include <sys/resource.h>

#include <algorithm>
#include <numeric>
#include <vector>

using namespace sc;

namespace {

double processCpuMs()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto ms = [](const timeval &t) {
        return double(t.tv_sec) * 1e3 + double(t.tv_usec) / 1e3;
    };
    return ms(usage.ru_utime) + ms(usage.ru_stime);
}

struct Result
{
    double median = 0, mean = 0, p90 = 0, min = 0, cpu = 0;
};

Result summarize(std::vector<double> times, double cpuTotal)
{
    std::sort(times.begin(), times.end());
    Result r;
    r.median = times[times.size() / 2];
    r.mean = std::accumulate(times.begin(), times.end(), 0.0) / double(times.size());
    r.p90 = times[std::min(times.size() - 1, times.size() * 9 / 10)];
    r.min = times.front();
    r.cpu = cpuTotal / double(times.size());
    return r;
}

} // namespace

// Over 60 lines before .clang-tidy set the limit; split it when it next changes.
// NOLINTNEXTLINE(readability-function-size)
int main(int argc, char **argv)
{
    const auto app = ensureGuiApplication(argc, argv);
    const QStringList args = QCoreApplication::arguments();
    int frames = 60;
    QString writeDir;
    QString playbook;
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--frames") && i + 1 < args.size())
            frames = std::max(3, args[++i].toInt());
        else if (args[i] == QLatin1String("--write") && i + 1 < args.size())
            writeDir = args[++i];
        else if (args[i] == QLatin1String("--playbook") && i + 1 < args.size())
            playbook = args[++i];
    }
    QTextStream out(stdout);

    OffscreenRenderer renderer;
    if (!renderer.isValid()) {
        QTextStream(stderr) << "bench_render: " << renderer.errorString() << '\n';
        return 1;
    }
    const Planbase pb = renderfixtures::planbase();
    if (!playbook.isEmpty()) {
        QElapsedTimer timer;
        timer.start();
        QString error;
        if (!writePlaybookPdf(pb, playbook, &error)) {
            QTextStream(stderr) << "bench_render: " << error << '\n';
            return 1;
        }
        out << "playbook: " << playbook << " in " << timer.elapsed() << " ms\n";
    }
    const Situation situation = renderfixtures::wingSituation();
    FieldScene busy = buildPlanScene(pb, 1, std::nullopt, &situation);
    busy.title = QStringLiteral("left-overload");

    out << "scene: " << busy.robots.size() << " robots, " << busy.arrows.size() << " arrows, "
        << busy.regions.size() << " region shades, " << frames << " frames per row\n";
    out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
               .arg(QStringLiteral("size"), -10)
               .arg(QStringLiteral("board"), -6)
               .arg(QStringLiteral("median"), 8)
               .arg(QStringLiteral("mean"), 8)
               .arg(QStringLiteral("p90"), 8)
               .arg(QStringLiteral("min"), 8)
               .arg(QStringLiteral("cpu/frame"), 10);
    for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)}) {
        for (const bool cold : {false, true}) {
            const ViewTransform fitted = fitSceneView(busy, QSizeF(size));
            renderer.render(busy, fitted); // warm-up: shader compiles, atlas
            if (!writeDir.isEmpty()) {
                QDir().mkpath(writeDir);
                renderer.render(busy, fitted)
                    .save(QStringLiteral("%1/bench-%2x%3.png")
                              .arg(writeDir)
                              .arg(size.width())
                              .arg(size.height()));
            }
            std::vector<double> times;
            const double cpuStart = processCpuMs();
            for (int f = 0; f < frames; ++f) {
                FieldScene scene = busy;
                scene.hoverCell = f % kRegionCount + 1; // a new scene every frame
                const ViewTransform view =
                    cold ? fitted.panned(QPointF((f % 2) ? 0.25 : -0.25, 0)) : fitted;
                QElapsedTimer timer;
                timer.start();
                const QImage image = renderer.render(scene, view);
                times.push_back(double(timer.nsecsElapsed()) / 1e6);

                if (image.isNull())
                    return 1;
            }
            const Result r = summarize(times, processCpuMs() - cpuStart);
            out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                       .arg(QStringLiteral("%1x%2").arg(size.width()).arg(size.height()), -10)
                       .arg(cold ? QStringLiteral("cold") : QStringLiteral("warm"), -6)
                       .arg(r.median, 6, 'f', 2)
                       .arg(r.mean, 6, 'f', 2)
                       .arg(r.p90, 6, 'f', 2)
                       .arg(r.min, 6, 'f', 2)
                       .arg(r.cpu, 8, 'f', 2)
                << " ms" << Qt::endl;
        }
    }
    return 0;
}
