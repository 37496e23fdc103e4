// SPDX-License-Identifier: GPL-3.0-or-later
#include "syntheticgame.h"

#include "ssl/logwriter.h"

#include "ssl_referee.pb.h"
#include "ssl_vision_wrapper.pb.h"

#include <cmath>
#include <initializer_list>
#include <utility>

namespace sc::loggen {

namespace {

template <class Message> QByteArray serialized(const Message &m)
{
    const std::string s = m.SerializeAsString();
    return QByteArray(s.data(), qsizetype(s.size()));
}

void addRobots(const std::vector<RobotSpot> &robots,
               google::protobuf::RepeatedPtrField<ssl::vision::DetectionRobot> *out)
{
    for (const RobotSpot &r : robots) {
        auto *d = out->Add();
        d->set_confidence(r.confidence);
        d->set_robot_id(std::uint32_t(r.id));
        d->set_x(float(r.position.x()));
        d->set_y(float(r.position.y()));
        d->set_orientation(0);
        d->set_pixel_x(0);
        d->set_pixel_y(0);
    }
}

using Key = std::pair<double, Vec2>;

/// Piecewise-linear path through @p keys (times ascending), held at the ends.
Vec2 along(double t, std::initializer_list<Key> keys)
{
    const Key *previous = keys.begin();
    if (t <= previous->first)
        return previous->second;
    for (const Key &k : keys) {
        if (t <= k.first) {
            const double span = k.first - previous->first;
            const double a = span > 0 ? (t - previous->first) / span : 1;
            return previous->second + a * (k.second - previous->second);
        }
        previous = &k;
    }
    return previous->second;
}

struct Scene
{
    Vec2 ball;
    std::vector<RobotSpot> blue;   ///< ours, planbase coordinates
    std::vector<RobotSpot> yellow; ///< theirs
};

/// The 13 s script in planbase coordinates (blue attacks +x); @p c in [0, 13).
Scene sceneAt(double c)
{
    const Field f;
    auto r = [&f](int region) { return f.regionCenter(region); };
    const Vec2 ahead(90, 0); // the ball just in front of its carrier
    const Vec2 blue3 = along(c, {{3, r(48)}, {4, r(39)}, {6, r(39)}, {7, r(48)}});
    const Vec2 blue5 = along(c, {{2, Vec2(-100, 0)},
                                 {4, r(7)},
                                 {5, r(19)},
                                 {7, r(19)},
                                 {8, Vec2(-1000, 2000)},
                                 {9, Vec2(-1000, 2000)},
                                 {9.8, r(17)},
                                 {10, r(17)},
                                 {11, r(19)}});
    const Vec2 yellow5 = along(
        c, {{7, Vec2(-2500, 0)}, {7.5, Vec2(150, 0)}, {8, Vec2(150, 0)}, {9, Vec2(-1500, -1000)}});
    Scene s;
    s.blue = {{0, Vec2(-4300, 0)},
              {1, Vec2(-2000, 1500)},
              {2, Vec2(-2000, -1500)},
              {3, blue3},
              {5, blue5}};
    // Four defenders on their goal line block every shooting lane; one
    // opponent on the wing (regions 19-20).
    s.yellow = {{0, Vec2(4400, 125)}, {1, Vec2(4400, -125)},
                {2, Vec2(4400, 375)}, {3, Vec2(4400, -375)},
                {4, r(20)},           {5, yellow5}};
    if (c < 2)
        s.ball = Vec2(0, 0);
    else if (c < 5)
        s.ball = blue5 + ahead; // kick-off, up the wing
    else if (c < 5.5)
        s.ball = along(c, {{5, r(19) + ahead}, {5.4, r(39) + ahead}}); // the cross
    else if (c < 6.5)
        s.ball = along(c, {{5.5, r(39) + ahead}, {5.8, Vec2(4600, 0)}}); // the shot, a goal
    else if (c < 8)
        s.ball = Vec2(0, 0);
    else if (c < 9.8)
        s.ball = yellow5 - ahead; // yellow's kick-off
    else
        s.ball = blue5 + ahead; // placed for the free play, then into the corner
    return s;
}

struct RefereeScript
{
    int command;
    bool goal; ///< blue scores when this command comes
};

RefereeScript refereeAt(double c)
{
    // STOP, PREPARE_KICKOFF_BLUE, NORMAL_START, STOP (goal), PREPARE_KICKOFF_YELLOW,
    // NORMAL_START, STOP, FORCE_START, STOP.
    static const std::pair<double, RefereeScript> script[] = {
        {0, {1, false}}, {1, {5, false}}, {2, {2, false}},  {6, {1, true}},  {7, {4, false}},
        {8, {2, false}}, {9, {1, false}}, {10, {3, false}}, {12, {1, false}}};
    RefereeScript now = script[0].second;
    for (const auto &[at, s] : script)
        if (c + 1e-9 >= at)
            now = s;
    return now;
}

/// Camera k of n sees vision x in its strip, 200 mm of overlap each side.
bool sees(int k, int n, double x)
{
    const double length = Field().length + 1200;
    const double lo = k == 0 ? -1e9 : -length / 2 + k * length / n - 200;
    const double hi = k == n - 1 ? 1e9 : -length / 2 + (k + 1) * length / n + 200;
    return x >= lo && x <= hi;
}

void writeCameras(ssl::LogWriter &log, const Scene &scene, double sign, int cameras,
                  std::uint32_t frame, double tUnix, std::int64_t ns)
{
    for (int k = 0; k < cameras; ++k) {
        std::vector<RobotSpot> blue;
        std::vector<RobotSpot> yellow;
        // The first camera that sees a robot is the surer one.
        auto view = [&](const std::vector<RobotSpot> &all, std::vector<RobotSpot> &out) {
            for (const RobotSpot &r : all) {
                const Vec2 p = r.position * sign;
                if (!sees(k, cameras, p.x()))
                    continue;
                const bool first = k == 0 || !sees(k - 1, cameras, p.x());
                out.push_back({r.id, first ? p : p + Vec2(3, 3), first ? 0.9f : 0.7f});
            }
        };
        view(scene.blue, blue);
        view(scene.yellow, yellow);
        std::vector<Vec2> balls;
        std::vector<float> confidence;
        const Vec2 ball = scene.ball * sign;
        if (sees(k, cameras, ball.x())) {
            const bool first = k == 0 || !sees(k - 1, cameras, ball.x());
            balls.push_back(first ? ball : ball + Vec2(4, 4));
            confidence.push_back(first ? 0.95f : 0.6f);
        }
        if (k == 0) { // a reflection the merger must not take for the ball
            balls.push_back(Vec2(-4000, -2500));
            confidence.push_back(0.2f);
        }
        log.write(ns + k * 100000, std::int32_t(ssl::LogMessageType::Vision2014),
                  visionPacket(k, frame, tUnix, balls, confidence, yellow, blue));
    }
}

} // namespace

QByteArray visionPacket(int camera, std::uint32_t frame, double tCapture,
                        const std::vector<Vec2> &balls, const std::vector<float> &ballConfidence,
                        const std::vector<RobotSpot> &yellow, const std::vector<RobotSpot> &blue)
{
    ssl::vision::WrapperPacket w;
    auto *d = w.mutable_detection();
    d->set_frame_number(frame);
    d->set_t_capture(tCapture);
    d->set_t_sent(tCapture + 0.001);
    d->set_camera_id(std::uint32_t(camera));
    for (std::size_t i = 0; i < balls.size(); ++i) {
        auto *b = d->add_balls();
        b->set_confidence(i < ballConfidence.size() ? ballConfidence[i] : 0.9f);
        b->set_x(float(balls[i].x()));
        b->set_y(float(balls[i].y()));
        b->set_pixel_x(0);
        b->set_pixel_y(0);
    }
    addRobots(yellow, d->mutable_robots_yellow());
    addRobots(blue, d->mutable_robots_blue());
    return serialized(w);
}

QByteArray geometryPacket(const Field &field)
{
    ssl::vision::WrapperPacket w;
    auto *g = w.mutable_geometry()->mutable_field();
    g->set_field_length(int(field.length));
    g->set_field_width(int(field.width));
    g->set_goal_width(int(field.goalWidth));
    g->set_goal_depth(int(field.goalDepth));
    g->set_boundary_width(300);
    g->set_penalty_area_depth(int(field.defenseDepth));
    g->set_penalty_area_width(int(field.defenseWidth));
    g->set_center_circle_radius(int(field.centerRadius));
    return serialized(w);
}

QByteArray refereePacket(int command, std::uint32_t counter, std::uint32_t yellowScore,
                         std::uint32_t blueScore, bool blueOnPositiveHalf,
                         std::uint64_t timestampUs)
{
    ssl::referee::Referee m;
    m.set_packet_timestamp(timestampUs);
    m.set_stage(ssl::referee::Referee::NORMAL_FIRST_HALF);
    m.set_command(ssl::referee::Referee::Command(command));
    m.set_command_counter(counter);
    m.set_command_timestamp(timestampUs);
    for (auto *team : {m.mutable_yellow(), m.mutable_blue()}) {
        team->set_red_cards(0);
        team->set_yellow_cards(0);
        team->set_timeouts(4);
        team->set_timeout_time(300000000);
        team->set_goalkeeper(0);
    }
    m.mutable_yellow()->set_name("Synthetic Yellow");
    m.mutable_yellow()->set_score(yellowScore);
    m.mutable_blue()->set_name("Synthetic Blue");
    m.mutable_blue()->set_score(blueScore);
    m.set_blue_team_on_positive_half(blueOnPositiveHalf);
    return serialized(m);
}

bool writeSyntheticGame(const QString &path, const GameOptions &o, QString *error)
{
    ssl::LogWriter log;
    if (!log.open(path)) {
        *error = QStringLiteral("cannot write %1").arg(path);
        return false;
    }
    const auto frames = std::int64_t(std::llround(o.seconds * o.rate));
    const int geometryEvery = int(std::lround(3 * o.rate));
    const int refereeEvery = std::max(1, int(std::lround(o.rate / 10)));
    int lastCommand = -1;
    int lastCycle = -1;
    std::uint32_t counter = 0;
    std::uint32_t blueScore = 0;
    for (std::int64_t i = 0; i < frames; ++i) {
        const double t = double(i) / o.rate;
        const auto cycle = int(std::floor(t / 13 + 1e-9));
        const double c = t - 13.0 * cycle;
        const std::int64_t ns = o.startNs + std::llround(t * 1e9);
        const bool blueOnPositive = cycle % 2 == 0;
        if (i % geometryEvery == 0)
            log.write(ns, std::int32_t(ssl::LogMessageType::Vision2014), geometryPacket(Field()));
        const RefereeScript ref = refereeAt(c);
        const bool changed = ref.command != lastCommand || cycle != lastCycle;
        if (changed) {
            ++counter;
            if (ref.goal)
                ++blueScore;
        }
        if (changed || i % refereeEvery == 0)
            log.write(ns, std::int32_t(ssl::LogMessageType::Referee2013),
                      refereePacket(ref.command, counter, 0, blueScore, blueOnPositive,
                                    std::uint64_t(ns / 1000)));
        lastCommand = ref.command;
        lastCycle = cycle;
        writeCameras(log, sceneAt(c), blueOnPositive ? -1.0 : 1.0, o.cameras, std::uint32_t(i),
                     double(ns) * 1e-9, ns + 50000);
    }
    if (o.index && !path.endsWith(u"gz"))
        log.writeIndex();
    if (!log.close()) {
        *error = QStringLiteral("cannot write %1").arg(path);
        return false;
    }
    return true;
}

} // namespace sc::loggen
