// SPDX-License-Identifier: GPL-3.0-or-later
// The field canvas, driven through real events: it picks its GL target at
// run time (OSMesa under the offscreen platform; a QOpenGLWidget where a
// desktop has OpenGL 3.3), draws what OffscreenRenderer draws, maps the
// mouse to the field, zooms and pans, and hands the rest to the tool.
// Run by ctest under the offscreen platform and, where xvfb-run is found,
// once more on an X server with SC_CANVAS_EXPECT_GL=1.
#include "tests/tst_render_fixtures.h"
#include "ui/canvas/fieldcanvas.h"
#include "ui/render/gl/offscreenrenderer.h"
#include "ui/render/scene/planscene.h"
#include "ui/render/scene/scenelayout.h"

#include <QGuiApplication>
#include <QKeyEvent>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

using namespace sc;

namespace {

/// A tool that records what the canvas hands it.
class Recorder : public CanvasInputHandler
{
public:
    std::vector<CanvasMouseEvent> presses, moves, releases, doubleClicks;
    std::vector<int> keys;
    int left = 0;
    bool consumeKeys = true;

    void mousePressed(const CanvasMouseEvent &e) override { presses.push_back(e); }
    void mouseMoved(const CanvasMouseEvent &e) override { moves.push_back(e); }
    void mouseReleased(const CanvasMouseEvent &e) override { releases.push_back(e); }
    void mouseDoubleClicked(const CanvasMouseEvent &e) override { doubleClicks.push_back(e); }
    bool keyPressed(QKeyEvent *e) override
    {
        keys.push_back(e->key());
        return consumeKeys;
    }
    void hoverLeft() override { ++left; }
};

void wheel(QWidget *w, const QPointF &pos, int delta)
{
    QWheelEvent e(pos, w->mapToGlobal(pos), QPoint(), QPoint(0, delta), Qt::NoButton,
                  Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(w, &e);
}

int maxDifference(const QImage &a, const QImage &b)
{
    const QImage x = a.convertToFormat(QImage::Format_RGB32);
    const QImage y = b.convertToFormat(QImage::Format_RGB32);
    int d = 0;
    for (int row = 0; row < x.height(); ++row)
        for (int col = 0; col < x.width(); ++col) {
            const QRgb p = x.pixel(col, row), q = y.pixel(col, row);
            d = std::max({d, std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)),
                          std::abs(qBlue(p) - qBlue(q))});
        }
    return d;
}

} // namespace

class TestRenderCanvas : public QObject
{
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void choosesTargetAtRunTime();
    void drawsWhatTheRendererDraws();
    void mapsMouseToField();
    void wheelZoomsAroundCursor();
    void middleButtonPans();
    void toolGetsButtonsMovesAndKeys();
    void followsWindowUntilZoomed();

private:
    std::unique_ptr<FieldCanvas> mCanvas;
    FieldScene mScene;
};

void TestRenderCanvas::init()
{
    mScene = buildPlanScene(renderfixtures::planbase(), 0, 2);
    mCanvas = std::make_unique<FieldCanvas>();
    mCanvas->resize(820, 540);
    mCanvas->setScene(mScene);
    mCanvas->show();
    QVERIFY(QTest::qWaitForWindowExposed(mCanvas.get()));
}

void TestRenderCanvas::cleanup()
{
    mCanvas.reset();
}

void TestRenderCanvas::choosesTargetAtRunTime()
{
    const QString platform = QGuiApplication::platformName();
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal"))
        QVERIFY2(mCanvas->isUsingOsMesa(), qPrintable(platform));
    if (qEnvironmentVariableIsSet("SC_CANVAS_EXPECT_GL"))
        QVERIFY2(!mCanvas->isUsingOsMesa(), "a desktop with OpenGL 3.3 should get QOpenGLWidget");
    qInfo("platform %s: %s", qPrintable(platform),
          mCanvas->isUsingOsMesa() ? "OSMesa" : "QOpenGLWidget");
}

void TestRenderCanvas::drawsWhatTheRendererDraws()
{
    const QImage frame = mCanvas->grabFrame();
    const qreal dpr = mCanvas->devicePixelRatioF();
    QCOMPARE(frame.size(), mCanvas->size() * dpr);
    OffscreenRenderer renderer;
    const QImage expected = renderer.render(mScene, mCanvas->viewTransform(), dpr);
    // The same renderer behind both targets: identical through OSMesa, and
    // within rounding through a desktop context.
    const int d = maxDifference(frame, expected);
    qInfo("largest channel difference to OffscreenRenderer: %d", d);
    QVERIFY2(d <= (mCanvas->isUsingOsMesa() ? 0 : 8), qPrintable(QString::number(d)));
}

void TestRenderCanvas::mapsMouseToField()
{
    const Field f;
    for (const int region : {1, 10, 34, 47, 71, 80}) {
        const QPointF w = mCanvas->fieldToWidget(f.regionCenter(region));
        QVERIFY(mCanvas->rect().contains(w.toPoint()));
        QCOMPARE(mCanvas->regionAt(w), region);
        QVERIFY((mCanvas->widgetToField(w) - f.regionCenter(region)).norm() < 1e-6);
    }
    // Outside the field lines: no region.
    const QPointF behindGoal = mCanvas->fieldToWidget(Vec2(f.length / 2 + 150, 0));
    QCOMPARE(mCanvas->regionAt(behindGoal), 0);
    QCOMPARE(mCanvas->regionAt(QPointF(2, 2)), 0);
}

