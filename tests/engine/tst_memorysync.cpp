// SPDX-License-Identifier: GPL-3.0-or-later
// Several writers of one memory file: the merge (counts add, nobody's
// learning is lost), the save thread that coalesces, and the one mapping
// from team names to memory file names.
#include "engine/io/memoryfilename.h"
#include "engine/io/memoryio.h"
#include "engine/io/memorysync.h"
#include "engine/io/memorywriter.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <mutex>
#include <thread>

using namespace sc;

namespace {

CoachMemory memoryIn(const QString &path)
{
    return readMemoryFile(path).value.value_or(CoachMemory{});
}

/// One outcome into @p memory: a success of @p key in the standard table.
void learnOne(CoachMemory &memory, const QString &key, bool success = true)
{
    Record &r = memory.recordRef(QStringLiteral("standard"), key);
    Record::countOne(success ? r.success : r.failure);
}

double successes(const CoachMemory &memory, const QString &key)
{
    return memory.record(QStringLiteral("standard"), key).success;
}

} // namespace

class TestMemorySync : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(mDir.isValid()); }
    void mergeAddsCounts();
    void mergeKeepsUnchangedAndExact();
    void mergeOfDroppedAndLoweredRecords();
    void twoWritersInterleavedKeepAll();
    void learnDuringAWritersLifeIsKept();
    void writerThreadsKeepAll();
    void writerCoalescesAndRefreshes();
    void writerReportsFailureAndRetries();
    void fileNameKeepsPlainNames();
    void fileNameBoundedAndUnique();
    void fileNameNonAscii();

private:
    QTemporaryDir mDir;
};

void TestMemorySync::mergeAddsCounts()
{
    CoachMemory base;
    learnOne(base, QStringLiteral("A"));
    CoachMemory file = base, mine = base;
    learnOne(file, QStringLiteral("A"));
    learnOne(file, QStringLiteral("B"));
    learnOne(mine, QStringLiteral("A"));
    learnOne(mine, QStringLiteral("A"), false);
    learnOne(mine, QStringLiteral("C"));
    const CoachMemory merged = mergedMemory(file, base, mine);
    QCOMPARE(merged.record(QStringLiteral("standard"), QStringLiteral("A")), (Record{3, 1}));
    QCOMPARE(merged.record(QStringLiteral("standard"), QStringLiteral("B")), (Record{1, 0}));
    QCOMPARE(merged.record(QStringLiteral("standard"), QStringLiteral("C")), (Record{1, 0}));
}

void TestMemorySync::mergeKeepsUnchangedAndExact()
{
    CoachMemory base;
    base.recordRef(QStringLiteral("pass"), QStringLiteral("pass")) = Record{0.1, 0.7};
    CoachMemory mine = base;
    mine.recordRef(QStringLiteral("pass"), QStringLiteral("pass")) = Record{0.3, 0.2};
    // Nobody else wrote: the writer's counts exactly, not base + (mine - base).
    QCOMPARE(mergedMemory(base, base, mine), mine);
    // The writer changed nothing: the file as it is, whatever others did.
    CoachMemory file = base;
    learnOne(file, QStringLiteral("X"));
    QCOMPARE(mergedMemory(file, base, base), file);
}

