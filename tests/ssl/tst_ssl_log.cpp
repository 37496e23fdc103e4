// SPDX-License-Identifier: GPL-3.0-or-later
// The SSL_LOG_FILE reader: records as written, gzip, the index, and every
// kind of broken file counted and reported, never a crash.
#include "ssl/logreader.h"
#include "ssl/logwriter.h"

#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::ssl;

namespace {

struct Read
{
    bool opened = false;
    QString error;
    std::vector<LogRecord> records;
    std::int64_t headers = 0;
    std::int64_t bad = 0;
    QStringList problems;
    bool indexed = false;
};

Read readAll(const QString &path)
{
    Read r;
    LogReader reader;
    r.opened = reader.open(path, &r.error);
    if (!r.opened)
        return r;
    LogRecord record;
    while (reader.next(record))
        r.records.push_back(record);
    r.headers = reader.records();
    r.bad = reader.bad();
    r.problems = reader.problems();
    r.indexed = reader.isIndexed();
    return r;
}

void writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(bytes) != bytes.size())
        qFatal("cannot write %s", qPrintable(path));
}

/// Header + one good record of 3 bytes (timestamp 5, type 4).
QByteArray goodStart()
{
    return LogWriter::header() + LogWriter::recordHeader(5, 4, 3) + "abc";
}

} // namespace

class TestSslLog : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(mDir.isValid()); }
    void headerBytes();
    void roundTrip_data();
    void roundTrip();
    void index();
    void fromMemory();
    void notALog_data();
    void notALog();
    void brokenRecords_data();
    void brokenRecords();
    void hugeRecordInsideTheFileIsSkipped();
    void truncatedGzip();
    void garbageNeverCrashes();

private:
    QString path(const QString &name) const { return mDir.filePath(name); }
    QString path(const char *name) const { return path(QString::fromLatin1(name)); }
    QTemporaryDir mDir;
};

void TestSslLog::headerBytes()
{
    QCOMPARE(LogWriter::header(), QByteArray("SSL_LOG_FILE\x00\x00\x00\x01", 16));
    QCOMPARE(LogWriter::recordHeader(0x0102030405060708, 4, 0x1234),
             QByteArray::fromHex("0102030405060708"
                                 "00000004"
                                 "00001234"));
}

void TestSslLog::roundTrip_data()
{
    QTest::addColumn<QString>("name");
    QTest::newRow("plain") << QStringLiteral("round.log");
    QTest::newRow("gzip") << QStringLiteral("round.log.gz");
}

void TestSslLog::roundTrip()
{
    QFETCH(QString, name);
    LogWriter w;
    QVERIFY(w.open(path(name)));
    w.write(1000, 4, "vision");
    w.write(2000, 3, "referee");
    w.write(3000, 99, "");
    QVERIFY(w.close());
    const Read r = readAll(path(name));
    QVERIFY2(r.opened, qPrintable(r.error));
    QCOMPARE(r.records.size(), std::size_t(3));
    QCOMPARE(r.records[0].timestampNs, 1000);
    QCOMPARE(r.records[0].type, 4);
    QCOMPARE(r.records[0].payload, QByteArray("vision"));
    QCOMPARE(r.records[0].offset, 16);
    QCOMPARE(r.records[1].offset, 16 + 16 + 6);
    QCOMPARE(r.records[1].payload, QByteArray("referee"));
    QCOMPARE(r.records[2].type, 99);
    QCOMPARE(r.records[2].payload, QByteArray());
    QCOMPARE(r.bad, 0);
    QVERIFY(!r.indexed);
    if (name.endsWith(u"gz")) { // really compressed
        QFile f(path(name));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.read(2), QByteArray("\x1f\x8b"));
    }
}

