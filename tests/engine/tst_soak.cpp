// SPDX-License-Identifier: GPL-3.0-or-later
// Soak: 10 million selection cycles and 1 million learn updates in one
// process, on the bundled planbase and situations with the opponents
// moving every cycle; the heap in use and the resident set must stay flat
// once the first cycles have filled the reused buffers and the memory's
// tables. SC_SOAK_CYCLES scales the run (the sanitizer leg runs fewer).
#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "engine/selection/coach.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <malloc.h>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SC_HAS_ASAN 1
#endif
#endif
#ifndef SC_HAS_ASAN
#define SC_HAS_ASAN 0
#endif

using namespace sc;

class TestSoak : public QObject
{
    Q_OBJECT
private slots:
    void flatMemoryOverMillionsOfCycles();
};

namespace {

struct Usage
{
    std::size_t heap = 0;     ///< bytes malloc has handed out and not got back
    std::size_t resident = 0; ///< bytes
};

Usage usage()
{
    Usage u;
    const struct mallinfo2 mi = mallinfo2();
    u.heap = mi.uordblks + mi.hblkhd;
    QFile statm(QStringLiteral("/proc/self/statm"));
    if (statm.open(QIODevice::ReadOnly)) {
        const QList<QByteArray> fields = statm.readAll().split(' ');
        if (fields.size() > 1)
            u.resident = std::size_t(fields[1].toULongLong()) * 4096;
    }
    return u;
}

Outcome randomOutcome(Rng &rng, const Plan &plan)
{
    const int steps = int(plan.steps.size());
    const int step = 1 + int(rng.next() % std::uint64_t(steps));
    switch (rng.next() % 4) {
    case 0:
        return Outcome::success();
    case 1:
        return Outcome::goalOpportunity(step);
    case 2:
        return Outcome::failed(step, 1);
    default:
        return Outcome::aborted(step);
    }
}

} // namespace

void TestSoak::flatMemoryOverMillionsOfCycles()
{
    const qint64 cycles = qEnvironmentVariableIsSet("SC_SOAK_CYCLES")
                              ? qEnvironmentVariable("SC_SOAK_CYCLES").toLongLong()
                              : 10'000'000;
    QVERIFY(cycles >= 1000);
    const QString dir = QStringLiteral(SC_SOURCE_DIR "/planbases/");
    const auto read = readPlanbaseFile(dir + QStringLiteral("ssl-offense.planbase.xml"));
    QVERIFY(read.value);
    std::vector<Situation> situations;
    for (const QFileInfo &fi : QDir(dir + QStringLiteral("situations"))
                                   .entryInfoList({QStringLiteral("*.situation.xml")})) {
        const auto s = readSituationFile(fi.filePath());
        QVERIFY(s.value);
        situations.push_back(*s.value);
    }
    Coach coach(*read.value);

    Rng rng(2026);
    std::vector<ApplicablePlan> applicable;
    std::vector<PlanAssessment> assessed;
    Situation moving;
    qint64 picked = 0, learnt = 0;
    Usage warm;
    const qint64 warmUp = cycles / 100;
    for (qint64 i = 0; i < cycles; ++i) {
        const Situation &base = situations[std::size_t(i) % situations.size()];
        moving = base; // copy assignment reuses the vectors' storage
        for (Robot &r : moving.opponents) {
            r.position += Vec2(rng.uniform() * 600 - 300, rng.uniform() * 600 - 300);
            r.givenRegion = 0;
        }
        coach.applicable(coach.prepare(moving), applicable);
        coach.assess(applicable, assessed);
        const int k = Coach::draw(assessed, rng);
        picked += k >= 0;
        if (k >= 0 && learnt * 10 <= i) { // one learn update per ten cycles
            const int plan = assessed[std::size_t(k)].applicable.plan;
            coach.learn(plan, randomOutcome(rng, read.value->plans[std::size_t(plan)]));
            ++learnt;
        }
        if (i + 1 == warmUp)
            warm = usage();
    }
    const Usage end = usage();
    qInfo("%lld cycles, %lld picks, %lld learn updates; heap %zu -> %zu bytes, resident %zu -> "
          "%zu KiB",
          cycles, picked, learnt, warm.heap, end.heap, warm.resident / 1024, end.resident / 1024);
    QVERIFY(picked > cycles / 2);
    QVERIFY(learnt * 10 >= cycles - 1000);
    // Flat: the tables hold one record per key the planbase can produce,
    // all of them met during the warm-up; nothing else accumulates.
    QVERIFY2(end.heap <= warm.heap + 64 * 1024, "the heap grew");
#if defined(__SANITIZE_ADDRESS__) || SC_HAS_ASAN
    // AddressSanitizer keeps freed blocks in quarantine and has a heap of
    // its own: its resident set says nothing; it checks leaks at exit instead.
    qInfo("AddressSanitizer: the resident set is not compared, leak detection runs at exit");
#else
    QVERIFY2(end.resident <= warm.resident + 1024 * 1024, "the resident set grew");
#endif
}

QTEST_GUILESS_MAIN(TestSoak)
#include "tst_soak.moc"
