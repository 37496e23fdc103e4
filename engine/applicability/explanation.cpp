// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/applicability/explanation.h"

#include <QStringList>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace sc {

namespace {

using Kind = CompiledCondition::Kind;
using Mask = std::uint64_t;

Mask bit(int i)
{
    return Mask(1) << i;
}

Mask allOpponents(const World &world)
{
    return world.opponentIds.size() >= 64 ? ~Mask(0) : (Mask(1) << world.opponentIds.size()) - 1;
}

QString regionsPhrase(const RegionSet &regions)
{
    return (regions.count() == 1 ? QStringLiteral("region ") : QStringLiteral("regions ")) +
           regions.toString();
}

/// "condition 1", "conditions 1-3": the conditions before the 0-based @p k.
QString before(int k)
{
    return k == 1 ? QStringLiteral("condition 1") : QStringLiteral("conditions 1-%1").arg(k);
}

/// "opponent 3", "opponents 3 and 5", "opponents 1, 3 and 5".
QString opponentsPhrase(const World &world, Mask opponents)
{
    std::vector<int> sorted;
    for (Mask m = opponents; m; m &= m - 1)
        sorted.push_back(world.opponentIds[std::size_t(std::countr_zero(m))]);
    std::sort(sorted.begin(), sorted.end());
    QStringList ids;
    for (int id : sorted)
        ids << QString::number(id);
    if (ids.size() == 1)
        return QStringLiteral("opponent ") + ids.front();
    const QString last = ids.takeLast();
    return QStringLiteral("opponents %1 and %2").arg(ids.join(QStringLiteral(", ")), last);
}

QString countText(const CountCondition &c, int n, const QString &noun)
{
    const QString there = QStringLiteral(" in %1, %2 there").arg(c.regions.toString()).arg(n);
    auto nouns = [&noun](int count) { return count == 1 ? noun : noun + u's'; };
    if (c.max != CountCondition::kUnbounded && n > c.max) {
        if (c.max == 0)
            return QStringLiteral("no ") + noun + there;
        return QStringLiteral("at most %1 ").arg(c.max) + nouns(c.max) + there;
    }
    return QStringLiteral("at least %1 ").arg(c.min) + nouns(c.min) + there;
}

/// Finds and words the first failing condition of each variant of one
/// plan. Every question is put to the ConsistencyChecker on a subset of the
/// variant's conditions (selectConditions()), so the answer follows the
/// same rules as the Coach's own proof.
class VariantExplainer
{
public:
    VariantExplainer(const Coach &coach, int plan, const World &world)
        : mCompiled(coach.compiled(plan)), mPlan(coach.planbase().plans[std::size_t(plan)]),
          mWorld(world)
    {
    }

    VariantExplanation explain(int variant)
    {
        mSet = &mCompiled.variants[std::size_t(variant)];
        const int n = int(mPlan.variants[std::size_t(variant)].conditions.size());
        VariantExplanation out;
        out.variant = variant;
        if (mSet->runningOnly && mWorld.gameState != GameState::Running) {
            // Checked before every condition (consistency.cpp), so said first.
            out.runningOnly = true;
            out.kind = QStringLiteral("gamestate");
            out.text = QStringLiteral("the variant has no gamestate condition, so it applies in "
                                      "running play only; the game state is %1")
                           .arg(gameStateName(mWorld.gameState));
            return out;
        }
        if (holds(n))
            return out;
        // Adding conditions only removes bindings: the first prefix that
        // fails is found by bisection.
        int lo = 1, hi = n;
        while (lo < hi) {
            const int mid = (lo + hi) / 2;
            if (holds(mid))
                lo = mid + 1;
            else
                hi = mid;
        }
        out.condition = lo - 1;
        const Condition &c = mPlan.variants[std::size_t(variant)].conditions[std::size_t(lo - 1)];
        out.kind = conditionElementName(c);
        out.text = describe(out.condition, c);
        return out;
    }

private:
    struct Preset
    {
        int role = -1;
        int robot = -1;
    };

    /// Whether conditions [0, end) have a consistent binding with @p presets.
    bool holds(int end, std::initializer_list<Preset> presets = {})
    {
        selectConditions(*mSet, 0, end, mScratch);
        return check(presets);
    }

    bool check(std::initializer_list<Preset> presets = {})
    {
        mRobots.assign(mCompiled.roles.size(), -1);
        for (const Preset &p : presets)
            mRobots[std::size_t(p.role)] = p.robot;
        return mChecker.check(mScratch, mWorld, mRobots);
    }

