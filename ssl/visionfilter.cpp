// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/visionfilter.h"

#include <Eigen/Dense>

namespace sc::ssl {

namespace {

constexpr int kBall = 2;
/// σ of a new track's unknown velocity, mm/s.
constexpr double kNewVelocity = 2000;
/// Candidates this close (mm) to the one taken are the same ball seen by another camera.
constexpr double kSameBall = 100;

} // namespace

void VisionFilter::begin(double t)
{
    mT = t;
    for (std::size_t i = 0; i < mTracks.size();) {
        if (mT - mTracks[i].seen > parameters.dropAfter || mTracks[i].t > mT) {
            mTracks[i] = mTracks.back(); // order does not matter: tracks are found by id
            mTracks.pop_back();
        } else {
            ++i;
        }
    }
}

void VisionFilter::clear()
{
    mTracks.clear();
    mJump.reset();
    mJumpFrames = 0;
}

VisionFilter::Track &VisionFilter::track(int team, int id, const Vec2 &first, double noise)
{
    for (Track &k : mTracks)
        if (k.team == team && k.id == id)
            return k;
    mTracks.push_back({});
    Track &k = mTracks.back();
    k.team = team;
    k.id = id;
    start(k, first, noise);
    return k;
}

void VisionFilter::start(Track &k, const Vec2 &at, double noise) const
{
    k.x << at.x(), at.y(), 0, 0;
    k.p = Eigen::Vector4d(noise * noise, noise * noise, kNewVelocity * kNewVelocity,
                          kNewVelocity * kNewVelocity)
              .asDiagonal();
    k.t = mT;
    k.seen = mT;
}

void VisionFilter::predict(Track &k, double accel) const
{
    const double dt = mT - k.t;
    if (dt <= 0)
        return;
    Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
    f(0, 2) = dt;
    f(1, 3) = dt;
    // Piecewise constant white-noise acceleration of σ accel on each axis.
    const double a2 = accel * accel;
    const double pp = a2 * dt * dt * dt * dt / 4;
    const double pv = a2 * dt * dt * dt / 2;
    const double vv = a2 * dt * dt;
    Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
    q(0, 0) = q(1, 1) = pp;
    q(0, 2) = q(2, 0) = q(1, 3) = q(3, 1) = pv;
    q(2, 2) = q(3, 3) = vv;
    k.x = f * k.x;
    k.p = f * k.p * f.transpose() + q;
    k.t = mT;
}

void VisionFilter::update(Track &k, const Vec2 &z, double noise) const
{
    // H picks the position: S = P[0:2,0:2] + R, K = P[:,0:2] S^-1.
    const Eigen::Matrix2d s =
        k.p.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * noise * noise;
    const Eigen::Matrix<double, 4, 2> gain = k.p.leftCols<2>() * s.inverse();
    const Eigen::Vector2d innovation = z - k.x.head<2>();
    k.x += gain * innovation;
    k.p -= gain * k.p.topRows<2>();
}

Vec2 VisionFilter::robot(int team, int id, const std::vector<Vec2> &seen)
{
    Track &k = track(team, id, seen.front(), parameters.robotNoise);
    predict(k, parameters.robotAccel);
    for (const Vec2 &z : seen)
        update(k, z, parameters.robotNoise);
    k.seen = mT;
    return k.x.head<2>();
}

std::optional<Vec2> VisionFilter::ball(const std::vector<Vec2> &candidates)
{
    Track *k = nullptr;
    for (Track &t : mTracks)
        if (t.team == kBall)
            k = &t;
    if (k)
        predict(*k, parameters.ballAccel);
    if (candidates.empty())
        return k ? std::optional<Vec2>(k->x.head<2>()) : std::nullopt;
    if (!k) {
        Track &n = track(kBall, 0, candidates.front(), parameters.ballNoise);
        update(n, candidates.front(), parameters.ballNoise);
        return n.x.head<2>();
    }
    bool near = false;
    const Vec2 predicted = k->x.head<2>();
    Vec2 taken = nearestCandidate(candidates, predicted, near);
    // A false ball that stays where the track is (a reflection, a ball
    // beside the field) must not hold the track for ever: the most
    // confident candidate, seen far from it for ballSwitchFrames frames in
    // a row, takes it over.
    mFrontFar =
        near && (candidates.front() - taken).norm() > parameters.ballGate ? mFrontFar + 1 : 0;
    if (mFrontFar >= parameters.ballSwitchFrames) {
        mFrontFar = 0;
        taken = candidates.front();
        start(*k, taken, parameters.ballNoise);
    } else if (!near) {
        // Far from the ball: a false candidate, unless it holds.
        mJumpFrames = mJump && (taken - *mJump).norm() < parameters.ballGate ? mJumpFrames + 1 : 1;
        mJump = taken;
        if (mJumpFrames < parameters.ballJumpFrames)
            return predicted;
        start(*k, taken, parameters.ballNoise); // the ball is there now
    }
    mJumpFrames = 0;
    for (const Vec2 &z : candidates)
        if ((z - taken).norm() <= kSameBall)
            update(*k, z, parameters.ballNoise);
    k->seen = mT;
    return k->x.head<2>();
}

Vec2 VisionFilter::nearestCandidate(const std::vector<Vec2> &candidates, const Vec2 &predicted,
                                    bool &near) const
{
    // The nearest candidate within the gate; else the first (the most confident).
    double best = parameters.ballGate;
    Vec2 taken = candidates.front();
    for (const Vec2 &z : candidates) {
        const double d = (z - predicted).norm();
        if (d <= best) {
            best = d;
            taken = z;
            near = true;
        }
    }
    return taken;
}

} // namespace sc::ssl
