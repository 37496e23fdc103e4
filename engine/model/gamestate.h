// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <cstdint>
#include <optional>

namespace sc {

/// What the referee lets happen, seen from our side: running play or one of
/// the set pieces. A plan applies in running play unless a `gamestate`
/// condition says otherwise (docs/formats.md).
enum class GameState : std::uint8_t
{
    Running,
    KickoffOurs,
    KickoffTheirs,
    DirectFreeOurs,
    DirectFreeTheirs,
    IndirectFreeOurs,
    IndirectFreeTheirs,
    PenaltyOurs,
    PenaltyTheirs
};

constexpr int kGameStateCount = 9;

/// "running", "kickoff-ours", "direct-free-theirs", ...
QString gameStateName(GameState state);
std::optional<GameState> parseGameState(QStringView name);
/// Every name, in enum order, comma separated: for diagnostics.
QString gameStateNames();

/// A set of game states, one bit per state.
class GameStates
{
public:
    constexpr GameStates() = default;
    static constexpr GameStates of(GameState s) { return GameStates(bitOf(s)); }
    static constexpr GameStates running() { return of(GameState::Running); }

    constexpr bool contains(GameState s) const { return mBits & bitOf(s); }
    constexpr bool isEmpty() const { return mBits == 0; }
    constexpr std::uint16_t bits() const { return mBits; }
    void insert(GameState s) { mBits |= bitOf(s); }
    GameStates &operator|=(GameStates o)
    {
        mBits |= o.mBits;
        return *this;
    }

    /// The names in enum order, separated by spaces (`is` of a condition).
    QString toString() const;
    /// Parses a list separated by white space or commas; on an unknown name
    /// returns nullopt and puts that name in @p bad.
    static std::optional<GameStates> parse(QStringView text, QString *bad = nullptr);

    bool operator==(const GameStates &) const = default;

private:
    constexpr explicit GameStates(std::uint16_t bits) : mBits(bits) {}
    static constexpr std::uint16_t bitOf(GameState s) { return std::uint16_t(1u << int(s)); }
    std::uint16_t mBits = 0;
};

} // namespace sc
