// SPDX-License-Identifier: GPL-3.0-or-later
// SSL log reader, world model and live Coach on whatever bytes: every
// record read is bounded, every record is counted once, nothing crashes.
#include "fuzzcommon.h"

#include "ssl/livecoach.h"
#include "ssl/logreader.h"
#include "ssl/worldmodel.h"

using namespace sc;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ssl::LogReader reader;
    QString error;
    if (!reader.open(ssl::ByteSource::fromBytes(fuzz::bytes(data, size)), &error)) {
        fuzz::require(!error.isEmpty(), "a refused log says why");
        return 0;
    }
    static Coach coach(fuzz::fixedPlanbase());
    ssl::WorldModel world(ssl::TeamColor::Blue);
    world.vision().setFiltering(size % 2 == 1); // the filter on half the inputs
    ssl::LiveCoach live(coach, ssl::TeamColor::Blue);
    ssl::LogRecord record;
    std::int64_t good = 0;
    while (reader.next(record)) {
        ++good;
        fuzz::require(record.payload.size() <= ssl::logformat::kMaxPayload, "bounded record");
        ssl::WorldModel::Input in = ssl::WorldModel::Input::Nothing;
        if (record.type == int(ssl::LogMessageType::Referee2013))
            world.feedReferee(record.payload);
        else if (record.type == int(ssl::LogMessageType::Vision2014))
            in = world.feedVision(record.payload);
        else if (record.type == int(ssl::LogMessageType::Tracker2020))
            in = world.feedTracker(record.payload);
        if (in == ssl::WorldModel::Input::NewFrame) {
            const ssl::LiveDecision &d =
                live.update(double(good), world.situation(), world.referee());
            fuzz::require(d.plan < 0 || d.step >= 1, "a running plan has a step");
        }
    }
    fuzz::require(reader.records() == good + reader.bad(), "every record counted once");
    return 0;
}
