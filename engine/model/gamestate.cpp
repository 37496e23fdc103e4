// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/gamestate.h"

#include <QStringList>

#include <array>

namespace sc {

namespace {

constexpr std::array<QStringView, kGameStateCount> kNames{u"running",
                                                          u"kickoff-ours",
                                                          u"kickoff-theirs",
                                                          u"direct-free-ours",
                                                          u"direct-free-theirs",
                                                          u"indirect-free-ours",
                                                          u"indirect-free-theirs",
                                                          u"penalty-ours",
                                                          u"penalty-theirs"};

} // namespace

QString gameStateName(GameState state)
{
    return kNames[std::size_t(state)].toString();
}

std::optional<GameState> parseGameState(QStringView name)
{
    for (std::size_t i = 0; i < kNames.size(); ++i)
        if (kNames[i] == name)
            return GameState(i);
    return std::nullopt;
}

QString gameStateNames()
{
    QStringList names;
    for (QStringView n : kNames)
        names << n.toString();
    return names.join(QStringLiteral(", "));
}

QString GameStates::toString() const
{
    QStringList names;
    for (int i = 0; i < kGameStateCount; ++i)
        if (contains(GameState(i)))
            names << kNames[std::size_t(i)].toString();
    return names.join(u' ');
}

std::optional<GameStates> GameStates::parse(QStringView text, QString *bad)
{
    GameStates out;
    qsizetype i = 0;
    const auto separator = [](QChar c) { return c.isSpace() || c == u','; };
    while (i < text.size()) {
        while (i < text.size() && separator(text[i]))
            ++i;
        qsizetype end = i;
        while (end < text.size() && !separator(text[end]))
            ++end;
        if (end == i)
            break;
        const QStringView name = text.sliced(i, end - i);
        const std::optional<GameState> s = parseGameState(name);
        if (!s) {
            if (bad)
                *bad = name.toString();
            return std::nullopt;
        }
        out.insert(*s);
        i = end;
    }
    return out;
}

} // namespace sc
