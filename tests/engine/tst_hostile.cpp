// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile and broken input: each must end in a clear diagnostic, quickly,
// without a crash and without a document.
#include "engine/applicability/world.h"
#include "engine/io/planbasereader.h"
#include "engine/io/planbasewriter.h"
#include "engine/io/situationio.h"
#include "engine/io/xmlsource.h"

#include <QElapsedTimer>
#include <QFile>
#include <QStringEncoder>
#include <QTemporaryDir>
#include <QTest>

using namespace sc;

namespace {

const QByteArray kValid = R"(<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Flügel">
  <description>Flanke über den Flügel</description>
  <plan name="wing">
    <variant>
      <ballcarrier role="A" regions="23 24"/>
      <player role="B" regions="36"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
  </plan>
</planbase>
)";

QString diagnosticsText(const Diagnostics &diagnostics)
{
    QStringList lines;
    for (const Diagnostic &d : diagnostics)
        lines << d.toString();
    return lines.join(u'\n');
}

/// Reads @p data and expects exactly @p expected ("LINE:COLUMN: TEXT" lines).
void expectDiagnostics(const QByteArray &data, const QStringList &expected)
{
    QElapsedTimer timer;
    timer.start();
    const PlanbaseReadResult read = readPlanbase(data, QStringLiteral("hostile.xml"));
    QVERIFY2(timer.elapsed() < 3000, "a hostile file must be refused within seconds");
    QVERIFY(!read.value);
    QStringList actual;
    for (const Diagnostic &d : read.diagnostics)
        actual << QStringLiteral("%1:%2: %3")
                      .arg(QString::number(d.line), QString::number(d.column), d.message);
    QCOMPARE(actual, expected);
}

} // namespace

class TestHostile : public QObject
{
    Q_OBJECT
private slots:
    void billionLaughs();
    void externalEntity();
    void deepNesting();
    void tooLargeFile();
    void tooLargeData();
    void binaryGarbage_data();
    void binaryGarbage();
    void utf16WithByteOrderMark_data();
    void utf16WithByteOrderMark();
    void latin1Declared();
    void invalidUtf8();
    void overlongUtf8();
    void emptyFile();
    void hugeAttribute();
    void hugeText();
    void charactersAcrossPieces();
    void thousandsOfErrors();
    void absurdNumbers_data();
    void absurdNumbers();
    void regionsOfAbsurdPositions();
};

void TestHostile::billionLaughs()
{
    QByteArray bomb = "<?xml version=\"1.0\"?>\n<!DOCTYPE planbase [\n  <!ENTITY lol \"lol\">\n";
    for (int i = 1; i < 10; ++i) {
        bomb += "  <!ENTITY lol" + QByteArray::number(i) + " \"";
        for (int k = 0; k < 10; ++k)
            bomb += "&lol" + (i > 1 ? QByteArray::number(i - 1) : QByteArray()) + ";";
        bomb += "\">\n";
    }
    bomb += "]>\n<planbase name=\"&lol9;\"/>\n";
    expectDiagnostics(bomb, {QStringLiteral("2:1: document type declarations are not allowed")});
}

void TestHostile::externalEntity()
{
    const QByteArray xxe =
        "<!-- hi -->\n  <!DOCTYPE planbase SYSTEM \"file:///etc/passwd\">\n<planbase/>";
    expectDiagnostics(xxe, {QStringLiteral("2:3: document type declarations are not allowed")});
}

void TestHostile::deepNesting()
{
    constexpr int kLevels = 100000;
    QByteArray deep = "<planbase>\n";
    deep.reserve(kLevels * 7 + 32);
    for (int i = 0; i < kLevels; ++i)
        deep += "<plan>";
    for (int i = 0; i < kLevels; ++i)
        deep += "</plan>";
    deep += "\n</planbase>\n";
    // <plan> is known at level 2, not at 3; the rest is skipped up to the limit.
    expectDiagnostics(deep, {QStringLiteral("2:1: missing attribute 'name' on <plan>"),
                             QStringLiteral("2:7: unknown element <plan> in <plan> (allowed: "
                                            "description, variant, step)"),
                             QStringLiteral("2:187: elements nest more than 32 levels deep")});
}

