// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/episode/episode.h"

#include "sim/defence/defence.h"
#include "sim/physics/physicsworld.h"
#include "sim/skills/planskills.h"

#include <cmath>
#include <numbers>

namespace sc::sim {

namespace {

using Team = PhysicsWorld::Team;

double gaussian(Rng &rng)
{
    const double u = std::max(rng.uniform(), 1e-300), v = rng.uniform();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
}

/// The world of @p start: robots where it puts them (give or take
/// @p noise), ours facing +x, theirs -x, our ball carrier facing the ball
/// and holding it.
void build(PhysicsWorld &world, const Situation &start, double noise, Rng &rng)
{
    const int carrier = start.ballCarrierIndex();
    for (int i = 0; i < int(start.own.size()); ++i) {
        const Robot &r = start.own[std::size_t(i)];
        const Eigen::Vector2d at =
            r.position + noise * Eigen::Vector2d(gaussian(rng), gaussian(rng));
        double heading = 0;
        if (i == carrier && start.ball && (*start.ball - r.position).norm() > 1)
            heading =
                std::atan2(start.ball->y() - r.position.y(), start.ball->x() - r.position.x());
        world.addRobot(Team::Ours, r.id, at, heading);
    }
    for (const Robot &r : start.opponents)
        world.addRobot(Team::Theirs, r.id,
                       r.position + noise * Eigen::Vector2d(gaussian(rng), gaussian(rng)),
                       std::numbers::pi);
    if (carrier >= 0)
        world.giveBall(Team::Ours, carrier);
    else if (start.ball)
        world.setBall(*start.ball);
    else
        world.setBall({0, 0});
}

/// Hands the frame's touches to PlanRun (opponents' only matter to it).
void reportTouches(PhysicsWorld &world, PlanRun &run)
{
    for (const PhysicsWorld::Touch &t : world.takeTouches())
        run.touched({t.team == Team::Ours ? BallWatcher::Holder::Team::Own
                                          : BallWatcher::Holder::Team::Opponent,
                     t.id});
}

EpisodeResult resultOf(const PlayEnd &end, const PlanRun &run, const Plan &plan, double t)
{
    EpisodeResult r{end, std::max(1, run.step()), 1, t};
    if (end.outcome.kind == Outcome::Kind::Failed)
        r.action = end.outcome.action;
    else if (r.step <= int(plan.steps.size()))
        r.action = std::max(1, int(plan.steps[std::size_t(r.step - 1)].actions.size()));
    return r;
}

} // namespace

Episode::Episode(Coach &coach, const Situation &start, const OpponentProfile *opponent,
                 const EpisodeOptions &options)
    : mCoach(coach), mStart(start), mField(start.field.value_or(coach.planbase().effectiveField())),
      mOpponent(opponent), mOptions(options)
{
}

Situation Episode::situationOf(const WorldView &view) const
{
    Situation s;
    s.field = mField;
    s.ball = view.ball;
    for (const BodyState &b : view.ours)
        s.own.push_back({b.id, b.position, 0});
    for (const BodyState &b : view.theirs)
        s.opponents.push_back({b.id, b.position, 0});
    s.gameState = mStart.gameState;
    return s;
}

EpisodeResult Episode::play(const ApplicablePlan &selected, std::uint64_t seed,
                            const FrameSink &sink) const
{
    Rng rng(seed);
    PhysicsWorld world(mField, mOptions.physics, rng.next());
    build(world, mStart, mOptions.startNoise, rng);
    WorldView view = world.view();
    Defence defence(mField, mOpponent, view);
    const Plan &plan = mCoach.planbase().plans[selected.plan];
    PlanSkills skills(plan, mField, selected.variant, mOptions.physics);
    Situation situation = situationOf(view);
    World engineWorld = mCoach.prepare(situation);
    PlanRun run(mCoach, selected, 0, situation, engineWorld, mOptions.play);
    Binding binding = run.executor().binding(engineWorld);
    int bindingStep = run.step();
    const double frame = 1 / mOptions.frameRate;
    for (long k = 0;; ++k) {
        // The frame at the first step on or after k / frameRate.
        while (world.time() + 1e-9 < double(k) * frame)
            world.step();
        view = world.view();
        if (sink)
            sink(view);
        if (k > 0) {
            situation = situationOf(view);
            engineWorld = mCoach.prepare(situation);
            reportTouches(world, run);
            if (const std::optional<PlayEnd> end = run.update(view.time, situation, engineWorld))
                return resultOf(*end, run, plan, view.time);
        }
        if (run.step() != bindingStep) {
            binding = run.executor().binding(engineWorld);
            bindingStep = run.step();
        }
        const std::vector<RobotCommand> ours =
            skills.commands(view, run.step(), binding, run.isShooting(), situation);
        const std::vector<RobotCommand> theirs = defence.commands(view);
        for (std::size_t i = 0; i < ours.size(); ++i)
            world.setCommand(Team::Ours, int(i), ours[i]);
        for (std::size_t i = 0; i < theirs.size(); ++i)
            world.setCommand(Team::Theirs, int(i), theirs[i]);
    }
}

} // namespace sc::sim
