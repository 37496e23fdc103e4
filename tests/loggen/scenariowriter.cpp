// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenariowriter.h"

#include "ssl/logwriter.h"

#include <cmath>
#include <utility>

namespace sc::loggen {

namespace {

/// The x of the border between camera @p k - 1 and camera @p k.
double border(const Field &field, int k, int n)
{
    return -field.length / 2 + k * field.length / n;
}

} // namespace

ScenarioWriter::ScenarioWriter(Script script, const ScenarioOptions &options)
    : mScript(std::move(script)), mOptions(options), mRng(options.seed)
{
}

bool ScenarioWriter::sees(const Field &field, int k, int n, double x, bool overlap)
{
    const double o = overlap ? kOverlap : 0;
    const bool aboveLow = k == 0 || x >= border(field, k, n) - o;
    // Without an overlap the strips are half-open, so exactly one camera sees a point.
    const bool belowHigh =
        k == n - 1 || (overlap ? x <= border(field, k + 1, n) + o : x < border(field, k + 1, n));
    return aboveLow && belowHigh;
}

int ScenarioWriter::liveCameras(double t) const
{
    const int n = mScript.cameras;
    return t < mScript.halfUntil ? std::max(1, n / 2) : n;
}

Vec2 ScenarioWriter::seenAt(const Vec2 &p, int k)
{
    const VisionNoise &noise = mOptions.noise;
    const int n = mScript.cameras;
    Vec2 seen = p;
    if (noise.disagree > 0) {
        const double half = noise.disagree / 2;
        if (k > 0 && p.x() <= border(mScript.field, k, n) + kOverlap)
            seen.x() += half; // the camera on the +x side of a border
        else if (k < n - 1 && p.x() >= border(mScript.field, k + 1, n) - kOverlap)
            seen.x() -= half;
    }
    if (noise.jitter > 0) {
        seen.x() += (2 * mRng.uniform() - 1) * noise.jitter;
        seen.y() += (2 * mRng.uniform() - 1) * noise.jitter;
    }
    return seen;
}

std::vector<RobotSpot> ScenarioWriter::view(const std::vector<RobotSpot> &robots, int k)
{
    const bool overlap = mOptions.noise.disagree > 0;
    std::vector<RobotSpot> out;
    for (const RobotSpot &r : robots) {
        if (!sees(mScript.field, k, mScript.cameras, r.position.x(), overlap))
            continue;
        if (mOptions.noise.drop > 0 && mRng.uniform() < mOptions.noise.drop)
            continue;
        out.push_back({r.id, seenAt(r.position, k), r.confidence});
    }
    return out;
}

void ScenarioWriter::writeCameras(ssl::LogWriter &log, double t, std::uint32_t frame,
                                  std::int64_t ns)
{
    const Scene scene = mScript.scene(t);
    const bool ballMissing =
        mOptions.noise.ballMissing > 0 && mRng.uniform() < mOptions.noise.ballMissing;
    const bool overlap = mOptions.noise.disagree > 0;
    for (int k = 0; k < liveCameras(t); ++k) {
        const std::vector<RobotSpot> blue = view(scene.blue, k);
        const std::vector<RobotSpot> yellow = view(scene.yellow, k);
        std::vector<Vec2> balls;
        if (scene.ball && !ballMissing &&
            sees(mScript.field, k, mScript.cameras, scene.ball->x(), overlap))
            balls.push_back(seenAt(*scene.ball, k));
        const std::vector<float> confidence(balls.size(), 0.95f);
        // Every camera captures at the same moment; the packets arrive 0.1 ms apart.
        log.write(ns + 50000 + k * 100000, std::int32_t(ssl::LogMessageType::Vision2014),
                  visionPacket(k, frame, double(ns) * 1e-9, balls, confidence, yellow, blue));
    }
}

bool ScenarioWriter::write(const QString &path, QString *error)
{
    ssl::LogWriter log;
    if (!log.open(path)) {
        *error = QStringLiteral("cannot write %1").arg(path);
        return false;
    }
    const double rate = mOptions.rate;
    const auto frames = std::int64_t(std::llround(mScript.seconds * rate));
    const auto geometryEvery = std::max<std::int64_t>(1, std::llround(3 * rate));
    const auto firstGeometry = std::int64_t(std::ceil(mScript.geometryFrom * rate - 1e-9));
    const auto refereeEvery = std::max<std::int64_t>(1, std::llround(rate / 10));
    std::optional<RefereeCall> last;
    std::uint32_t counter = 0;
    for (std::int64_t i = 0; i < frames; ++i) {
        const double t = double(i) / rate;
        const std::int64_t ns = mOptions.startNs + std::llround(t * 1e9);
        if (i >= firstGeometry && (i - firstGeometry) % geometryEvery == 0)
            log.write(ns, std::int32_t(ssl::LogMessageType::Vision2014),
                      geometryPacket(mScript.field));
        const RefereeCall call = mScript.referee(t);
        const bool changed = !last || call.command != last->command ||
                             call.blueScore != last->blueScore ||
                             call.yellowScore != last->yellowScore;
        if (!last || call.command != last->command)
            ++counter;
        if (changed || i % refereeEvery == 0)
            log.write(ns, std::int32_t(ssl::LogMessageType::Referee2013),
                      refereePacket(call.command, counter, call.yellowScore, call.blueScore, false,
                                    std::uint64_t(ns / 1000)));
        last = call;
        writeCameras(log, t, std::uint32_t(i), ns);
    }
    if (!log.close()) {
        *error = QStringLiteral("cannot write %1").arg(path);
        return false;
    }
    return true;
}

} // namespace sc::loggen