void TestSslLog::index()
{
    LogWriter w;
    QVERIFY(w.open(path("indexed.log")));
    w.write(1000, 4, "a");
    w.write(2000, 4, "bb");
    w.writeIndex();
    QVERIFY(w.close());
    QFile f(path("indexed.log"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    // ssl-log-indexer's layout: offsets 16 and 33, seek-back 16+31, "INDEXED".
    QCOMPARE(bytes.right(16 + 31), LogWriter::recordHeader(0, 6, 31) +
                                       QByteArray::fromHex("0000000000000010"
                                                           "0000000000000021"
                                                           "000000000000002f") +
                                       "INDEXED");
    const Read r = readAll(path("indexed.log"));
    QVERIFY(r.indexed);
    QCOMPARE(r.records.size(), std::size_t(3));
    QCOMPARE(r.records[2].type, 6);
    QCOMPARE(r.bad, 0);
    // A broken trailer is a bad record, not an index.
    QByteArray broken = bytes;
    broken[broken.size() - 1] = 'X';
    writeFile(path("badindex.log"), broken);
    const Read b = readAll(path("badindex.log"));
    QVERIFY(!b.indexed);
    QCOMPARE(b.records.size(), std::size_t(2));
    QCOMPARE(b.bad, 1);
}

void TestSslLog::fromMemory()
{
    LogReader reader;
    QString error;
    QVERIFY(reader.open(
        ByteSource::fromBytes(goodStart() + LogWriter::recordHeader(9, 3, 2) + "xy"), &error));
    LogRecord record;
    QVERIFY(reader.next(record));
    QCOMPARE(record.payload, QByteArray("abc"));
    QVERIFY(reader.next(record));
    QCOMPARE(record.timestampNs, 9);
    QCOMPARE(record.payload, QByteArray("xy"));
    QVERIFY(!reader.next(record));
    QCOMPARE(reader.bad(), 0);
    LogReader refused;
    QVERIFY(!refused.open(ByteSource::fromBytes("SSL_LOG"), &error));
    QVERIFY(error.contains(u"no SSL_LOG_FILE header"));
}

void TestSslLog::notALog_data()
{
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("error");
    QTest::newRow("empty") << QByteArray() << QStringLiteral("no SSL_LOG_FILE header");
    QTest::newRow("wrong magic") << QByteArray("SSL_LOG_FILX\0\0\0\1", 16)
                                 << QStringLiteral("no SSL_LOG_FILE header");
    QTest::newRow("text") << QByteArray("hello world, this is not a log")
                          << QStringLiteral("no SSL_LOG_FILE");
    QTest::newRow("version 2") << LogWriter::header(2)
                               << QStringLiteral("unsupported SSL log file version 2");
    QTest::newRow("version -1") << LogWriter::header(-1) << QStringLiteral("version -1");
    QTest::newRow("no version") << QByteArray("SSL_LOG_FILE\0", 13)
                                << QStringLiteral("before its version");
}

void TestSslLog::notALog()
{
    QFETCH(QByteArray, bytes);
    QFETCH(QString, error);
    writeFile(path("notalog.log"), bytes);
    const Read r = readAll(path("notalog.log"));
    QVERIFY(!r.opened);
    QVERIFY2(r.error.contains(error), qPrintable(r.error));
    const Read missing = readAll(path("missing.log"));
    QVERIFY(!missing.opened);
    QVERIFY(!missing.error.isEmpty());
}

void TestSslLog::brokenRecords_data()
{
    QTest::addColumn<QByteArray>("tail");
    QTest::addColumn<QString>("problem");
    QTest::newRow("truncated header")
        << QByteArray(10, 'x') << QStringLiteral("truncated record header");
    QTest::newRow("size beyond the file")
        << LogWriter::recordHeader(6, 4, 1000) + "short"
        << QStringLiteral("record size 1000 beyond the end of the file");
    QTest::newRow("2 GB size") << LogWriter::recordHeader(6, 4, 0x7fffffff) + "x"
                               << QStringLiteral("record size 2147483647");
    QTest::newRow("negative size") << LogWriter::recordHeader(6, 4, -16) + QByteArray(40, 'x')
                                   << QStringLiteral("negative record size -16");
}

void TestSslLog::brokenRecords()
{
    QFETCH(QByteArray, tail);
    QFETCH(QString, problem);
    for (const QString &name : {QStringLiteral("broken.log"), QStringLiteral("broken.log.gz")}) {
        LogWriter w;
        QVERIFY(w.open(path(name)));
        w.write(5, 4, "abc");
        w.writeRaw(tail);
        QVERIFY(w.close());
        const Read r = readAll(path(name));
        QVERIFY(r.opened);
        QCOMPARE(r.records.size(), std::size_t(1)); // the good record before it
        QCOMPARE(r.records[0].payload, QByteArray("abc"));
        QCOMPARE(r.headers, 2);
        QCOMPARE(r.bad, 1);
        QCOMPARE(r.problems.size(), 1);
        // gzip hides the file size: a size past the end shows as an early end.
        if (!name.endsWith(u"gz") || !problem.contains(u"beyond"))
            QVERIFY2(r.problems[0].contains(problem), qPrintable(r.problems[0]));
        QVERIFY2(r.problems[0].startsWith(u"offset 35:"), qPrintable(r.problems[0]));
    }
}

void TestSslLog::hugeRecordInsideTheFileIsSkipped()
{
    // A record larger than any datagram but within the file: skipped
    // without being loaded, and the next record is read.
    QByteArray bytes = goodStart() + LogWriter::recordHeader(6, 4, 70000) + QByteArray(70000, 'z');
    bytes += LogWriter::recordHeader(7, 3, 2) + "ok";
    writeFile(path("huge.log"), bytes);
    const Read r = readAll(path("huge.log"));
    QCOMPARE(r.records.size(), std::size_t(2));
    QCOMPARE(r.records[1].payload, QByteArray("ok"));
    QCOMPARE(r.bad, 1);
    QVERIFY(r.problems[0].contains(u"larger than any datagram"));
}

void TestSslLog::truncatedGzip()
{
    LogWriter w;
    QVERIFY(w.open(path("cut.log.gz")));
    QByteArray noise(4000, Qt::Uninitialized);
    for (int i = 0; i < 200; ++i) {
        for (char &c : noise)
            c = char(QRandomGenerator::global()->generate()); // incompressible
        w.write(i, 4, noise);
    }
    QVERIFY(w.close());
    QFile f(path("cut.log.gz"));
    QVERIFY(f.open(QIODevice::ReadWrite));
    QVERIFY(f.resize(f.size() / 2));
    f.close();
    const Read r = readAll(path("cut.log.gz"));
    QVERIFY(r.opened);
    QVERIFY(r.records.size() > 10 && r.records.size() < 200);
    QCOMPARE(r.bad, 1);
    QCOMPARE(r.headers, std::int64_t(r.records.size()) + 1);
}

void TestSslLog::garbageNeverCrashes()
{
    auto *rng = QRandomGenerator::global();
    for (int round = 0; round < 200; ++round) {
        QByteArray bytes = goodStart();
        QByteArray junk(int(rng->bounded(200)), Qt::Uninitialized);
        for (char &c : junk)
            c = char(rng->generate());
        bytes += junk;
        writeFile(path("junk.log"), bytes);
        const Read r = readAll(path("junk.log"));
        QVERIFY(r.opened);
        QVERIFY(!r.records.empty());
        QCOMPARE(r.headers, std::int64_t(r.records.size()) + r.bad);
        for (const LogRecord &rec : r.records)
            QVERIFY(rec.payload.size() <= logformat::kMaxPayload);
    }
}

QTEST_GUILESS_MAIN(TestSslLog)
#include "tst_ssl_log.moc"