void TestMemorySync::mergeOfDroppedAndLoweredRecords()
{
    CoachMemory base;
    base.recordRef(QStringLiteral("standard"), QStringLiteral("A")) = Record{4, 2};
    base.recordRef(QStringLiteral("standard"), QStringLiteral("B")) = Record{2, 2};
    CoachMemory file = base;
    file.recordRef(QStringLiteral("standard"), QStringLiteral("A")) = Record{5, 2};
    // Forgetting halved A; a reset dropped B.
    CoachMemory mine;
    mine.recordRef(QStringLiteral("standard"), QStringLiteral("A")) = Record{2, 1};
    const CoachMemory merged = mergedMemory(file, base, mine);
    QCOMPARE(merged.record(QStringLiteral("standard"), QStringLiteral("A")), (Record{3, 1}));
    QVERIFY(!merged.tables().value(QStringLiteral("standard")).contains(QStringLiteral("B")));
    // What another writer added to a dropped record stays.
    file.recordRef(QStringLiteral("standard"), QStringLiteral("B")) = Record{3, 2};
    QCOMPARE(mergedMemory(file, base, mine).record(QStringLiteral("standard"), QStringLiteral("B")),
             (Record{1, 0}));
    // Never below zero.
    file.recordRef(QStringLiteral("standard"), QStringLiteral("B")) = Record{0, 0};
    base.recordRef(QStringLiteral("standard"), QStringLiteral("C")) = Record{5, 5};
    file.recordRef(QStringLiteral("standard"), QStringLiteral("C")) = Record{1, 1};
    mine.recordRef(QStringLiteral("standard"), QStringLiteral("C")) = Record{0, 0};
    QCOMPARE(mergedMemory(file, base, mine).record(QStringLiteral("standard"), QStringLiteral("C")),
             (Record{0, 0}));
}

void TestMemorySync::twoWritersInterleavedKeepAll()
{
    const QString path = mDir.filePath(QStringLiteral("two.memory.xml"));
    MemorySync a(path), b(path);
    CoachMemory ma = *a.load().value, mb = *b.load().value;
    for (int i = 0; i < 30; ++i) {
        learnOne(ma, QStringLiteral("A"));
        learnOne(mb, QStringLiteral("A"));
        learnOne(mb, QStringLiteral("B"));
        QString error;
        QVERIFY2((i % 2 ? b : a).save(i % 2 ? mb : ma, &error), qPrintable(error));
    }
    QString error;
    QVERIFY2(a.save(ma, &error) && b.save(mb, &error), qPrintable(error));
    const CoachMemory file = memoryIn(path);
    QCOMPARE(successes(file, QStringLiteral("A")), 60.0);
    QCOMPARE(successes(file, QStringLiteral("B")), 30.0);
    QCOMPARE(mb, file); // the last writer holds the merged memory
}

void TestMemorySync::learnDuringAWritersLifeIsKept()
{
    const QString path = mDir.filePath(QStringLiteral("learn.memory.xml"));
    MemorySync live(path);
    CoachMemory mine = *live.load().value;
    learnOne(mine, QStringLiteral("A"));
    QString error;
    QVERIFY(live.save(mine, &error));
    // `coach learn` meanwhile: a read-modify-write under the lock.
    for (int i = 0; i < 5; ++i)
        QVERIFY(updateMemoryFile(
            path, [](CoachMemory &m) { learnOne(m, QStringLiteral("L")); }, &error));
    learnOne(mine, QStringLiteral("A"));
    QVERIFY(live.save(mine, &error));
    QCOMPARE(successes(memoryIn(path), QStringLiteral("L")), 5.0);
    QCOMPARE(successes(memoryIn(path), QStringLiteral("A")), 2.0);
    QCOMPARE(successes(mine, QStringLiteral("L")), 5.0); // and the writer now knows it
}

void TestMemorySync::writerThreadsKeepAll()
{
    // Two writers on threads of their own, each saving after every outcome.
    const QString path = mDir.filePath(QStringLiteral("threads.memory.xml"));
    const auto writer = [&path](const QString &key) {
        MemorySync sync(path);
        CoachMemory mine = sync.load().value.value_or(CoachMemory{});
        for (int i = 0; i < 40; ++i) {
            learnOne(mine, key);
            learnOne(mine, QStringLiteral("shared"));
            QString error;
            if (!sync.save(mine, &error))
                qWarning("%s", qPrintable(error));
        }
    };
    std::thread t1(writer, QStringLiteral("one"));
    std::thread t2(writer, QStringLiteral("two"));
    t1.join();
    t2.join();
    const CoachMemory file = memoryIn(path);
    QCOMPARE(successes(file, QStringLiteral("one")), 40.0);
    QCOMPARE(successes(file, QStringLiteral("two")), 40.0);
    QCOMPARE(successes(file, QStringLiteral("shared")), 80.0);
}

