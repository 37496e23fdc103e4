// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/regionset.h"

namespace sc {

RegionSet RegionSet::all()
{
    RegionSet s;
    for (int r = 1; r <= kRegionCount; ++r)
        s.insert(r);
    return s;
}

RegionSet RegionSet::single(int region)
{
    RegionSet s;
    s.insert(region);
    return s;
}

void RegionSet::insert(int region)
{
    if (region < 1 || region > kRegionCount)
        return;
    const int bit = region - 1;
    mBits[bit >> 6] |= std::uint64_t(1) << (bit & 63);
}

void RegionSet::remove(int region)
{
    if (region < 1 || region > kRegionCount)
        return;
    const int bit = region - 1;
    mBits[bit >> 6] &= ~(std::uint64_t(1) << (bit & 63));
}

void RegionSet::toggle(int region)
{
    if (contains(region))
        remove(region);
    else
        insert(region);
}

std::vector<int> RegionSet::toList() const
{
    std::vector<int> out;
    out.reserve(count());
    for (int r = 1; r <= kRegionCount; ++r)
        if (contains(r))
            out.push_back(r);
    return out;
}

int RegionSet::first() const
{
    if (mBits[0])
        return std::countr_zero(mBits[0]) + 1;
    if (mBits[1])
        return std::countr_zero(mBits[1]) + 65;
    return 0;
}

static std::optional<int> parseRegionNumber(QStringView token, QString *error)
{
    bool ok = false;
    const int value = token.toInt(&ok);
    if (!ok) {
        if (error)
            *error = QStringLiteral("'%1' is not a region number").arg(token);
        return std::nullopt;
    }
    if (value < 1 || value > kRegionCount) {
        if (error)
            *error = QStringLiteral("region %1 is outside 1-%2").arg(value).arg(kRegionCount);
        return std::nullopt;
    }
    return value;
}

std::optional<RegionSet> RegionSet::parse(QStringView text, QString *error)
{
    RegionSet set;
    qsizetype i = 0;
    const qsizetype n = text.size();
    bool any = false;
    while (i < n) {
        while (i < n && (text[i].isSpace() || text[i] == u','))
            ++i;
        if (i >= n)
            break;
        qsizetype j = i;
        while (j < n && !text[j].isSpace() && text[j] != u',')
            ++j;
        const QStringView token = text.sliced(i, j - i);
        i = j;
        const qsizetype dash = token.indexOf(u'-', 1);
        if (dash > 0) {
            const auto lo = parseRegionNumber(token.first(dash), error);
            const auto hi = lo ? parseRegionNumber(token.sliced(dash + 1), error) : std::nullopt;
            if (!lo || !hi)
                return std::nullopt;
            if (*lo > *hi) {
                if (error)
                    *error = QStringLiteral("region run '%1' runs backwards").arg(token);
                return std::nullopt;
            }
            for (int r = *lo; r <= *hi; ++r)
                set.insert(r);
        } else {
            const auto r = parseRegionNumber(token, error);
            if (!r)
                return std::nullopt;
            set.insert(*r);
        }
        any = true;
    }
    if (!any) {
        if (error)
            *error = QStringLiteral("no regions given");
        return std::nullopt;
    }
    return set;
}

QString RegionSet::toString() const
{
    QString out;
    int r = 1;
    while (r <= kRegionCount) {
        if (!contains(r)) {
            ++r;
            continue;
        }
        // Extend the run to the end of this row at most.
        const int rowEnd = ((r - 1) / kColumns + 1) * kColumns;
        int end = r;
        while (end + 1 <= rowEnd && contains(end + 1))
            ++end;
        if (!out.isEmpty())
            out += u' ';
        if (end - r >= 2) {
            out += QString::number(r) + u'-' + QString::number(end);
        } else {
            out += QString::number(r);
            if (end > r)
                out += u' ' + QString::number(end);
        }
        r = end + 1;
    }
    return out;
}

} // namespace sc
