// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace sc::ssl {

/// Constant-velocity Kalman filters (Eigen) of the robots and the ball over
/// the merged vision frames, in vision coordinates (mm): the state is
/// position and velocity, the motion a white-noise acceleration, each
/// camera's detection one position measurement (so two cameras that
/// disagree by a few mm are averaged, not alternated).
///
/// The ball is gated: of all candidates, the one nearest the prediction
/// within ballGate is taken; a candidate further away (a reflection, a
/// false detection) is ignored unless candidates keep appearing there for
/// ballJumpFrames frames (the ball was moved or kicked out of view), or
/// no ball is tracked. A track that a false ball holds (the most confident
/// candidate seen elsewhere for ballSwitchFrames frames) moves to the most
/// confident one. A frame without a ball gives the prediction.
/// Everything is deterministic: the same frames give the same output.
class VisionFilter
{
public:
    struct Parameters
    {
        double robotNoise = 20;   ///< σ of a robot detection, mm
        double robotAccel = 4000; ///< σ of a robot's acceleration, mm/s²
        double ballNoise = 10;    ///< σ of a ball detection, mm
        double ballAccel = 20000; ///< σ of the ball's acceleration, mm/s² (kicks)
        double ballGate = 500;    ///< mm from the prediction a candidate may be
        int ballJumpFrames = 2;   ///< frames a far candidate must hold to be taken
        /// Frames the most confident candidate must be seen far from the
        /// tracked ball for the track to move to it (a false ball held it).
        int ballSwitchFrames = 15;
        double dropAfter = 0.25; ///< s a track is kept without a detection
    };

    Parameters parameters;

    /// Starts the frame captured at @p t (s).
    void begin(double t);
    /// The filtered position of robot @p id of @p team (0 yellow, 1 blue)
    /// from this frame's detections @p seen (one per camera, at least one).
    Vec2 robot(int team, int id, const std::vector<Vec2> &seen);
    /// The filtered ball from this frame's candidates (any camera, any
    /// number); none when no ball is tracked.
    std::optional<Vec2> ball(const std::vector<Vec2> &candidates);
    /// Forgets everything (a restarted source).
    void clear();

private:
    struct Track
    {
        int team = 0; ///< 2: the ball
        int id = 0;
        Eigen::Vector4d x = Eigen::Vector4d::Zero(); ///< px, py, vx, vy
        Eigen::Matrix4d p = Eigen::Matrix4d::Identity();
        double t = 0;    ///< time of x
        double seen = 0; ///< last detection
    };

    Track &track(int team, int id, const Vec2 &first, double noise);
    void start(Track &k, const Vec2 &at, double noise) const;
    void predict(Track &k, double accel) const;
    void update(Track &k, const Vec2 &z, double noise) const;
    Vec2 nearestCandidate(const std::vector<Vec2> &candidates, const Vec2 &predicted,
                          bool &near) const;

    std::vector<Track> mTracks;
    double mT = 0;
    std::optional<Vec2> mJump; ///< where far ball candidates appear
    int mJumpFrames = 0;
    int mFrontFar = 0; ///< frames the most confident candidate was far from the track
};

} // namespace sc::ssl
