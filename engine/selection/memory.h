// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMap>
#include <QString>

#include <algorithm>
#include <cmath>

namespace sc {

/// Observed outcomes of one expert record.
///
/// Counts are doubles: whole numbers (exact up to 2^53, past kMaxCount)
/// unless forgetting (CoachOptions::discount < 1) has scaled them, which is
/// the only way a count becomes fractional. Without forgetting every count
/// stays a whole number and a memory is written exactly as format 1.
struct Record
{
    /// The largest count a memory holds (10^15, exact in a double): readers
    /// reject larger ones, learning stops counting there (countOne), so a
    /// count can never overflow and a memory always stays readable.
    static constexpr double kMaxCount = 1e15;
    /// Counts one more outcome, saturating at kMaxCount.
    static void countOne(double &count)
    {
        if (count < kMaxCount)
            count = std::min(count + 1, kMaxCount);
    }
    /// Forgetting: scales both counts by @p discount (1 leaves them as they are).
    void discount(double factor)
    {
        if (factor != 1) {
            success *= factor;
            failure *= factor;
        }
    }
    bool isWhole() const
    {
        return success == std::trunc(success) && failure == std::trunc(failure);
    }
    /// A count for people: "3", "1000000000000000", or two decimals ("0.75")
    /// for a fraction left by forgetting.
    static QString countText(double count)
    {
        if (count == std::trunc(count) && count <= kMaxCount)
            return QString::number(qint64(count));
        return QString::number(count, 'f', 2);
    }

    double success = 0;
    double failure = 0;
    bool operator==(const Record &) const = default;
};

/// The experts' tables, kept between games: expert name -> key -> record.
/// Ordered maps so that a written memory is stable and diffs well.
class CoachMemory
{
public:
    /// Format 1: whole counts, kind-wide keys only (docs/formats.md, "4. Coach memory"). Format 2
    /// adds context keys and fractional counts; writeMemory() uses it only
    /// when the memory holds one of them, so a format-1 memory round-trips
    /// byte for byte.
    static constexpr int kFormat = 1;
    static constexpr int kContextFormat = 2;

    Record record(const QString &expert, const QString &key) const;
    Record &recordRef(const QString &expert, const QString &key) { return mTables[expert][key]; }
    /// Drops a record, and its expert's table once it holds none.
    void removeRecord(const QString &expert, const QString &key);
    const QMap<QString, QMap<QString, Record>> &tables() const { return mTables; }
    /// The observations @p expert's table holds: its counts summed.
    double observations(const QString &expert) const;
    /// Calls @p f(Record &) on every record.
    template <typename F> void forEachRecord(F f)
    {
        for (auto &table : mTables)
            for (Record &record : table)
                f(record);
    }
    bool isEmpty() const { return mTables.isEmpty(); }
    void clear() { mTables.clear(); }

    bool operator==(const CoachMemory &) const = default;

private:
    QMap<QString, QMap<QString, Record>> mTables;
};

} // namespace sc