void TestMemorySync::writerCoalescesAndRefreshes()
{
    const QString path = mDir.filePath(QStringLiteral("writer.memory.xml"));
    std::atomic<int> saves = 0;
    std::mutex resultMutex;
    MemorySaveResult last;
    MemoryWriter writer([&](const MemorySaveResult &r) {
        ++saves;
        const std::lock_guard guard(resultMutex);
        last = r;
    });
    MemorySync sync(path);
    CoachMemory mine = *sync.load().value;
    // Hold the lock so that the saves wait and pile up.
    QString error;
    std::atomic<bool> release = false;
    std::thread holder([&] {
        updateMemoryFile(
            path,
            [&](CoachMemory &m) {
                learnOne(m, QStringLiteral("other"));
                while (!release)
                    std::this_thread::sleep_for(std::chrono::milliseconds(5));
            },
            &error);
    });
    while (!QFile::exists(memoryLockPath(path)))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    for (quint64 i = 1; i <= 100; ++i) {
        learnOne(mine, QStringLiteral("A"));
        writer.save({path, sync.send(mine), mine, i});
    }
    release = true;
    holder.join();
    QVERIFY(writer.finish());
    QVERIFY2(saves < 100, qPrintable(QString::number(saves))); // coalesced
    QCOMPARE(writer.written(), QStringList{path});
    QCOMPARE(last.serial, quint64(100));
    QVERIFY(last.saved);
    learnOne(mine, QStringLiteral("A")); // learnt while the save was under way
    sync.adopt(last.merged, mine);
    QCOMPARE(successes(mine, QStringLiteral("A")), 101.0);
    QCOMPARE(successes(mine, QStringLiteral("other")), 1.0);
    const CoachMemory file = memoryIn(path);
    QCOMPARE(successes(file, QStringLiteral("A")), 100.0);
    QCOMPARE(successes(file, QStringLiteral("other")), 1.0);
}

void TestMemorySync::writerReportsFailureAndRetries()
{
    // A directory that does not exist: the save fails, is reported once,
    // kept, and given one last try by finish().
    const QString dir = mDir.filePath(QStringLiteral("later"));
    const QString path = dir + QStringLiteral("/m.memory.xml");
    QStringList errors;
    std::mutex m;
    MemoryWriter writer([&](const MemorySaveResult &r) {
        const std::lock_guard guard(m);
        if (!r.saved)
            errors << r.error;
    });
    MemorySync sync(path);
    CoachMemory mine;
    learnOne(mine, QStringLiteral("A"));
    writer.save({path, sync.send(mine), mine, 1});
    while (writer.failures() < 1)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    QVERIFY(QDir().mkpath(dir));
    learnOne(mine, QStringLiteral("A"));
    writer.save({path, sync.send(mine), mine, 2});
    QVERIFY(writer.finish());
    QCOMPARE(errors.size(), 1);
    QVERIFY2(errors.first().startsWith(path), qPrintable(errors.first()));
    QCOMPARE(successes(memoryIn(path), QStringLiteral("A")), 2.0);
    // Unsaveable to the end: finish() says so.
    QVERIFY(QDir(dir).removeRecursively());
    learnOne(mine, QStringLiteral("A"));
    writer.save({path, sync.send(mine), mine, 3});
    QVERIFY(!writer.finish());
}