    /// Robots that can play @p role with conditions [0, end) still holding.
    Mask candidates(int end, int role)
    {
        selectConditions(*mSet, 0, end, mScratch);
        Mask out = 0;
        for (int r = 0; r < int(mWorld.ownIds.size()); ++r)
            if (check({{role, r}}))
                out |= bit(r);
        return out;
    }

    const CompiledCondition &compiledAt(int k) const
    {
        for (const CompiledCondition &c : mSet->conditions)
            if (c.source == k)
                return c;
        return mSet->conditions.front(); // not reached: every condition is compiled
    }

    QString describe(int k, const Condition &c)
    {
        const CompiledCondition &cc = compiledAt(k);
        switch (cc.kind) {
        case Kind::BallCarrier:
            return ballCarrierText(k, cc);
        case Kind::Player:
            return playerText(k, cc);
        case Kind::PassLineFree:
            return passLineText(k, cc, std::get<PassLineFreeCondition>(c).clearance);
        case Kind::Free:
            return freeText(k, cc, std::get<FreeCondition>(c).radius);
        case Kind::Opponents:
            return countText(std::get<OpponentsCondition>(c), count(cc, mWorld.opponentRegions),
                             QStringLiteral("opponent"));
        case Kind::Teammates:
            return countText(std::get<TeammatesCondition>(c), count(cc, mWorld.ownRegions),
                             QStringLiteral("teammate"));
        case Kind::GameState:
            return gameStateText(cc.gameStates);
        }
        return {};
    }

    QString gameStateText(GameStates wanted) const
    {
        const QString list = wanted.toString();
        return QStringLiteral("the game state is %1, not %2%3")
            .arg(gameStateName(mWorld.gameState),
                 list.contains(u' ') ? QStringLiteral("one of ") : QString(),
                 QString(list).replace(u' ', QStringLiteral(", ")));
    }

    static int count(const CompiledCondition &c, const std::vector<int> &regions)
    {
        int n = 0;
        for (int r : regions)
            n += c.regions.contains(r);
        return n;
    }

    QString role(int index) const { return mCompiled.roles[std::size_t(index)]; }

    QString ballCarrierText(int k, const CompiledCondition &c)
    {
        if (mWorld.ballCarrier < 0)
            return QStringLiteral("no own robot holds the ball");
        if (!c.regions.contains(mWorld.ballCarrierRegion()))
            return QStringLiteral("the ball carrier is not in ") + regionsPhrase(c.regions);
        QString shared = sameRobotText(k, c.roleA);
        if (!shared.isEmpty())
            return shared;
        return QStringLiteral("the ball carrier, robot %1, cannot be role %2 and meet %3")
            .arg(mWorld.ownIds[std::size_t(mWorld.ballCarrier)])
            .arg(role(c.roleA), before(k));
    }

    QString playerText(int k, const CompiledCondition &c)
    {
        bool anyone = false;
        for (int r : mWorld.ownRegions)
            anyone = anyone || c.regions.contains(r);
        const QString where = regionsPhrase(c.regions);
        if (!anyone)
            return QStringLiteral("no robot for role %1 in %2").arg(role(c.roleA), where);
        QString shared = sameRobotText(k, c.roleA);
        if (!shared.isEmpty())
            return shared;
        return QStringLiteral("no robot for role %1 in %2 also meets %3")
            .arg(role(c.roleA), where, before(k));
    }

    /// "role B would need the same robot as role A" when identifying
    /// @p roleIndex with one role named before condition @p k makes
    /// conditions 0..k consistent: all-different is what fails. Roles
    /// joined by a pass line are not tried (one robot cannot pass to itself).
    QString sameRobotText(int k, int roleIndex)
    {
        std::vector<int> tried;
        for (int s = 0; s < k; ++s) {
            const CompiledCondition &prior = compiledAt(s);
            for (int other : {prior.roleA, prior.roleB}) {
                if (other < 0 || other == roleIndex ||
                    std::find(tried.begin(), tried.end(), other) != tried.end())
                    continue;
                tried.push_back(other);
                if (mergedHolds(k + 1, roleIndex, other))
                    return QStringLiteral("role %1 would need the same robot as role %2")
                        .arg(role(roleIndex), role(other));
            }
        }
        return {};
    }

    bool mergedHolds(int end, int from, int into)
    {
        selectConditions(*mSet, 0, end, mScratch);
        for (CompiledCondition &c : mScratch.conditions) {
            if (c.kind == Kind::PassLineFree &&
                ((c.roleA == from && c.roleB == into) || (c.roleA == into && c.roleB == from)))
                return false;
            if (c.roleA == from)
                c.roleA = into;
            if (c.roleB == from)
                c.roleB = into;
        }
        return check();
    }

