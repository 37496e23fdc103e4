// SPDX-License-Identifier: GPL-3.0-or-later
// A team's agent loop around the Coach (docs/embedding.md):
//   agent PLANBASE SITUATION MEMORY [ROUNDS]
// Each round the world model (here: a situation file, nudged) asks the
// Coach for a plan, plays it (here: every third one fails at step 1), and
// tells the Coach how it went; the memory is saved at the end.
#include "engine/io/situationio.h"
#include "engine/selection/teamcoach.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char *argv[])
{
    if (argc < 4) {
        std::fprintf(stderr, "usage: agent PLANBASE SITUATION MEMORY [ROUNDS]\n");
        return 2;
    }
    QStringList errors;
    const auto coach = sc::TeamCoach::open(QString::fromLocal8Bit(argv[1]),
                                           QString::fromLocal8Bit(argv[3]), &errors, 42);
    const sc::SituationReadResult read = sc::readSituationFile(QString::fromLocal8Bit(argv[2]));
    for (const sc::Diagnostic &d : read.diagnostics)
        errors << d.toString();
    if (!coach || !read.value) {
        for (const QString &e : errors)
            std::fprintf(stderr, "%s\n", qPrintable(e));
        return 1;
    }
    const int rounds = argc > 4 ? std::atoi(argv[4]) : 6;
    sc::Situation world = *read.value;
    for (int round = 1; round <= rounds; ++round) {
        for (sc::Robot &r : world.opponents) // the opponents drift a little
            r.position.x() += 10.0;
        const sc::Decision decision = coach->decide(world);
        if (!decision.hasPlan()) {
            std::printf("round %d: no plan\n", round);
            continue;
        }
        const sc::Outcome outcome =
            round % 3 == 0 ? sc::Outcome::failed(1, 1) : sc::Outcome::success();
        if (const QString problem = coach->report(decision, outcome); !problem.isEmpty())
            std::fprintf(stderr, "round %d: %s\n", round, qPrintable(problem));
        std::printf("round %d: %s (p=%.3f) %s\n", round, qPrintable(decision.planName),
                    decision.probability, outcome.isSuccess() ? "success" : "failed");
    }
    QString error;
    if (!coach->saveMemory(&error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    std::printf("memory saved: %s\n", argv[3]);
    return 0;
}
