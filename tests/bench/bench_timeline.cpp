// SPDX-License-Identifier: GPL-3.0-or-later
// bench_timeline: what Live mode's scrubber costs on a long log: indexing
// (ssl::LogTimeline::open), a random seek, a step back and a step forward,
// plain and gzip, and the peak memory against the file's size. The log is
// sc-loggen's scripted game, 4 cameras at 60 Hz. For docs/performance.md;
// run by hand, never by ctest:
//   bench_timeline [--minutes N]
#include "syntheticgame.h"

#include "ssl/logtimeline.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTextStream>

#include <algorithm>
#include <random>
#include <vector>

using namespace sc;

namespace {

double median(std::vector<double> v)
{
    if (v.empty())
        return 0;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

/// The process's peak resident memory (VmHWM), in MiB.
double peakMiB()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray &line : status.readAll().split('\n'))
        if (line.startsWith("VmHWM:"))
            return line.mid(6).trimmed().split(' ').value(0).toDouble() / 1024.0;
    return -1;
}

void measure(const QString &log, QTextStream &out)
{
    QElapsedTimer clock;
    clock.start();
    ssl::LogTimeline timeline(ssl::TeamColor::Blue);
    QString error;
    if (!timeline.open(log, &error))
        qFatal("%s", qPrintable(error));
    const double indexMs = double(clock.nsecsElapsed()) * 1e-6;
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> anyFrame(0, timeline.frameCount() - 1);
    std::vector<double> seeks, backs, forwards;
    for (int i = 0; i < 20; ++i) {
        const int frame = anyFrame(rng);
        clock.restart();
        timeline.frame(frame);
        seeks.push_back(double(clock.nsecsElapsed()) * 1e-6);
        clock.restart();
        timeline.frame(frame + 1);
        forwards.push_back(double(clock.nsecsElapsed()) * 1e-6);
        clock.restart();
        timeline.frame(std::max(0, frame - 1));
        backs.push_back(double(clock.nsecsElapsed()) * 1e-6);
    }
    out << QFileInfo(log).fileName() << ": " << QFileInfo(log).size() / 1048576.0 << " MiB, "
        << timeline.frameCount() << " frames, " << timeline.keyframeCount() << " keyframes; index "
        << indexMs << " ms; median seek " << median(seeks) << " ms, step forward "
        << median(forwards) << " ms, step back " << median(backs) << " ms; peak RSS so far "
        << peakMiB() << " MiB\n";
    out.flush();
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    const qsizetype at = args.indexOf(QStringLiteral("--minutes"));
    const double minutes = at > 0 ? args.value(at + 1).toDouble() : 10;
    QTemporaryDir dir;
    loggen::GameOptions options;
    options.seconds = minutes * 60;
    options.cameras = 4;
    QTextStream out(stdout);
    out << "before any log: peak RSS " << peakMiB() << " MiB\n";
    for (const QString &name : {QStringLiteral("game.log"), QStringLiteral("game.log.gz")}) {
        QString error;
        if (!loggen::writeSyntheticGame(dir.filePath(name), options, &error))
            qFatal("%s", qPrintable(error));
        measure(dir.filePath(name), out);
    }
    return 0;
}