    QString noRobotLeftText(int k, int roleA, int roleB)
    {
        // Only a role that conditions 0..k-1 do not name can lack a robot here.
        selectConditions(*mSet, 0, k, mScratch);
        const bool namesA = std::any_of(
            mScratch.conditions.begin(), mScratch.conditions.end(),
            [roleA](const CompiledCondition &c) { return c.roleA == roleA || c.roleB == roleA; });
        return QStringLiteral("no robot left for role %1").arg(role(namesA ? roleB : roleA));
    }

    QString passLineText(int k, const CompiledCondition &c, double clearance)
    {
        const Mask fromA = candidates(k, c.roleA);
        const Mask toB = candidates(k, c.roleB);
        // Every pair that conditions 0..k-1 allow has its line blocked: name
        // the opponents that block all of them.
        Mask blocking = allOpponents(mWorld);
        selectConditions(*mSet, 0, k, mScratch);
        bool anyPair = false;
        for (Mask a = fromA; a; a &= a - 1) {
            const int i = std::countr_zero(a);
            for (Mask b = toB & ~bit(i); b; b &= b - 1) {
                const int j = std::countr_zero(b);
                if (!check({{c.roleA, i}, {c.roleB, j}}))
                    continue;
                anyPair = true;
                blocking &= blockersOf(i, j, clearance * clearance);
            }
        }
        if (!anyPair)
            return noRobotLeftText(k, c.roleA, c.roleB);
        const QString line =
            QStringLiteral("the pass line %1\u2192%2 is blocked").arg(role(c.roleA), role(c.roleB));
        return blocking ? line + QStringLiteral(" by ") + opponentsPhrase(mWorld, blocking) : line;
    }

    Mask blockersOf(int a, int b, double clearance2) const
    {
        Mask m = 0;
        for (int o = 0; o < int(mWorld.opponentPositions.size()) && o < 64; ++o)
            if (squaredDistanceToSegment(mWorld.opponentPositions[std::size_t(o)],
                                         mWorld.ownPositions[std::size_t(a)],
                                         mWorld.ownPositions[std::size_t(b)]) <= clearance2)
                m |= bit(o);
        return m;
    }

    QString freeText(int k, const CompiledCondition &c, double radius)
    {
        const Mask robots = candidates(k, c.roleA);
        if (!robots)
            return noRobotLeftText(k, c.roleA, c.roleA);
        Mask near = allOpponents(mWorld);
        for (Mask m = robots; m; m &= m - 1) {
            const Vec2 &p = mWorld.ownPositions[std::size_t(std::countr_zero(m))];
            Mask here = 0;
            for (int o = 0; o < int(mWorld.opponentPositions.size()) && o < 64; ++o)
                if ((mWorld.opponentPositions[std::size_t(o)] - p).squaredNorm() <= radius * radius)
                    here |= bit(o);
            near &= here;
        }
        const QString head = QStringLiteral("role %1 is not free: ").arg(role(c.roleA));
        const QString mm = QString::number(radius) + QStringLiteral(" mm");
        if (!near)
            return head + QStringLiteral("an opponent within ") + mm +
                   QStringLiteral(" of every robot that could play it");
        return head + opponentsPhrase(mWorld, near) + QStringLiteral(" within ") + mm;
    }

    const CompiledPlan &mCompiled;
    const Plan &mPlan;
    const World &mWorld;
    const ConditionSet *mSet = nullptr;
    ConsistencyChecker mChecker;
    ConditionSet mScratch;
    std::vector<int> mRobots;
};

} // namespace

PlanExplanation explainPlan(const Coach &coach, int plan, const World &world)
{
    PlanExplanation out;
    out.plan = plan;
    VariantExplainer explainer(coach, plan, world);
    const int variants = int(coach.planbase().plans[std::size_t(plan)].variants.size());
    out.variants.reserve(std::size_t(variants));
    for (int v = 0; v < variants; ++v)
        out.variants.push_back(explainer.explain(v));
    return out;
}

std::vector<PlanExplanation> explainNotApplicable(const Coach &coach, const World &world,
                                                  const std::vector<ApplicablePlan> &applicable)
{
    const int plans = int(coach.planbase().plans.size());
    std::vector<char> isApplicable(std::size_t(plans), 0);
    for (const ApplicablePlan &a : applicable)
        if (a.plan >= 0 && a.plan < plans)
            isApplicable[std::size_t(a.plan)] = 1;
    std::vector<PlanExplanation> out;
    for (int p = 0; p < plans; ++p)
        if (!isApplicable[std::size_t(p)])
            out.push_back(explainPlan(coach, p, world));
    return out;
}

} // namespace sc
