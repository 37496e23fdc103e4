// SPDX-License-Identifier: GPL-3.0-or-later
// The engine's const parts from several threads at once, as the headers
// promise (Coach, ConsistencyChecker, explanations, the Coach map,
// PlanTimeline, the readers and writers): every thread must get exactly
// what one thread alone gets. Built with -fsanitize=thread in the TSan leg
// (scripts/test-tsan.sh), where a data race fails the run.
//
// A plain program, not a QtTest: QTest::qExec starts a watchdog thread
// that synchronises with the main thread inside libQt6Core and libQt6Test,
// which are not instrumented, so TSan reports a race there now and then
// (reliably on one core). Nothing here needs QtTest's machinery.
#include "engine/applicability/explanation.h"
#include "engine/execution/plantimeline.h"
#include "engine/io/memoryio.h"
#include "engine/io/planbasereader.h"
#include "engine/io/planbasewriter.h"
#include "engine/io/situationio.h"
#include "engine/selection/coach.h"
#include "engine/selection/coachmap.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>

#include <cstdio>

#include <thread>

using namespace sc;

namespace {

constexpr int kThreads = 4;
constexpr int kRounds = 300;

int gFailures = 0;

/// QVERIFY's and QCOMPARE's job, for a program without QtTest: report and
/// count, and let the caller decide whether it can go on.
bool check(bool ok, const char *what, int line, const QString &detail = {})
{
    if (!ok) {
        ++gFailures;
        std::fprintf(stderr, "FAIL: tst_threads.cpp:%d: %s%s%s\n", line, what,
                     detail.isEmpty() ? "" : "\n  ", qPrintable(detail));
    }
    return ok;
}
#define CHECK(cond) check(bool(cond), #cond, __LINE__)
#define CHECK_EQUAL(a, b)                                                                          \
    check((a) == (b), #a " == " #b, __LINE__,                                                      \
          QStringLiteral("got: %1\n  expected: %2").arg(a).arg(b))

struct Fixture
{
    std::optional<Planbase> planbase;
    std::vector<Situation> situations;
    std::vector<QByteArray> files;
};

/// Everything a selection cycle and its explanations produce, as text, so
/// that two runs compare with one QCOMPARE and a failure shows the difference.
QString cycleReport(const Coach &coach, const Situation &situation)
{
    const World w = coach.prepare(situation);
    const auto applicable = coach.applicable(w);
    QString out;
    for (const PlanAssessment &pa : coach.assess(applicable)) {
        out += QStringLiteral("%1/%2 %3;")
                   .arg(pa.applicable.plan)
                   .arg(pa.applicable.variant)
                   .arg(pa.probability, 0, 'g', 17);
        for (const auto &[role, id] : coach.bindingOf(pa.applicable, w).asKeyValueRange())
            out += role + QLatin1Char('=') + QString::number(id) + QLatin1Char(' ');
    }
    for (const PlanExplanation &e : explainNotApplicable(coach, w, applicable))
        for (const VariantExplanation &v : e.variants)
            out += QStringLiteral("|%1.%2:%3").arg(e.plan).arg(v.variant).arg(v.text);
    QString error;
    if (const auto map = computeCoachMap(coach, situation, &error))
        for (const CoachMapCell &cell : map->cells)
            out += QStringLiteral(" %1:%2").arg(cell.top).arg(cell.probability, 0, 'g', 17);
    for (int p = 0; p < int(coach.planbase().plans.size()); p += 5) {
        const PlanTimeline timeline(coach.planbase().plans[std::size_t(p)],
                                    coach.planbase().effectiveField());
        for (const auto &role : timeline.at(timeline.stepCount() / 2.0).roles)
            if (role.position)
                out += QStringLiteral("@%1,%2").arg(role.position->x()).arg(role.position->y());
    }
    return out;
}

/// Situation @p i moved a little, differently in every round.
Situation jittered(const std::vector<Situation> &situations, int round)
{
    Situation s = situations[std::size_t(round) % situations.size()];
    Rng rng{std::uint64_t(round)};
    for (Robot &r : s.opponents) {
        r.position += Vec2(rng.uniform() * 400 - 200, rng.uniform() * 400 - 200);
        r.givenRegion = 0;
    }
    return s;
}

bool load(Fixture &fx)
{
    const QString dir = QStringLiteral(SC_SOURCE_DIR "/planbases/");
    const auto read = readPlanbaseFile(dir + QStringLiteral("ssl-offense.planbase.xml"));
    if (!CHECK(read.value))
        return false;
    fx.planbase = read.value;
    for (const QFileInfo &fi : QDir(dir + QStringLiteral("situations"))
                                   .entryInfoList({QStringLiteral("*.situation.xml")})) {
        const auto s = readSituationFile(fi.filePath());
        QFile f(fi.filePath());
        if (!CHECK(s.value) || !CHECK(f.open(QIODevice::ReadOnly)))
            return false;
        fx.situations.push_back(*s.value);
        fx.files.push_back(f.readAll());
    }
    return CHECK(fx.situations.size() >= 8);
}

void oneCoachManyThreads(const Fixture &fx)
{
    Coach coach(*fx.planbase);
    // A memory with some history, so that the experts read real records.
    for (int i = 0; i < 200; ++i)
        coach.learn(i % int(fx.planbase->plans.size()),
                    i % 3 ? Outcome::success() : Outcome::failed(1, 1));
    const Coach &shared = coach; // from here on nobody writes to it

    std::vector<std::vector<QString>> got(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&, t] {
            for (int round = t; round < kRounds; round += kThreads)
                got[std::size_t(t)].push_back(cycleReport(shared, jittered(fx.situations, round)));
        });
    for (std::thread &th : threads)
        th.join();

    int checked = 0;
    for (int t = 0; t < kThreads; ++t)
        for (std::size_t i = 0; i < got[std::size_t(t)].size(); ++i) {
            const int round = t + int(i) * kThreads;
            if (!CHECK_EQUAL(got[std::size_t(t)][i],
                             cycleReport(shared, jittered(fx.situations, round))))
                return;
            ++checked;
        }
    CHECK_EQUAL(checked, kRounds);
}

void readersAndWritersAreReentrant(const Fixture &fx)
{
    const QByteArray planbaseText = writePlanbase(*fx.planbase);
    Coach coach(*fx.planbase);
    for (int i = 0; i < 50; ++i)
        coach.learn(i % int(fx.planbase->plans.size()), Outcome::success());
    const QByteArray memoryText = writeMemory(coach.memory());

    std::atomic<int> failures{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&] {
            for (int round = 0; round < 20; ++round) {
                const auto pb = readPlanbase(planbaseText, QStringLiteral("p.planbase.xml"));
                if (!pb.value || writePlanbase(*pb.value) != planbaseText)
                    ++failures;
                const auto m = readMemory(memoryText, QStringLiteral("m.memory.xml"));
                if (!m.value || writeMemory(*m.value) != memoryText)
                    ++failures;
                for (const QByteArray &file : fx.files) {
                    const auto s = readSituation(file, QStringLiteral("s.situation.xml"));
                    if (!s.value || readSituation(writeSituation(*s.value), {}).value != s.value)
                        ++failures;
                }
            }
        });
    for (std::thread &th : threads)
        th.join();
    CHECK_EQUAL(failures.load(), 0);
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    Fixture fx;
    if (load(fx)) {
        oneCoachManyThreads(fx);
        readersAndWritersAreReentrant(fx);
    }
    std::printf("tst_threads: %s (%d failure%s)\n", gFailures ? "FAILED" : "passed", gFailures,
                gFailures == 1 ? "" : "s");
    return gFailures ? 1 : 0;
}