void TestRenderCanvas::wheelZoomsAroundCursor()
{
    QSignalSpy viewChanged(mCanvas.get(), &FieldCanvas::viewChanged);
    const QPointF cursor = mCanvas->fieldToWidget(Vec2(1200, -800));
    const double before = mCanvas->viewTransform().scale();
    wheel(mCanvas.get(), cursor, 120);
    QCOMPARE(viewChanged.count(), 1);
    QVERIFY(qAbs(mCanvas->viewTransform().scale() / before - 1.2) < 1e-9);
    QVERIFY((mCanvas->widgetToField(cursor) - Vec2(1200, -800)).norm() < 1e-6);
    wheel(mCanvas.get(), cursor, -240);
    QVERIFY(mCanvas->viewTransform().scale() < before);
    // Zoom is bounded: a hundred notches in does not run away.
    for (int i = 0; i < 100; ++i)
        wheel(mCanvas.get(), cursor, 120);
    QVERIFY(mCanvas->viewTransform().scale() <= before * 12.0001);
    // A zoomed frame is still drawn whole.
    QCOMPARE(mCanvas->grabFrame().size(), mCanvas->size() * mCanvas->devicePixelRatioF());
}

void TestRenderCanvas::middleButtonPans()
{
    Recorder tool;
    mCanvas->setInputHandler(&tool);
    const QPoint from(300, 260), to(380, 200);
    const Vec2 grabbed = mCanvas->widgetToField(from);
    QTest::mousePress(mCanvas.get(), Qt::MiddleButton, {}, from);
    QTest::mouseMove(mCanvas.get(), QPoint(340, 230));
    QTest::mouseMove(mCanvas.get(), to);
    QTest::mouseRelease(mCanvas.get(), Qt::MiddleButton, {}, to);
    // The field point grabbed follows the pointer, and the tool saw nothing.
    QVERIFY((mCanvas->fieldToWidget(grabbed) - QPointF(to)).manhattanLength() < 1e-6);
    QVERIFY(tool.presses.empty());
    QVERIFY(tool.releases.empty());
    mCanvas->setInputHandler(nullptr);
}

void TestRenderCanvas::toolGetsButtonsMovesAndKeys()
{
    Recorder tool;
    mCanvas->setInputHandler(&tool);
    QSignalSpy hovered(mCanvas.get(), &FieldCanvas::fieldHovered);
    const Field f;
    const QPoint at = mCanvas->fieldToWidget(f.regionCenter(34)).toPoint();
    QTest::mousePress(mCanvas.get(), Qt::LeftButton, Qt::ShiftModifier, at);
    QTest::mouseMove(mCanvas.get(), at + QPoint(6, 4));
    QTest::mouseRelease(mCanvas.get(), Qt::LeftButton, Qt::ShiftModifier, at + QPoint(6, 4));
    QTest::mouseClick(mCanvas.get(), Qt::RightButton, {}, at);
    QTest::mouseDClick(mCanvas.get(), Qt::LeftButton, {}, at);

    QVERIFY(tool.presses.size() >= 2);
    const CanvasMouseEvent &press = tool.presses.front();
    QCOMPARE(press.button, Qt::LeftButton);
    QCOMPARE(press.region, 34);
    QVERIFY(press.modifiers & Qt::ShiftModifier);
    QVERIFY((press.field - f.regionCenter(34)).norm() < 1 / mCanvas->viewTransform().scale());
    QCOMPARE(press.widgetPos, QPointF(at));
    QVERIFY(!tool.moves.empty());
    QVERIFY(tool.moves.front().buttons & Qt::LeftButton);
    QCOMPARE(tool.releases.front().button, Qt::LeftButton);
    QCOMPARE(tool.presses[1].button, Qt::RightButton);
    QCOMPARE(tool.doubleClicks.size(), std::size_t(1));
    QVERIFY(hovered.count() >= 1);
    QCOMPARE(hovered.first().at(1).toInt(), 34);

    // Keys go to the tool first; what it leaves, the canvas may use.
    const double fitted = mCanvas->viewTransform().scale();
    QTest::keyClick(mCanvas.get(), Qt::Key_Plus);
    QCOMPARE(tool.keys.back(), int(Qt::Key_Plus));
    QCOMPARE(mCanvas->viewTransform().scale(), fitted);
    tool.consumeKeys = false;
    QTest::keyClick(mCanvas.get(), Qt::Key_Plus);
    QVERIFY(mCanvas->viewTransform().scale() > fitted);
    mCanvas->setInputHandler(nullptr);
}

void TestRenderCanvas::followsWindowUntilZoomed()
{
    mCanvas->resize(600, 700);
    QCOMPARE(mCanvas->viewTransform(),
             fitSceneView(mScene, QSizeF(600, 700), mCanvas->devicePixelRatioF()));
    wheel(mCanvas.get(), QPointF(300, 350), 120);
    const double zoomed = mCanvas->viewTransform().scale();
    mCanvas->resize(900, 500);
    QCOMPARE(mCanvas->viewTransform().scale(), zoomed);
    mCanvas->fitToWindow();
    QCOMPARE(mCanvas->viewTransform(),
             fitSceneView(mScene, QSizeF(900, 500), mCanvas->devicePixelRatioF()));
    QCOMPARE(mCanvas->grabFrame().size(), QSize(900, 500) * mCanvas->devicePixelRatioF());
}

QTEST_MAIN(TestRenderCanvas)
#include "tst_render_canvas.moc"
