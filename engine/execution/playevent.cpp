// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/execution/playevent.h"

namespace sc {

QString playCauseName(PlayCause cause)
{
    switch (cause) {
    case PlayCause::Goal:
        return QStringLiteral("goal");
    case PlayCause::Completed:
        return QStringLiteral("completed");
    case PlayCause::Intercepted:
        return QStringLiteral("intercepted");
    case PlayCause::Saved:
        return QStringLiteral("saved");
    case PlayCause::Missed:
        return QStringLiteral("missed");
    case PlayCause::Out:
        return QStringLiteral("out");
    case PlayCause::Lost:
        return QStringLiteral("lost");
    case PlayCause::Violated:
        return QStringLiteral("violated");
    case PlayCause::Timeout:
        return QStringLiteral("timeout");
    case PlayCause::Stopped:
        return QStringLiteral("stopped");
    case PlayCause::Unchanged:
        return QStringLiteral("unchanged");
    case PlayCause::Vanished:
        return QStringLiteral("vanished");
    case PlayCause::RateLimit:
        return QStringLiteral("rate-limit");
    }
    return {};
}

bool isLearnedCause(PlayCause cause)
{
    return cause < PlayCause::Stopped;
}

} // namespace sc
