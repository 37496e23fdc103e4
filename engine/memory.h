// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMap>
#include <QString>

namespace sc {

/// Observed outcomes of one expert record.
struct Record
{
    /// The largest count a memory holds (10^15, exact in a double): readers
    /// reject larger ones, learning stops counting there (countOne), so a
    /// count can never overflow and a memory always stays readable.
    static constexpr qint64 kMaxCount = 1'000'000'000'000'000;
    /// Counts one more outcome, saturating at kMaxCount.
    static void countOne(qint64 &count)
    {
        if (count < kMaxCount)
            ++count;
    }

    qint64 success = 0;
    qint64 failure = 0;
    bool operator==(const Record &) const = default;
};

/// The experts' tables, kept between games: expert name -> key -> record.
/// Ordered maps so that a written memory is stable and diffs well.
class CoachMemory
{
public:
    static constexpr int kFormat = 1;

    Record record(const QString &expert, const QString &key) const;
    Record &recordRef(const QString &expert, const QString &key) { return mTables[expert][key]; }
    const QMap<QString, QMap<QString, Record>> &tables() const { return mTables; }
    bool isEmpty() const { return mTables.isEmpty(); }
    void clear() { mTables.clear(); }

    bool operator==(const CoachMemory &) const = default;

private:
    QMap<QString, QMap<QString, Record>> mTables;
};

} // namespace sc
