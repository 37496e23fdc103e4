// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/diagnostic.h"
#include "engine/model/field.h"
#include "engine/model/regionset.h"

#include <QTest>

using namespace sc;

class TestRegions : public QObject
{
    Q_OBJECT
private slots:
    void regionNumbering_data();
    void regionNumbering();
    void centresMapBack();
    void parse_data();
    void parse();
    void parseErrors_data();
    void parseErrors();
    void canonicalText();
    void diagnosticText();
};

void TestRegions::regionNumbering_data()
{
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<int>("region");
    QTest::newRow("top-left own corner") << -4499.0 << 2999.0 << 1;
    QTest::newRow("top-right opponent corner") << 4499.0 << 2999.0 << 10;
    QTest::newRow("bottom-right") << 4499.0 << -2999.0 << 80;
    QTest::newRow("bottom-left") << -4499.0 << -2999.0 << 71;
    QTest::newRow("centre is row 4 col 5") << 0.0 << 0.0 << 46;
    QTest::newRow("just left of centre above") << -1.0 << 1.0 << 35;
    QTest::newRow("outside clamps") << 9999.0 << 9999.0 << 10;
    QTest::newRow("outside clamps low") << -9999.0 << -9999.0 << 71;
}

void TestRegions::regionNumbering()
{
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(int, region);
    QCOMPARE(Field{}.regionAt({x, y}), region);
}

void TestRegions::centresMapBack()
{
    const Field f;
    for (int r = 1; r <= kRegionCount; ++r)
        QCOMPARE(f.regionAt(f.regionCenter(r)), r);
    QCOMPARE(f.regionCenter(1), Vec2(-4050, 2625));
}

void TestRegions::parse_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QList<int>>("expected");
    QTest::newRow("spaces") << "23 24 33" << QList<int>{23, 24, 33};
    QTest::newRow("commas") << "23,24, 33" << QList<int>{23, 24, 33};
    QTest::newRow("run") << "58-60 68-70" << QList<int>{58, 59, 60, 68, 69, 70};
    QTest::newRow("newlines") << "\n 1\t80 \n" << QList<int>{1, 80};
    QTest::newRow("duplicates") << "5 5 4-6" << QList<int>{4, 5, 6};
}

void TestRegions::parse()
{
    QFETCH(QString, text);
    QFETCH(QList<int>, expected);
    QString error;
    const auto set = RegionSet::parse(text, &error);
    QVERIFY2(set, qPrintable(error));
    const auto list = set->toList();
    QCOMPARE(QList<int>(list.begin(), list.end()), expected);
}

void TestRegions::parseErrors_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("error");
    QTest::newRow("zero") << "0"
                          << "region 0 is outside 1-80";
    QTest::newRow("81") << "3 81"
                        << "region 81 is outside 1-80";
    QTest::newRow("word") << "a"
                          << "'a' is not a region number";
    QTest::newRow("empty") << "  "
                           << "no regions given";
    QTest::newRow("backwards") << "9-3"
                               << "region run '9-3' runs backwards";
    QTest::newRow("negative") << "-3"
                              << "region -3 is outside 1-80";
}

void TestRegions::parseErrors()
{
    QFETCH(QString, text);
    QFETCH(QString, error);
    QString actual;
    QVERIFY(!RegionSet::parse(text, &actual));
    QCOMPARE(actual, error);
}

void TestRegions::canonicalText()
{
    QCOMPARE(RegionSet::parse(u"33 23 24")->toString(), QStringLiteral("23 24 33"));
    QCOMPARE(RegionSet::parse(u"58 59 60 68-70")->toString(), QStringLiteral("58-60 68-70"));
    // Runs never cross a row boundary: 9-12 reads as a rectangle it is not.
    QCOMPARE(RegionSet::parse(u"9-12")->toString(), QStringLiteral("9 10 11 12"));
    QCOMPARE(RegionSet::all().toString().count(u'-'), kRows);
    QCOMPARE(RegionSet::all().count(), kRegionCount);
    QCOMPARE(RegionSet::parse(u"80")->first(), 80);
}

void TestRegions::diagnosticText()
{
    const Diagnostic d{QStringLiteral("odd %2 name.xml"), 3, 14,
                       QStringLiteral("region 81 is outside 1-80")};
    QCOMPARE(d.toString(),
             QStringLiteral("odd %2 name.xml:3:14: error: region 81 is outside 1-80"));
}

QTEST_GUILESS_MAIN(TestRegions)
#include "tst_regions.moc"
