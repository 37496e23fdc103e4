// SPDX-License-Identifier: GPL-3.0-or-later
// The Coach panel's figures (docs/performance.md), run by hand:
//   bench_panel PLANBASE SITUATION OPPONENT [EPISODES]
// 1. A robot moves 1,000 times in small steps: the engine's part of each
//    refresh (possibly applicable, applicable, assessment, explanations)
//    and the whole refresh including the widgets, painted.
// 2. A learning-curve run of EPISODES (default 100,000) episodes per policy
//    in the worker thread: the longest the event loop went without turning.
#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "engine/model/opponentprofile.h"
#include "ui/editor/coach/coachpanel.h"
#include "ui/editor/coach/coachsession.h"
#include "ui/editor/coach/learningpanel.h"
#include "ui/editor/coach/learningrun.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSpinBox>
#include <QTimer>

#include <algorithm>
#include <cstdio>

using namespace sc;

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

double percentile(std::vector<double> v, double q)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

} // namespace

int main(int argc, char **argv)
{
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    const QStringList args = app.arguments();
    if (args.size() < 4) {
        std::fprintf(stderr, "usage: bench_panel PLANBASE SITUATION OPPONENT [EPISODES]\n");
        return 2;
    }
    auto planbase = readPlanbaseFile(args[1]);
    auto situation = readSituationFile(args[2]);
    auto opponent = readOpponentFile(args[3]);
    if (!planbase.value || !situation.value || !opponent.value) {
        std::fprintf(stderr, "cannot read the inputs\n");
        return 1;
    }
    const int episodes = args.size() > 4 ? args[4].toInt() : 100000;

    CoachSession session;
    session.setPlanbase(*planbase.value);
    session.setProfile(opponent.value);
    CoachPanel panel(&session, nullptr);
    panel.resize(520, 760);
    panel.show();
    app.processEvents();

    // 1. Refresh after one robot moves: the carrier walks 1,000 small steps.
    Situation s = *situation.value;
    const int carrier = s.ballCarrierIndex();
    if (carrier < 0) {
        std::fprintf(stderr, "the situation has no ball carrier\n");
        return 1;
    }
    std::vector<double> engineUs, wholeUs;
    for (int i = 0; i < 1000; ++i) {
        Robot &r = s.own[std::size_t(carrier)];
        r.givenRegion = 0;
        r.position.x() += (i % 200 < 100 ? 12.0 : -12.0);
        if (s.ball)
            s.ball->x() = r.position.x() + 100;
        QElapsedTimer t;
        t.start();
        session.setSituation(s);
        panel.repaint();
        wholeUs.push_back(double(t.nsecsElapsed()) / 1000.0);
        engineUs.push_back(double(session.report().engineNanoseconds) / 1000.0);
    }
    std::printf("refresh after a robot moves (%zu plans, 1000 moves):\n",
                session.planbase().plans.size());
    std::printf("  engine   median %.1f us, p99 %.1f us\n", median(engineUs),
                percentile(engineUs, 0.99));
    std::printf("  whole    median %.2f ms, p99 %.2f ms (widgets painted)\n",
                median(wholeUs) / 1000, percentile(wholeUs, 0.99) / 1000);

    // 2. Event-loop stalls while a learning-curve run works in its thread.
    session.setSituation(*situation.value);
    LearningPanel *learning = panel.learning();
    learning->episodesBox()->setValue(episodes);
    QElapsedTimer clock;
    clock.start();
    qint64 last = clock.nsecsElapsed();
    double worstMs = 0;
    QTimer tick;
    tick.setInterval(1);
    QObject::connect(&tick, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        worstMs = std::max(worstMs, double(now - last) / 1e6);
        last = now;
    });
    if (!learning->start()) {
        std::fprintf(stderr, "the learning run did not start\n");
        return 1;
    }
    tick.start();
    QElapsedTimer runTime;
    runTime.start();
    QObject::connect(learning, &LearningPanel::runFinished, &app, &QApplication::quit);
    app.exec();
    std::printf("learning curves (%d episodes x 4 policies in the worker thread): %.2f s,\n"
                "  longest event-loop stall %.2f ms\n",
                episodes, double(runTime.nsecsElapsed()) / 1e9, worstMs);
    return 0;
}
