// SPDX-License-Identifier: GPL-3.0-or-later
// Snapshot tests: a fixed set of plans, steps, situations and sizes is drawn
// through OSMesa and compared pixel by pixel with the goldens in
// tests/snapshots/. A frame passes when no channel differs by more than
// kChannelTolerance, or when the pixels that do are fewer than
// kDifferingShare of the frame and none is off by more than kMaxDifference
// (llvmpipe may round an edge differently on another CPU). On failure the
// test reports the largest channel difference and the share of differing
// pixels and writes NAME-actual.png and NAME-diff.png next to itself.
//
// Regenerate the goldens after an intended change of the look:
//     cmake --build build --target update-render-snapshots
// (runs this test with SC_UPDATE_SNAPSHOTS=1), then look at the new PNGs
// before committing them.
#include "tests/tst_render_fixtures.h"
#include "ui/render/gl/offscreenrenderer.h"
#include "ui/render/scene/planscene.h"
#include "ui/render/scene/renderstyle.h"

#include <QCoreApplication>
#include <QDir>
#include <QTest>

#include <memory>

using namespace sc;

namespace {

constexpr int kChannelTolerance = 2;
constexpr int kMaxDifference = 96;
constexpr double kDifferingShare = 0.002;

struct Comparison
{
    int maxDifference = 0;
    qsizetype differing = 0; ///< pixels with a channel off by more than the tolerance
    double share = 0;
    QImage diff; ///< differing pixels in red over a dimmed copy of the golden
};

Comparison compare(const QImage &actual, const QImage &golden)
{
    Comparison c;
    const QImage a = actual.convertToFormat(QImage::Format_ARGB32);
    const QImage g = golden.convertToFormat(QImage::Format_ARGB32);
    c.diff = QImage(g.size(), QImage::Format_ARGB32);
    for (int y = 0; y < g.height(); ++y) {
        const auto *pa = reinterpret_cast<const QRgb *>(a.constScanLine(y));
        const auto *pg = reinterpret_cast<const QRgb *>(g.constScanLine(y));
        auto *pd = reinterpret_cast<QRgb *>(c.diff.scanLine(y));
        for (int x = 0; x < g.width(); ++x) {
            const int d = std::max(
                {std::abs(qRed(pa[x]) - qRed(pg[x])), std::abs(qGreen(pa[x]) - qGreen(pg[x])),
                 std::abs(qBlue(pa[x]) - qBlue(pg[x])), std::abs(qAlpha(pa[x]) - qAlpha(pg[x]))});
            c.maxDifference = std::max(c.maxDifference, d);
            const int grey = qGray(pg[x]) / 3;
            if (d > kChannelTolerance) {
                ++c.differing;
                pd[x] = qRgb(255, grey, grey);
            } else {
                pd[x] = qRgb(grey, grey, grey);
            }
        }
    }
    c.share = double(c.differing) / double(std::max(1, g.width() * g.height()));
    return c;
}

/// A scene with every kind of overlay the plan scenes do not use: a
/// heatmap with its legend, selection, hover and a rubber band.
FieldScene heatmapScene()
{
    FieldScene scene;
    scene.title = QStringLiteral("Pass success by region");
    scene.subtitle = QStringLiteral("heatmap layer with selection and hover");
    SceneHeatmap heat;
    for (int r = 1; r <= kRegionCount; ++r) {
        const double col = regionColumn(r), row = regionRow(r);
        heat.values[std::size_t(r - 1)] = 0.1 + 0.08 * col - 0.02 * std::abs(row - 3.5);
    }
    heat.min = 0;
    heat.max = 0.9;
    heat.title = QStringLiteral("success rate");
    scene.heatmap = heat;
    const Field f;
    SceneRobot a;
    a.position = f.regionCenter(34);
    a.role = QStringLiteral("A");
    a.color = style::roleColor(0);
    a.selected = true;
    a.ballCarrier = true;
    SceneRobot b;
    b.position = f.regionCenter(48);
    b.role = QStringLiteral("B");
    b.color = style::roleColor(1);
    b.hovered = true;
    SceneRobot opp;
    opp.team = SceneTeam::Opponent;
    opp.id = 4;
    opp.position = f.regionCenter(47) + Vec2(120, 200);
    scene.robots = {a, b, opp};
    scene.ball = f.regionCenter(34) + Vec2(170, 0);
    SceneArrow pass;
    pass.kind = ArrowKind::Pass;
    pass.from = a.position;
    pass.to = b.position;
    pass.label = QStringLiteral("1");
    pass.color = a.color;
    pass.hovered = true;
    scene.arrows = {pass};
    scene.hoverCell = 57;
    scene.rubberBand = SceneRect{Vec2(-2600, -900), Vec2(-800, -2600)};
    scene.legend = {{a.color, QStringLiteral("A"), false}, {b.color, QStringLiteral("B"), false}};
    return scene;
}

QString snapshotDir()
{
    return QStringLiteral(SC_SOURCE_DIR "/tests/snapshots");
}

} // namespace

