// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/episode/recorder.h"

#include "ssl/logwriter.h"
#include "ssl_referee.pb.h"
#include "ssl_vision_wrapper.pb.h"

#include <cmath>

namespace sc::sim {

namespace {

constexpr std::int64_t kStartNs = 1734000000LL * 1000000000LL; ///< the log clock's first time
constexpr std::int64_t kSecondNs = 1000000000LL;
constexpr std::int64_t kGeometryEveryNs = 3 * kSecondNs;
constexpr std::int64_t kRefereeEveryNs = kSecondNs / 10;
constexpr std::int64_t kStopNs = kSecondNs / 2; ///< STOP between episodes
constexpr int kStopFrames = 30;                 ///< frames shown during it

template <class Message> QByteArray serialized(const Message &m)
{
    const std::string s = m.SerializeAsString();
    return QByteArray(s.data(), qsizetype(s.size()));
}

void addRobots(const std::vector<BodyState> &robots,
               google::protobuf::RepeatedPtrField<ssl::vision::DetectionRobot> *out)
{
    for (const BodyState &r : robots) {
        auto *d = out->Add();
        d->set_confidence(1);
        d->set_robot_id(std::uint32_t(r.id));
        d->set_x(float(r.position.x()));
        d->set_y(float(r.position.y()));
        d->set_orientation(float(r.heading));
        d->set_pixel_x(0);
        d->set_pixel_y(0);
    }
}

} // namespace

Recorder::Recorder() = default;
Recorder::~Recorder() = default;

bool Recorder::open(const QString &path, const Field &field, QString *error)
{
    mLog = std::make_unique<ssl::LogWriter>();
    mPath = path;
    mField = field;
    mLastNs = kStartNs;
    if (!mLog->open(path)) {
        *error = QStringLiteral("%1: error: cannot write the log").arg(path);
        mLog.reset();
        return false;
    }
    writeGeometry(mLastNs);
    return true;
}

void Recorder::startEpisode()
{
    mStarting = true;
}

void Recorder::frame(const WorldView &view)
{
    if (mStarting) {
        // Before the first episode, half a second of STOP with its first
        // frame: a reader's world is complete before play starts.
        if (mFrame == 0)
            holdFrames(view);
        mEpisodeStartNs = mLastNs + kSecondNs / 60 - std::llround(view.time * 1e9);
        writeReferee(mEpisodeStartNs, ssl::referee::Referee::FORCE_START);
        mStarting = false;
    }
    const std::int64_t ns = mEpisodeStartNs + std::llround(view.time * 1e9);
    if (mLastGeometryNs < 0 || ns - mLastGeometryNs >= kGeometryEveryNs)
        writeGeometry(ns);
    if (ns - mLastRefereeNs >= kRefereeEveryNs)
        writeReferee(ns, mCommand);
    writeVision(ns, view);
    mLastView = view;
}

void Recorder::holdFrames(const WorldView &view)
{
    const std::int64_t from = mLastNs + kSecondNs / 60;
    writeReferee(from, ssl::referee::Referee::STOP);
    for (int i = 0; i < kStopFrames; ++i) {
        const std::int64_t ns = from + i * (kStopNs / kStopFrames);
        if (ns - mLastRefereeNs >= kRefereeEveryNs)
            writeReferee(ns, mCommand);
        writeVision(ns, view);
    }
}

void Recorder::endEpisode()
{
    holdFrames(mLastView);
}

bool Recorder::close(QString *error)
{
    if (mLog && mLog->close())
        return true;
    *error = QStringLiteral("%1: error: cannot write the log").arg(mPath);
    return false;
}

void Recorder::writeVision(std::int64_t ns, const WorldView &view)
{
    ssl::vision::WrapperPacket w;
    auto *d = w.mutable_detection();
    d->set_frame_number(mFrame++);
    d->set_t_capture(double(ns) * 1e-9);
    d->set_t_sent(double(ns) * 1e-9);
    d->set_camera_id(0);
    auto *b = d->add_balls();
    b->set_confidence(1);
    b->set_x(float(view.ball.x()));
    b->set_y(float(view.ball.y()));
    b->set_pixel_x(0);
    b->set_pixel_y(0);
    addRobots(view.ours, d->mutable_robots_blue());
    addRobots(view.theirs, d->mutable_robots_yellow());
    mLog->write(ns, std::int32_t(ssl::LogMessageType::Vision2014), serialized(w));
    mLastNs = ns;
}

void Recorder::writeGeometry(std::int64_t ns)
{
    ssl::vision::WrapperPacket w;
    auto *g = w.mutable_geometry()->mutable_field();
    g->set_field_length(int(mField.length));
    g->set_field_width(int(mField.width));
    g->set_goal_width(int(mField.goalWidth));
    g->set_goal_depth(int(mField.goalDepth));
    g->set_boundary_width(300);
    g->set_penalty_area_depth(int(mField.defenseDepth));
    g->set_penalty_area_width(int(mField.defenseWidth));
    g->set_center_circle_radius(int(mField.centerRadius));
    mLog->write(ns, std::int32_t(ssl::LogMessageType::Vision2014), serialized(w));
    mLastGeometryNs = ns;
}

void Recorder::writeReferee(std::int64_t ns, int command)
{
    if (command != mCommand)
        ++mCommandCounter;
    mCommand = command;
    ssl::referee::Referee m;
    const auto us = std::uint64_t(ns / 1000);
    m.set_packet_timestamp(us);
    m.set_stage(ssl::referee::Referee::NORMAL_FIRST_HALF);
    m.set_command(ssl::referee::Referee::Command(command));
    m.set_command_counter(mCommandCounter);
    m.set_command_timestamp(us);
    for (auto *team : {m.mutable_yellow(), m.mutable_blue()}) {
        team->set_red_cards(0);
        team->set_yellow_cards(0);
        team->set_timeouts(4);
        team->set_timeout_time(300000000);
        team->set_goalkeeper(0);
        team->set_score(0);
    }
    m.mutable_yellow()->set_name("Simulated opponents");
    m.mutable_blue()->set_name("Strategist & Coach");
    m.set_blue_team_on_positive_half(false); // blue attacks +x
    mLog->write(ns, std::int32_t(ssl::LogMessageType::Referee2013), serialized(m));
    mLastRefereeNs = ns;
}

} // namespace sc::sim
