// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/sim/playargs.h"

#include "app/coach/inputs.h"

#include <cmath>

namespace sc::cli {

void PlayOptionSet::addTo(QCommandLineParser &parser, SessionOptions &session) const
{
    for (const auto &o : {opponent, plan, policy, episodes, seed})
        parser.addOption(o);
    session.addMemoryOptions(parser, SessionOptions::Coaching::Adaptive);
    for (const auto &o : {learn, record, stepTimeout, session.json})
        parser.addOption(o);
}

namespace {

QString readNumbers(const QCommandLineParser &parser, const PlayOptionSet &o, PlayArgs &args)
{
    QString error =
        readEpisodesAndSeed(parser, o.episodes, o.seed, 10'000'000, args.episodes, args.seed);
    if (!error.isEmpty())
        return error;
    if (parser.isSet(o.stepTimeout)) {
        bool ok = false;
        const double v = parser.value(o.stepTimeout).toDouble(&ok);
        if (!ok || !std::isfinite(v) || v <= 0 || v > 3600)
            return QStringLiteral("--step-timeout takes seconds (0 < S <= 3600), not '%1'")
                .arg(parser.value(o.stepTimeout));
        args.stepTimeout = v;
    }
    return {};
}

} // namespace

QString PlayOptionSet::read(const QCommandLineParser &parser, SessionOptions &session,
                            PlayArgs &args) const
{
    if (QString error = readNumbers(parser, *this, args); !error.isEmpty())
        return error;
    if (parser.isSet(policy)) {
        const auto p = parsePolicy(parser.value(policy));
        if (!p || (*p != SimulationPolicy::Coach && *p != SimulationPolicy::Uniform))
            return QStringLiteral("--policy takes coach or uniform, not '%1'")
                .arg(parser.value(policy));
        args.policy = *p;
    }
    args.learn = parser.isSet(learn);
    if (args.learn && !parser.isSet(session.memory))
        return QStringLiteral("--learn needs --memory");
    if (args.learn && args.policy != SimulationPolicy::Coach)
        return QStringLiteral("--learn needs the coach policy");
    args.opponent = parser.value(opponent);
    args.plan = parser.value(plan);
    args.record = parser.value(record);
    args.json = session.isJson(parser);
    return session.readCoachOptions(parser);
}

} // namespace sc::cli
