// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Widget snapshots against golden pictures in tests/snapshots/. With
// SC_UPDATE_SNAPSHOTS=1 the golden is written instead (look at it, then
// commit it with the change that made it).

#include <QImage>
#include <QTest>

namespace sc::test {

// The whole window includes widget text from the system's fonts, so allow
// a little more than the renderer's own snapshots do.
inline constexpr int kChannelTolerance = 8;
inline constexpr double kDifferingShare = 0.01;

inline double differingShare(const QImage &actual, const QImage &golden)
{
    const QImage a = actual.convertToFormat(QImage::Format_RGB32);
    const QImage g = golden.convertToFormat(QImage::Format_RGB32);
    qsizetype differing = 0;
    for (int y = 0; y < g.height(); ++y) {
        const auto *pa = reinterpret_cast<const QRgb *>(a.constScanLine(y));
        const auto *pg = reinterpret_cast<const QRgb *>(g.constScanLine(y));
        for (int x = 0; x < g.width(); ++x)
            if (std::abs(qRed(pa[x]) - qRed(pg[x])) > kChannelTolerance ||
                std::abs(qGreen(pa[x]) - qGreen(pg[x])) > kChannelTolerance ||
                std::abs(qBlue(pa[x]) - qBlue(pg[x])) > kChannelTolerance)
                ++differing;
    }
    return double(differing) / double(std::max(1, g.width() * g.height()));
}

inline void compareWithGolden(const QImage &actual, const QString &name)
{
    const QString golden =
        QStringLiteral(SC_SOURCE_DIR "/tests/snapshots/") + name + QStringLiteral(".png");
    if (qEnvironmentVariableIsSet("SC_UPDATE_SNAPSHOTS")) {
        QVERIFY(actual.save(golden));
        QSKIP("golden written");
    }
    const QImage expected(golden);
    QVERIFY2(!expected.isNull(), qPrintable(golden));
    actual.save(name + QStringLiteral("-actual.png"));
    QCOMPARE(actual.size(), expected.size());
    const double share = differingShare(actual, expected);
    QVERIFY2(share <= kDifferingShare,
             qPrintable(QStringLiteral("%1 % of the pixels differ; see %2-actual.png")
                            .arg(share * 100, 0, 'f', 2)
                            .arg(name)));
}

} // namespace sc::test
