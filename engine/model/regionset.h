// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <bit>
#include <cstdint>
#include <optional>
#include <vector>

namespace sc {

/// The field is cut into 8 rows x 10 columns; regions are numbered 1..80,
/// row-major, region 1 top-left at the own goal line.
inline constexpr int kRows = 8;
inline constexpr int kColumns = 10;
inline constexpr int kRegionCount = kRows * kColumns;

/// A set of regions (1..80) as an 80-bit mask: membership, union and
/// counting are a few instructions, which the consistency check relies on.
class RegionSet
{
public:
    constexpr RegionSet() = default;

    static RegionSet all();
    static RegionSet single(int region);

    /// Parses "23 24 33", "23,24,33" and runs "58-60". On failure returns
    /// nullopt and, if @p error is given, says why.
    static std::optional<RegionSet> parse(QStringView text, QString *error = nullptr);

    bool contains(int region) const
    {
        if (region < 1 || region > kRegionCount)
            return false;
        const int bit = region - 1;
        return (mBits[bit >> 6] >> (bit & 63)) & 1u;
    }
    void insert(int region);
    void remove(int region);
    void toggle(int region);

    int count() const { return std::popcount(mBits[0]) + std::popcount(mBits[1]); }
    bool isEmpty() const { return (mBits[0] | mBits[1]) == 0; }
    std::vector<int> toList() const;
    /// Lowest region in the set, 0 if empty.
    int first() const;

    /// Canonical text: ascending, runs of three or more within one row
    /// written as "a-b", everything else separated by single spaces.
    QString toString() const;

    RegionSet operator|(const RegionSet &o) const
    {
        return {mBits[0] | o.mBits[0], mBits[1] | o.mBits[1]};
    }
    RegionSet operator&(const RegionSet &o) const
    {
        return {mBits[0] & o.mBits[0], mBits[1] & o.mBits[1]};
    }
    RegionSet &operator|=(const RegionSet &o) { return *this = *this | o; }
    bool intersects(const RegionSet &o) const { return !(*this & o).isEmpty(); }
    bool operator==(const RegionSet &) const = default;

private:
    constexpr RegionSet(std::uint64_t lo, std::uint64_t hi) : mBits{lo, hi} {}
    std::uint64_t mBits[2] = {0, 0};
};

} // namespace sc