void TestHostile::tooLargeFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("huge.planbase.xml"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(kValid);
    QVERIFY(file.resize(XmlSource::kMaxSize + 1)); // sparse: no disk, no memory
    file.close();
    const PlanbaseReadResult read = readPlanbaseFile(path);
    QVERIFY(!read.value);
    QCOMPARE(read.diagnostics.size(), size_t(1));
    QCOMPARE(read.diagnostics[0].toString(),
             path + QStringLiteral(":1:1: error: the file is 32.0 MiB (33554433 bytes), more "
                                   "than the limit of 32 MiB"));
}

void TestHostile::tooLargeData()
{
    QByteArray data = kValid;
    data.append(XmlSource::kMaxSize + 1024 * 1024 - data.size(), ' ');
    expectDiagnostics(data, {QStringLiteral("1:1: the file is 33.0 MiB (34603008 bytes), more "
                                            "than the limit of 32 MiB")});
}

void TestHostile::binaryGarbage_data()
{
    QTest::addColumn<QByteArray>("data");
    QTest::addColumn<QString>("expected");
    QByteArray png("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
    QTest::newRow("png") << png
                         << QStringLiteral("1:1: invalid UTF-8 (byte 0x89); the file must be "
                                           "UTF-8 or UTF-16 encoded");
    QByteArray bytes;
    for (int i = 0; i < 4096; ++i)
        bytes += char((i * 7919 + 13) % 256);
    QTest::newRow("pseudo-random bytes")
        << bytes
        << QStringLiteral(
               "1:2: invalid UTF-8 (byte 0xFC); the file must be UTF-8 or UTF-16 encoded");
    QTest::newRow("NUL after markup")
        << QByteArray("<planbase>\n  x\0y</planbase>", 26)
        << QStringLiteral("2:4: NUL character: this is binary data, not an XML document");
    QTest::newRow("text, not XML")
        << QByteArray("just some words\n")
        << QStringLiteral("1:1: not well-formed XML: start tag expected");
}

void TestHostile::binaryGarbage()
{
    QFETCH(QByteArray, data);
    QFETCH(QString, expected);
    expectDiagnostics(data, {expected});
}

void TestHostile::utf16WithByteOrderMark_data()
{
    QTest::addColumn<int>("encoding");
    QTest::newRow("UTF-16LE") << int(QStringConverter::Utf16LE);
    QTest::newRow("UTF-16BE") << int(QStringConverter::Utf16BE);
}

void TestHostile::utf16WithByteOrderMark()
{
    // Decided: UTF-16 with a byte order mark is read like UTF-8, positions too.
    QFETCH(int, encoding);
    QStringEncoder encoder(QStringConverter::Encoding(encoding), QStringConverter::Flag::WriteBom);
    QString text = QString::fromUtf8(kValid);
    text.replace(QStringLiteral("encoding=\"UTF-8\""), QStringLiteral("encoding=\"UTF-16\""));
    const QByteArray utf16 = encoder.encode(text);
    const PlanbaseReadResult read = readPlanbase(utf16, QStringLiteral("utf16.xml"));
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    const PlanbaseReadResult utf8 = readPlanbase(kValid, QStringLiteral("utf8.xml"));
    QVERIFY(utf8.value && *read.value == *utf8.value);
    QCOMPARE(read.value->description, QStringLiteral("Flanke über den Flügel"));

    text.replace(QStringLiteral("to=\"B\""), QStringLiteral("to=\"Ü\""));
    const PlanbaseReadResult bad = readPlanbase(encoder.encode(text), QStringLiteral("utf16.xml"));
    QVERIFY(!bad.value);
    QCOMPARE(diagnosticsText(bad.diagnostics),
             QStringLiteral("utf16.xml:11:9: error: plan 'wing', step 1: pass to role 'Ü', which "
                            "no variant or earlier step binds"));
}

void TestHostile::latin1Declared()
{
    // Decided: only UTF-8 and UTF-16. A Latin-1 file is refused by name,
    // not misread as UTF-8.
    QByteArray latin1 = QString::fromUtf8(kValid).toLatin1();
    latin1.replace("encoding=\"UTF-8\"", "encoding=\"ISO-8859-1\"");
    expectDiagnostics(latin1, {QStringLiteral("1:31: unsupported encoding 'ISO-8859-1'; save the "
                                              "file as UTF-8")});
    latin1.replace("encoding=\"ISO-8859-1\"", "encoding=\"Shift_JIS\"");
    expectDiagnostics(latin1, {QStringLiteral("1:31: unsupported encoding 'Shift_JIS'; save the "
                                              "file as UTF-8")});
    latin1.replace("encoding=\"Shift_JIS\"", "encoding=\"no-such-encoding\"");
    expectDiagnostics(latin1, {QStringLiteral("1:31: unsupported encoding 'no-such-encoding'; "
                                              "save the file as UTF-8")});
    latin1.replace("encoding=\"no-such-encoding\"", "encoding=\"UTF-16\"");
    expectDiagnostics(latin1, {QStringLiteral("1:31: the file declares encoding 'UTF-16' but is "
                                              "not UTF-16 or UTF-32 encoded (it has no byte "
                                              "order mark)")});
    // Undeclared Latin-1: the first non-ASCII byte, where it is.
    latin1.replace(" encoding=\"UTF-16\"", "");
    expectDiagnostics(latin1, {QStringLiteral("2:19: invalid UTF-8 (byte 0xFC); the file must be "
                                              "UTF-8 or UTF-16 encoded")});
}

void TestHostile::invalidUtf8()
{
    // Qt 6.4's parser reports this as "Encountered incorrectly encoded
    // content" at 1:2 whatever the place; XmlSource finds the byte.
    QByteArray data = kValid;
    data.replace("Flanke", "Fl\xc3\x28nke");
    expectDiagnostics(data, {QStringLiteral("3:18: invalid UTF-8 (byte 0xC3); the file must be "
                                            "UTF-8 or UTF-16 encoded")});
    QByteArray truncated = kValid;
    truncated.chop(1);
    truncated += "\xe2\x82"; // the first two bytes of a three-byte character, at the end
    expectDiagnostics(truncated, {QStringLiteral("15:12: invalid UTF-8 (byte 0xE2); the file must "
                                                 "be UTF-8 or UTF-16 encoded")});
}

void TestHostile::overlongUtf8()
{
    QByteArray data = kValid;
    data.replace("\"wing\"", "\"\xc0\xafwing\""); // an overlong '/'
    expectDiagnostics(data, {QStringLiteral("4:15: invalid UTF-8 (byte 0xC0); the file must be "
                                            "UTF-8 or UTF-16 encoded")});
    data = kValid;
    data.replace("\"wing\"", "\"\xed\xa0\x80wing\""); // a surrogate
    expectDiagnostics(data, {QStringLiteral("4:15: invalid UTF-8 (byte 0xED); the file must be "
                                            "UTF-8 or UTF-16 encoded")});
}

void TestHostile::emptyFile()
{
    expectDiagnostics(QByteArray(), {QStringLiteral("1:1: the file is empty")});
    expectDiagnostics("\xef\xbb\xbf", {QStringLiteral("1:1: the file is empty")});
    expectDiagnostics(" \n\t\r\n",
                      {QStringLiteral("1:1: the file is empty (it holds only white space)")});
    expectDiagnostics("<?xml version=\"1.0\"?>\n<!-- nothing -->\n",
                      {QStringLiteral("3:1: not well-formed XML: premature end of document")});
}

void TestHostile::hugeAttribute()
{
    QByteArray data = kValid;
    data.replace("name=\"wing\"", "name=\"" + QByteArray(10 * 1024 * 1024, 'w') + "\"");
    expectDiagnostics(data, {QStringLiteral("4:3: attribute 'name' on <plan> is 10485760 "
                                            "characters long (the limit is 4096)")});
    data = kValid;
    data.replace("regions=\"36\"", "regions=\"" + QByteArray(4000, '7') + "\"");
    expectDiagnostics(
        data,
        {QStringLiteral("7:7: attribute 'regions' on <player>: expected region "
                        "numbers 1-80, got '777777777777777777777777...777777777777777777777'")});
}

void TestHostile::hugeText()
{
    // Text is limited only by the file size; a 20 MB description loads.
    QByteArray data = kValid;
    data.replace("Flanke", QByteArray(20 * 1024 * 1024, 'x'));
    QElapsedTimer timer;
    timer.start();
    const PlanbaseReadResult read = readPlanbase(data, QStringLiteral("big-text.xml"));
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    QCOMPARE(read.value->description.size(), 20 * 1024 * 1024 + 16);
    QVERIFY(timer.elapsed() < 5000);
}

void TestHostile::charactersAcrossPieces()
{
    // UTF-8 reaches the parser in 64 KiB pieces; a character split between
    // two pieces must come through whole, and positions must stay right.
    constexpr qsizetype kPiece = 64 * 1024;
    const QByteArray head = "<planbase>\n<description>";
    const QByteArray character = "\xf0\x9d\x84\x9e"; // U+1D11E, four bytes, two UTF-16 units
    for (qsizetype shift = 0; shift < 4; ++shift) {
        const qsizetype fill = kPiece - head.size() - shift;
        const QByteArray data = head + QByteArray(fill, 'x') + character +
                                "\u00e9</description>\n"
                                "<bogus/></planbase>\n";
        const PlanbaseReadResult read = readPlanbase(data, QStringLiteral("p.xml"));
        QCOMPARE(diagnosticsText(read.diagnostics),
                 QStringLiteral("p.xml:3:1: error: unknown element <bogus> in <planbase> (allowed: "
                                "description, field, plan)"));
        const QByteArray fixed = QByteArray(data).replace("<bogus/>", "");
        const PlanbaseReadResult good = readPlanbase(fixed, QStringLiteral("p.xml"));
        QVERIFY2(good.value, qPrintable(diagnosticsText(good.diagnostics)));
        QCOMPARE(good.value->description,
                 QString(fill, u'x') + QString::fromUtf8(character) + QStringLiteral("\u00e9"));
    }
}

void TestHostile::thousandsOfErrors()
{
    QByteArray data = "<planbase>\n";
    for (int i = 0; i < 5000; ++i)
        data += "  <bogus/>\n";
    data += "</planbase>\n";
    const PlanbaseReadResult read = readPlanbase(data, QStringLiteral("many.xml"));
    QVERIFY(!read.value);
    QCOMPARE(read.diagnostics.size(), size_t(101));
    QCOMPARE(read.diagnostics[0].toString(),
             QStringLiteral("many.xml:2:3: error: unknown element <bogus> in <planbase> (allowed: "
                            "description, field, plan)"));
    QCOMPARE(read.diagnostics[99].line, 101);
    QCOMPARE(read.diagnostics[100].toString(),
             QStringLiteral("many.xml:102:3: error: too many errors; stopped after 100"));

    // Semantic problems count too: 500 plans without steps.
    Planbase pb;
    for (int i = 0; i < 500; ++i) {
        Plan plan;
        plan.name = QStringLiteral("p%1").arg(i);
        Variant v;
        v.conditions = {BallCarrierCondition{QStringLiteral("A"), RegionSet::single(1)}};
        plan.variants = {v};
        pb.plans.push_back(plan);
    }
    const PlanbaseReadResult semantic = readPlanbase(writePlanbase(pb), QStringLiteral("s.xml"));
    QVERIFY(!semantic.value);
    QCOMPARE(semantic.diagnostics.size(), size_t(101));
    QCOMPARE(semantic.diagnostics[0].message,
             QStringLiteral("plan 'p0' has no step (a plan needs at least one)"));
    QCOMPARE(semantic.diagnostics[100].message,
             QStringLiteral("too many errors; stopped after 100"));
}

void TestHostile::absurdNumbers_data()
{
    QTest::addColumn<QByteArray>("document");
    QTest::addColumn<QString>("expected");
    const QByteArray head = "<situation>\n";
    const QByteArray tail = "  <own><robot id=\"1\" x=\"0\" y=\"0\"/></own>\n</situation>\n";
    QTest::newRow("robot at y = 1e300")
        << QByteArray("<situation>\n  <own><robot id=\"1\" x=\"0\" y=\"1e300\"/></own>\n"
                      "</situation>\n")
        << "2:8: attribute 'y' on <robot>: expected a number from -1e+06 to 1e+06, got '1e300'";
    QTest::newRow("robot at x = -1e300")
        << QByteArray("<situation>\n  <own><robot id=\"1\" x=\"-1e300\" y=\"0\"/></own>\n"
                      "</situation>\n")
        << "2:8: attribute 'x' on <robot>: expected a number from -1e+06 to 1e+06, got '-1e300'";
    QTest::newRow("ball at nan") << QByteArray(head + "  <ball x=\"nan\" y=\"0\"/>\n" + tail)
                                 << "2:3: attribute 'x' on <ball>: expected a number, got 'nan'";
    QTest::newRow("ball at inf") << QByteArray(head + "  <ball x=\"0\" y=\"-inf\"/>\n" + tail)
                                 << "2:3: attribute 'y' on <ball>: expected a number, got '-inf'";
    QTest::newRow("field of 1e-300 mm")
        << QByteArray(head + "  <field length=\"1e-300\" width=\"6000\"/>\n" + tail)
        << "2:3: attribute 'length' on <field>: expected a size from 100 to 100000, got 1e-300";
    QTest::newRow("field of 1e300 mm")
        << QByteArray(head + "  <field length=\"9000\" width=\"1e300\"/>\n" + tail)
        << "2:3: attribute 'width' on <field>: expected a size from 100 to 100000, got 1e+300";
}

// Numbers no game has: refused with FILE:LINE:COLUMN before any arithmetic
// (a region computation converting 1e300 to int is undefined behaviour).
void TestHostile::absurdNumbers()
{
    QFETCH(QByteArray, document);
    QFETCH(QString, expected);
    const SituationReadResult read = readSituation(document, QStringLiteral("s.xml"));
    QVERIFY(!read.value);
    QStringList actual;
    for (const Diagnostic &d : read.diagnostics)
        actual << QStringLiteral("%1:%2: %3")
                      .arg(QString::number(d.line), QString::number(d.column), d.message);
    QCOMPARE(actual, QStringList{expected});
    // The bounds themselves are fine.
    const SituationReadResult edge =
        readSituation("<situation><field length=\"100\" width=\"100000\"/>"
                      "<own><robot id=\"1\" x=\"-1e6\" y=\"1e6\"/></own></situation>",
                      QStringLiteral("edge.xml"));
    QVERIFY(edge.value);
    // The planbase's field goes through the same reader.
    QByteArray planbase = kValid;
    planbase.replace("<description>", "<field length=\"1e-300\" width=\"6000\"/><description>");
    QVERIFY(!readPlanbase(planbase, QStringLiteral("p.xml")).value);
}

// The region computation clamps in floating point: positions and fields the
// readers refuse, built in code, still land in a border region.
void TestHostile::regionsOfAbsurdPositions()
{
    const Field normal;
    Field tiny;
    tiny.length = 1e-300;
    tiny.width = 1e-300;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    QCOMPARE(normal.regionAt(Vec2(0, 1e300)), 6);   // top row, column 6 (x = 0)
    QCOMPARE(normal.regionAt(Vec2(-1e300, 0)), 41); // own goal line, row 5 (y = 0)
    QCOMPARE(normal.regionAt(Vec2(1e300, -1e300)), 80);
    QCOMPARE(normal.regionAt(Vec2(inf, -inf)), 80);
    QCOMPARE(normal.regionAt(Vec2(nan, nan)), 1);
    QCOMPARE(tiny.regionAt(Vec2(1, -1)), 80);
    QCOMPARE(tiny.regionAt(Vec2(-1, 1)), 1);
    QCOMPARE(tiny.regionAt(Vec2(0, 0)), 46); // the centre spot, as on any field
}

QTEST_GUILESS_MAIN(TestHostile)
#include "tst_hostile.moc"
