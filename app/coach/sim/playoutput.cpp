// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/sim/playoutput.h"

#include "sim/episode/episodetally.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <map>

namespace sc::cli {

namespace {

/// s to the millisecond: the frames' times carry the steps' rounding.
double milliseconds(double seconds)
{
    return std::round(seconds * 1000) / 1000;
}

/// One JSON value, compact.
QString jsonText(const QJsonValue &v)
{
    QByteArray a = QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact);
    return QString::fromUtf8(a.mid(1, a.size() - 2));
}

/// A JSON object with its keys in the order given (QJsonObject sorts them).
QString orderedObject(const std::vector<std::pair<QString, QString>> &members)
{
    QStringList parts;
    for (const auto &[key, text] : members)
        parts << jsonText(key) + QStringLiteral(": ") + text;
    return u'{' + parts.join(QStringLiteral(", ")) + u'}';
}

QString outcomeName(const Outcome &o)
{
    return o.isSuccess() ? QStringLiteral("success") : QStringLiteral("failed");
}

} // namespace

void PlayOutput::episode(int number, const sim::PlayedEpisode &played) const
{
    const sim::EpisodeResult &r = played.result;
    const QString plan = mPlanbase.plans[std::size_t(played.plan)].name;
    const QString cause = playCauseName(r.end.cause);
    const double seconds = milliseconds(r.seconds);
    if (!mJson) {
        mIo.out << "episode " << number << ": " << plan << " (variant " << played.variant + 1
                << ") " << outcomeName(r.end.outcome) << ", " << cause << ", at step " << r.step
                << " action " << r.action << " after " << QString::number(seconds, 'f', 3) << " s";
        if (!r.end.learned())
            mIo.out << " (not learned: " << PlayEnd::notLearnedName(r.end.notLearned) << ')';
        mIo.out << '\n';
        return;
    }
    mIo.out << orderedObject({{QStringLiteral("episode"), QString::number(number)},
                              {QStringLiteral("plan"), jsonText(plan)},
                              {QStringLiteral("variant"), QString::number(played.variant + 1)},
                              {QStringLiteral("outcome"), jsonText(outcomeName(r.end.outcome))},
                              {QStringLiteral("cause"), jsonText(cause)},
                              {QStringLiteral("step"), QString::number(r.step)},
                              {QStringLiteral("action"), QString::number(r.action)},
                              {QStringLiteral("seconds"), jsonText(seconds)}})
            << '\n';
}

void PlayOutput::summary(const std::vector<sim::PlayedEpisode> &played, double wallSeconds) const
{
    double game = 0;
    for (const sim::PlayedEpisode &p : played)
        game += p.result.seconds;
    game = milliseconds(game);
    wallSeconds = milliseconds(wallSeconds);
    const std::map<int, sim::PlanTally> plans = sim::tallyEpisodes(played); // planbase order
    if (mJson) {
        std::vector<std::pair<QString, QString>> members;
        for (const auto &[plan, t] : plans) {
            std::vector<std::pair<QString, QString>> causes;
            for (const auto &[cause, n] : t.causes)
                causes.emplace_back(cause, QString::number(n));
            members.emplace_back(
                mPlanbase.plans[std::size_t(plan)].name,
                orderedObject({{QStringLiteral("picked"), QString::number(t.picked)},
                               {QStringLiteral("succeeded"), QString::number(t.succeeded)},
                               {QStringLiteral("causes"), orderedObject(causes)}}));
        }
        const QString summary =
            orderedObject({{QStringLiteral("episodes"), QString::number(played.size())},
                           {QStringLiteral("game_seconds"), jsonText(game)},
                           {QStringLiteral("wall_seconds"), jsonText(wallSeconds)},
                           {QStringLiteral("plans"), orderedObject(members)}});
        mIo.out << orderedObject({{QStringLiteral("summary"), summary}}) << '\n';
        return;
    }
    mIo.out << '\n'
            << played.size() << " episodes, " << QString::number(game, 'f', 3)
            << " s of game time in " << QString::number(wallSeconds, 'f', 3) << " s\n";
    for (const auto &[plan, t] : plans) {
        QStringList causes;
        for (const auto &[cause, n] : t.causes)
            causes << QStringLiteral("%1 %2").arg(cause).arg(n);
        mIo.out << mPlanbase.plans[std::size_t(plan)].name << ": picked " << t.picked
                << ", succeeded " << t.succeeded << " (" << causes.join(QStringLiteral(", "))
                << ")\n";
    }
}

} // namespace sc::cli
