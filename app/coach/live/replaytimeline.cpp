// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/live/replaytimeline.h"

namespace sc::cli {

QCommandLineOption everyFrameOption()
{
    return {QStringLiteral("every-frame"),
            QStringLiteral("A line for every merged frame (the applicable set frame by frame), "
                           "not only when the decision changes.")};
}

QString jsonString(const QString &text)
{
    QString s;
    s.reserve(text.size() + 2);
    s += u'"';
    for (const QChar c : text) {
        if (c == u'"' || c == u'\\') {
            s += u'\\';
            s += c;
        } else if (c.unicode() < 0x20) {
            s += QStringLiteral("\\u%1").arg(c.unicode(), 4, 16, QChar(u'0'));
        } else {
            s += c;
        }
    }
    s += u'"';
    return s;
}

QString jsonSeconds(double t)
{
    QString s = QString::number(t, 'f', 3);
    while (s.endsWith(u'0') && !s.endsWith(u".0"))
        s.chop(1);
    return s;
}

QString ReplayTimeline::planName(int plan) const
{
    return mPlanbase.plans[plan].name;
}

QString ReplayTimeline::details(const ssl::Frame &frame) const
{
    const ssl::LiveDecision &d = frame.decision;
    if (!mDetails || d.plan < 0)
        return {};
    QStringList binding;
    for (auto it = d.binding.cbegin(); it != d.binding.cend(); ++it)
        binding.append(QStringLiteral("%1: %2").arg(jsonString(it.key())).arg(it.value()));
    QStringList actions;
    for (const ssl::PlannedAction &a : d.actions) {
        QString target = QStringLiteral("null");
        if (a.target) {
            const Vec2 vision = frame.turn.toVision(*a.target);
            target =
                QStringLiteral("[%1, %2]")
                    .arg(QString::number(vision.x(), 'f', 0), QString::number(vision.y(), 'f', 0));
        }
        actions.append(QStringLiteral("{\"action\": %1, \"role\": %2, \"robot\": %3, "
                                      "\"target\": %4}")
                           .arg(jsonString(actionKindName(a.kind)), jsonString(a.role))
                           .arg(a.robot)
                           .arg(target));
    }
    return QStringLiteral(", \"variant\": %1, \"binding\": {%2}, \"actions\": [%3]")
        .arg(d.variant)
        .arg(binding.join(u", "), actions.join(u", "));
}

QString ReplayTimeline::ended(const ssl::LiveDecision &d) const
{
    if (!d.ended)
        return {};
    const PlayEnd &e = *d.ended;
    const QString outcome = Outcome::kindName(e.outcome.kind);
    const QString cause = playCauseName(e.cause);
    const QString why = PlayEnd::notLearnedName(e.notLearned);
    if (!mJson) {
        QString text = QStringLiteral("  ended: %1 %2 (%3)").arg(planName(e.plan), outcome, cause);
        if (e.outcome.step > 0)
            text += QStringLiteral(" step %1").arg(e.outcome.step);
        if (e.outcome.action > 0)
            text += QStringLiteral(" action %1").arg(e.outcome.action);
        return text + (e.learned() ? QStringLiteral(", learned")
                                   : QStringLiteral(", not learned: %1").arg(why));
    }
    QString json = QStringLiteral(", \"ended\": {\"plan\": %1, \"outcome\": %2, \"cause\": %3")
                       .arg(jsonString(planName(e.plan)), jsonString(outcome), jsonString(cause));
    if (e.outcome.step > 0)
        json += QStringLiteral(", \"step\": %1").arg(e.outcome.step);
    if (e.outcome.action > 0)
        json += QStringLiteral(", \"action\": %1").arg(e.outcome.action);
    json += QStringLiteral(", \"learned\": %1").arg(e.learned() ? u"true" : u"false");
    if (!e.learned())
        json += QStringLiteral(", \"why\": %1").arg(jsonString(why));
    return json + u'}';
}

void ReplayTimeline::frame(const ssl::Frame &frame)
{
    const ssl::LiveDecision &d = frame.decision;
    if (!mEveryFrame && mLast && !d.differsFrom(*mLast))
        return;
    mLast = d;
    const QString command = d.command ? ssl::RefereeState::commandName(*d.command) : QString();
    const QString carrier = d.ballCarrier ? QString::number(*d.ballCarrier) : QString();
    QStringList names;
    for (int p : d.applicable)
        names.append(mJson ? jsonString(planName(p)) : planName(p));
    if (!mJson) {
        mIo.out << jsonSeconds(frame.t) << "  " << (d.command ? command : QStringLiteral("-"))
                << "  carrier " << (d.ballCarrier ? carrier : QStringLiteral("none"))
                << "  applicable: "
                << (names.isEmpty() ? QStringLiteral("none") : names.join(u", ")) << "  plan: "
                << (d.plan >= 0 ? QStringLiteral("%1 step %2").arg(planName(d.plan)).arg(d.step)
                                : QStringLiteral("none"))
                << (d.shoot ? QStringLiteral("  shoot") : QString()) << ended(d) << '\n';
        return;
    }
    mIo.out << "{\"t\": " << jsonSeconds(frame.t)
            << ", \"command\": " << (d.command ? jsonString(command) : QStringLiteral("null"))
            << ", \"ballcarrier\": " << (d.ballCarrier ? carrier : QStringLiteral("null"))
            << ", \"applicable\": [" << names.join(u", ") << "], \"plan\": "
            << (d.plan >= 0 ? jsonString(planName(d.plan)) : QStringLiteral("null"))
            << ", \"step\": " << (d.plan >= 0 ? QString::number(d.step) : QStringLiteral("null"))
            << (d.shoot ? QStringLiteral(", \"shoot\": true") : QString()) << ended(d)
            << details(frame) << "}\n";
}

QString ReplayTimeline::causes(const ssl::PlanCounts &n) const
{
    QStringList parts;
    for (const auto &[cause, count] : n.causes)
        parts.append(mJson
                         ? QStringLiteral("%1: %2").arg(jsonString(playCauseName(cause))).arg(count)
                         : QStringLiteral("%1 %2").arg(playCauseName(cause)).arg(count));
    return parts.join(u", ");
}

void ReplayTimeline::summary(const ssl::Replay &replay)
{
    const ssl::ReplayCounts &c = replay.counts();
    const auto &counts = replay.liveCoach().counts();
    QStringList plans;
    for (int p = 0; p < int(counts.size()); ++p) {
        const ssl::PlanCounts &n = counts[p];
        if (n.applicable == 0 && n.picked == 0)
            continue;
        if (mJson)
            plans.append(QStringLiteral("%1: {\"applicable\": %2, \"picked\": %3, \"succeeded\": "
                                        "%4, \"failed\": %5, \"unlearned\": %6, \"causes\": {%7}}")
                             .arg(jsonString(planName(p)))
                             .arg(n.applicable)
                             .arg(n.picked)
                             .arg(n.succeeded)
                             .arg(n.failed)
                             .arg(n.unlearned)
                             .arg(causes(n)));
        else
            plans.append(
                QStringLiteral("  %1: applicable in %2 frames, picked %3, succeeded %4, "
                               "failed %5, not learned %6%7")
                    .arg(planName(p))
                    .arg(n.applicable)
                    .arg(n.picked)
                    .arg(n.succeeded)
                    .arg(n.failed)
                    .arg(n.unlearned)
                    .arg(n.causes.empty() ? QString() : QStringLiteral(" (%1)").arg(causes(n))));
    }
    if (!mJson) {
        mIo.out << "records " << c.records << ", vision " << c.visionFrames << ", referee "
                << c.referee << ", skipped " << c.skipped << ", bad " << c.bad << ", frames "
                << c.mergedFrames << '\n';
        for (const QString &line : plans)
            mIo.out << line << '\n';
        return;
    }
    mIo.out << "{\"summary\": {\"records\": " << c.records
            << ", \"vision_frames\": " << c.visionFrames << ", \"referee\": " << c.referee
            << ", \"skipped\": " << c.skipped << ", \"bad\": " << c.bad
            << ", \"frames\": " << c.mergedFrames << ", \"plans\": {" << plans.join(u", ")
            << "}}}\n";
}

} // namespace sc::cli
