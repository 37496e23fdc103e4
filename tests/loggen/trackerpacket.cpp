// SPDX-License-Identifier: GPL-3.0-or-later
#include "trackerpacket.h"

#include "ssl_tracker.pb.h"

namespace sc::loggen {

namespace {

void addTracked(const std::vector<RobotSpot> &robots, ssl::tracker::Team team,
                ssl::tracker::TrackedFrame &frame)
{
    for (const RobotSpot &r : robots) {
        auto *t = frame.add_robots();
        t->mutable_robot_id()->set_id(std::uint32_t(r.id));
        t->mutable_robot_id()->set_team(team);
        t->mutable_pos()->set_x(float(r.position.x() / 1000));
        t->mutable_pos()->set_y(float(r.position.y() / 1000));
        t->set_orientation(0);
        t->set_visibility(r.confidence);
    }
}

} // namespace

QByteArray trackerPacket(const std::string &uuid, std::uint32_t frame, double timestamp,
                         const std::vector<Vec2> &balls, const std::vector<RobotSpot> &yellow,
                         const std::vector<RobotSpot> &blue)
{
    ssl::tracker::TrackerWrapperPacket w;
    w.set_uuid(uuid);
    w.set_source_name("sc-loggen");
    auto *f = w.mutable_tracked_frame();
    f->set_frame_number(frame);
    f->set_timestamp(timestamp);
    for (const Vec2 &b : balls) {
        auto *t = f->add_balls();
        t->mutable_pos()->set_x(float(b.x() / 1000));
        t->mutable_pos()->set_y(float(b.y() / 1000));
        t->mutable_pos()->set_z(0);
        t->set_visibility(1);
    }
    addTracked(yellow, ssl::tracker::YELLOW, *f);
    addTracked(blue, ssl::tracker::BLUE, *f);
    const std::string s = w.SerializeAsString();
    return QByteArray(s.data(), qsizetype(s.size()));
}

} // namespace sc::loggen