void TestMemorySync::fileNameKeepsPlainNames()
{
    QCOMPARE(memoryFileNameForTeam(QStringLiteral("ER-Force")),
             QStringLiteral("ER-Force.memory.xml"));
    QCOMPARE(memoryFileNameForTeam(QStringLiteral("TIGERs_Mannheim")),
             QStringLiteral("TIGERs_Mannheim.memory.xml"));
    // Changed names carry a hash, fixed by SHA-256 across versions.
    QCOMPARE(memoryFileNameForTeam(QStringLiteral("TIGERs Mannheim")),
             QStringLiteral("TIGERs_Mannheim~%1.memory.xml")
                 .arg(QString::fromLatin1(
                     QCryptographicHash::hash("TIGERs Mannheim", QCryptographicHash::Sha256)
                         .toHex()
                         .left(12))));
    QVERIFY(memoryFileNameForTeam(QString()).startsWith(QStringLiteral("unnamed~")));
    for (const QString &name : {QStringLiteral("../x"), QStringLiteral("."), QStringLiteral("a/b"),
                                QStringLiteral("a\nb"), QStringLiteral("a\u200Bb")}) {
        const QString file = memoryFileNameForTeam(name);
        QVERIFY2(!file.contains(u'/') && !file.startsWith(u'.') && !file.contains(u'\n') &&
                     !file.contains(QChar(0x200B)) && file.contains(u'~'),
                 qPrintable(file));
    }
}

void TestMemorySync::fileNameBoundedAndUnique()
{
    QSet<QString> files;
    const QStringList names = {QStringLiteral("TIGERs Mannheim"),
                               QStringLiteral("TIGERs_Mannheim"),
                               QStringLiteral("TIGERs-Mannheim"),
                               QStringLiteral("TIGERs.Mannheim"),
                               QStringLiteral("TIGERs~Mannheim"),
                               QString(),
                               QStringLiteral("unnamed"),
                               QStringLiteral(" "),
                               QString(200, u'x'),
                               QString(200, u'x') + u'y',
                               QString(kMaxStemBytes, u'z'),
                               QString(kMaxStemBytes + 1, u'z')};
    for (const QString &name : names) {
        const QString file = memoryFileNameForTeam(name);
        QVERIFY2(file.toUtf8().size() <= kMaxStemBytes + 11, qPrintable(file));
        QVERIFY2(file.endsWith(QStringLiteral(".memory.xml")), qPrintable(file));
        files.insert(file);
    }
    QCOMPARE(files.size(), names.size());
    QCOMPARE(memoryFileNameForTeam(QString(kMaxStemBytes, u'z')),
             QString(kMaxStemBytes, u'z') + QStringLiteral(".memory.xml"));
}

void TestMemorySync::fileNameNonAscii()
{
    QCOMPARE(memoryFileNameForTeam(QStringLiteral("Ünïcødé")),
             QStringLiteral("Ünïcødé.memory.xml"));
    // 90 kanji: 270 bytes of UTF-8, cut on a character, written for real.
    const QString japanese = QString(90, QChar(0x65E5));
    const QString file = memoryFileNameForTeam(japanese);
    QVERIFY2(file.toUtf8().size() <= kMaxStemBytes + 11, qPrintable(file));
    QVERIFY(file.startsWith(QString(29, QChar(0x65E5)) + u'~'));
    QVERIFY(file != memoryFileNameForTeam(japanese + QChar(0x672C)));
    // A character outside the BMP is never split.
    const QString emoji = QString::fromUcs4(U"\U0001F600").repeated(40);
    QVERIFY(!memoryFileNameForTeam(emoji).contains(QChar(0xFFFD)));
    QVERIFY(memoryFileNameForTeam(emoji).startsWith(QString::fromUcs4(U"\U0001F600")));
    QString error;
    const QString path = mDir.filePath(file);
    QVERIFY2(updateMemoryFile(
                 path, [](CoachMemory &m) { learnOne(m, QStringLiteral("A")); }, &error),
             qPrintable(error));
    QCOMPARE(successes(memoryIn(path), QStringLiteral("A")), 1.0);
}

QTEST_GUILESS_MAIN(TestMemorySync)
#include "tst_memorysync.moc"
