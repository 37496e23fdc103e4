// SPDX-License-Identifier: GPL-3.0-or-later
// The filter a coach types over the Strategist's plan tree: which plans each
// kind of word finds (text, tag, region, action kind) and that all words of
// a query must match.
#include "engine/model/planfilter.h"

#include <QTest>

using namespace sc;

namespace {

/// A dribble from 23 to 34, then a pass to B, who waits in 47.
Plan wingPass()
{
    Plan plan;
    plan.name = QStringLiteral("wing-Pass");
    plan.description = QStringLiteral("Down the LEFT flank");
    plan.tags = {QStringLiteral("corner"), QStringLiteral("u19")};
    Variant v;
    v.conditions = {BallCarrierCondition{QStringLiteral("A"), *RegionSet::parse(u"23 24")},
                    PlayerCondition{QStringLiteral("B"), RegionSet::single(47)}};
    OpponentsCondition opponents;
    opponents.regions = RegionSet::single(60);
    v.conditions.push_back(opponents);
    plan.variants = {v};
    Step first;
    first.actions = {DribbleAction{QStringLiteral("A"), 34}, MoveAction{QStringLiteral("B"), 48}};
    Step second;
    second.conditions = {BallCarrierCondition{QStringLiteral("A"), RegionSet::single(35)}};
    second.actions = {PassAction{QStringLiteral("A"), QStringLiteral("B")}};
    plan.steps = {first, second};
    return plan;
}

} // namespace

class TestPlanFilter : public QObject
{
    Q_OBJECT
private slots:
    void matches_data();
    void matches();
};

void TestPlanFilter::matches_data()
{
    QTest::addColumn<QString>("query");
    QTest::addColumn<bool>("expected");
    QTest::newRow("empty") << QString() << true;
    QTest::newRow("blank") << QStringLiteral("   ") << true;
    QTest::newRow("name, other case") << QStringLiteral("WING") << true;
    QTest::newRow("description part") << QStringLiteral("left fl") << true;
    QTest::newRow("tag") << QStringLiteral("corner") << true;
    QTest::newRow("part of a tag") << QStringLiteral("corn") << true;
    QTest::newRow("unknown word") << QStringLiteral("penalty") << false;
    QTest::newRow("variant region") << QStringLiteral("23") << true;
    QTest::newRow("opponents region") << QStringLiteral("region 60") << true;
    QTest::newRow("step condition region") << QStringLiteral("region 35") << true;
    QTest::newRow("dribble target") << QStringLiteral("34") << true;
    QTest::newRow("move target") << QStringLiteral("Region 48") << true;
    QTest::newRow("untouched region") << QStringLiteral("region 19") << false;
    // A number is a region, not text: "u19" is a tag but region 19 is untouched.
    QTest::newRow("bare number is a region only") << QStringLiteral("19") << false;
    QTest::newRow("number out of range is text") << QStringLiteral("81") << false;
    QTest::newRow("action kind") << QStringLiteral("dribble") << true;
    QTest::newRow("action kind, other case") << QStringLiteral("MOVE") << true;
    QTest::newRow("action kind absent") << QStringLiteral("goalshot") << false;
    QTest::newRow("every word must match") << QStringLiteral("pass region 19") << false;
    QTest::newRow("all words match") << QStringLiteral("pass 47 corner") << true;
    QTest::newRow("'region' without a number is text") << QStringLiteral("region") << false;
}

void TestPlanFilter::matches()
{
    QFETCH(QString, query);
    QFETCH(bool, expected);
    QCOMPARE(planMatchesFilter(wingPass(), query), expected);
}

QTEST_APPLESS_MAIN(TestPlanFilter)
#include "tst_planfilter.moc"