class TestRenderSnapshot : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { mRenderer = std::make_unique<OffscreenRenderer>(); }
    void cleanupTestCase() { mRenderer.reset(); }
    void snapshot_data();
    void snapshot();

private:
    std::unique_ptr<OffscreenRenderer> mRenderer; ///< one context for all rows
};

void TestRenderSnapshot::snapshot_data()
{
    QTest::addColumn<FieldScene>("scene");
    QTest::addColumn<QSize>("size");
    QTest::addColumn<double>("dpr");

    const Planbase pb = renderfixtures::planbase();
    const Situation situation = renderfixtures::wingSituation();
    const Binding binding = renderfixtures::wingBinding();
    auto row = [](const char *name, const FieldScene &scene, QSize size, double dpr = 1) {
        QTest::newRow(name) << scene << size << dpr;
    };
    row("wing-pass-whole", buildPlanScene(pb, 0, std::nullopt), QSize(960, 600));
    row("wing-pass-step1", buildPlanScene(pb, 0, 1), QSize(960, 600));
    row("wing-pass-step2", buildPlanScene(pb, 0, 2), QSize(960, 600));
    row("wing-pass-step3-small", buildPlanScene(pb, 0, 3), QSize(480, 320));
    row("wing-pass-situation", buildPlanScene(pb, 0, std::nullopt, &situation, &binding),
        QSize(1024, 640));
    row("wing-pass-situation-step3", buildPlanScene(pb, 0, 3, &situation, &binding),
        QSize(800, 500));
    row("overload-whole", buildPlanScene(pb, 1, std::nullopt), QSize(1280, 800));
    row("overload-step4-hidpi", buildPlanScene(pb, 1, 4), QSize(640, 400), 2.0);
    row("overload-variant2-situation", buildPlanScene(pb, 1, std::nullopt, &situation, nullptr, 1),
        QSize(900, 700));
    FieldScene bare;
    bare.showGrid = false;
    bare.showRegionNumbers = false;
    row("bare-field", bare, QSize(600, 400));
    row("heatmap-overlays", heatmapScene(), QSize(960, 640));
}

void TestRenderSnapshot::snapshot()
{
    QFETCH(FieldScene, scene);
    QFETCH(QSize, size);
    QFETCH(double, dpr);
    QVERIFY2(mRenderer->isValid(), qPrintable(mRenderer->errorString()));
    const QImage actual = mRenderer->render(scene, size, dpr).copy();
    QCOMPARE(actual.size(), size * dpr);

    const QString name = QString::fromLatin1(QTest::currentDataTag());
    const QString golden = snapshotDir() + QLatin1Char('/') + name + QStringLiteral(".png");
    if (qEnvironmentVariableIsSet("SC_UPDATE_SNAPSHOTS")) {
        QVERIFY(QDir().mkpath(snapshotDir()));
        QImage out = actual;
        out.setDotsPerMeterX(3780); // fixed metadata: the PNG bytes do not depend on the run
        out.setDotsPerMeterY(3780);
        QVERIFY(out.convertToFormat(QImage::Format_RGB32).save(golden));
        qInfo("updated %s", qPrintable(golden));
        return;
    }
    const QImage expected(golden);
    QVERIFY2(!expected.isNull(),
             qPrintable(QStringLiteral("missing golden %1; run the update-render-snapshots target")
                            .arg(golden)));
    QCOMPARE(actual.size(), expected.size());
    const Comparison c = compare(actual, expected);
    const bool same =
        c.differing == 0 || (c.share <= kDifferingShare && c.maxDifference <= kMaxDifference);
    if (!same) {
        const QString dir = QCoreApplication::applicationDirPath();
        actual.save(dir + QLatin1Char('/') + name + QStringLiteral("-actual.png"));
        c.diff.save(dir + QLatin1Char('/') + name + QStringLiteral("-diff.png"));
    }
    QVERIFY2(same, qPrintable(QStringLiteral("largest channel difference %1, %2% of the pixels "
                                             "differ (%3); see %4-diff.png")
                                  .arg(c.maxDifference)
                                  .arg(c.share * 100, 0, 'f', 3)
                                  .arg(c.differing)
                                  .arg(name)));
    if (c.differing)
        qInfo("%s: largest channel difference %d, %.3f%% of the pixels differ", qPrintable(name),
              c.maxDifference, c.share * 100);
}

QTEST_MAIN(TestRenderSnapshot)
#include "tst_render_snapshot.moc"
