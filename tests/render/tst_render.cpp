// SPDX-License-Identifier: GPL-3.0-or-later
// The renderer's parts and its promises: view mapping, layout, the board
// at step k, scenes built from plans, and frames that are antialiased,
// deterministic and different where the scene differs.
#include "engine/execution/plantimeline.h"
#include "tests/tst_render_fixtures.h"
#include "ui/render/gl/bundledfont.h"
#include "ui/render/gl/offscreenrenderer.h"
#include "ui/render/paint/scenepainter.h"
#include "ui/render/paint/vectorpainter.h"
#include "ui/render/playbookwriter.h"
#include "ui/render/renderjobs.h"
#include "ui/render/scene/planscene.h"
#include "ui/render/scene/renderstyle.h"
#include "ui/render/scene/scenelayout.h"
#include "ui/render/scene/theme.h"
#include "ui/render/scene/viewtransform.h"

#include "engine/io/planbasereader.h"

#include <QPainter>

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

using namespace sc;

namespace {

/// Number of pixels that differ between two images of the same size.
qsizetype differingPixels(const QImage &a, const QImage &b)
{
    const QImage x = a.convertToFormat(QImage::Format_ARGB32);
    const QImage y = b.convertToFormat(QImage::Format_ARGB32);
    qsizetype n = 0;
    for (int row = 0; row < x.height(); ++row) {
        const auto *p = reinterpret_cast<const QRgb *>(x.constScanLine(row));
        const auto *q = reinterpret_cast<const QRgb *>(y.constScanLine(row));
        for (int col = 0; col < x.width(); ++col)
            n += p[col] != q[col];
    }
    return n;
}

QRgb pixelAtField(const QImage &image, const ViewTransform &view, const Vec2 &p)
{
    const QPointF v = view.fieldToView(p) * image.devicePixelRatio();
    return image.pixel(int(v.x()), int(v.y()));
}

} // namespace

class TestRender : public QObject
{
    Q_OBJECT
private slots:
    void viewTransformRoundTrip();
    void zoomKeepsAnchor();
    void fitShowsWholeField();
    void bundledFontIsUsed();
    void planSceneWholePlan();
    void longRoleNamesFitTheDisc();
    void planSceneStep();
    void planSceneWithSituation();
    void noteIsDrawnOnTheStepBoard();
    void playbookPrintsTheNoteUnderItsStep();
    void renderDrawsTheBoard();
    void renderIsDeterministic();
    void stepsGiveDifferentImages();
    void edgesAreAntialiased();
    void devicePixelRatioScales();
    void renderPlanImageErrors();
    void playbookPdf();
    void playbookPanels();
    void bundledPlaybookIsSmall();
    void printTheme();
    void vectorPaintingMatchesTheRenderer_data();
    void vectorPaintingMatchesTheRenderer();
};

void TestRender::viewTransformRoundTrip()
{
    const ViewTransform view(Vec2(120, -40), 0.1, QSizeF(800, 500));
    for (const Vec2 &p : {Vec2(0, 0), Vec2(-4500, 3000), Vec2(4500, -3000), Vec2(12.5, 7)}) {
        const Vec2 back = view.viewToField(view.fieldToView(p));
        QVERIFY((back - p).norm() < 1e-9);
    }
    // +y is up on screen: a point above the centre has a smaller view y.
    QVERIFY(view.fieldToView(Vec2(120, 1000)).y() < view.fieldToView(Vec2(120, 0)).y());
    QCOMPARE(view.fieldToView(Vec2(120, -40)), QPointF(400, 250));
}

void TestRender::zoomKeepsAnchor()
{
    const ViewTransform view(Vec2(0, 0), 0.1, QSizeF(800, 500));
    const QPointF cursor(610, 120);
    const Vec2 anchor = view.viewToField(cursor);
    const ViewTransform zoomed = view.zoomedAt(cursor, 2.5);
    QCOMPARE(zoomed.scale(), 0.25);
    QVERIFY((zoomed.viewToField(cursor) - anchor).norm() < 1e-9);
    const ViewTransform moved = zoomed.panned(QPointF(30, -20));
    QVERIFY((moved.fieldToView(anchor) - (cursor + QPointF(30, -20))).manhattanLength() < 1e-9);
}

void TestRender::fitShowsWholeField()
{
    FieldScene scene;
    scene.title = QStringLiteral("title");
    scene.legend.push_back({style::roleColor(0), QStringLiteral("A")});
    for (const QSizeF size : {QSizeF(1280, 800), QSizeF(400, 900), QSizeF(1600, 300)}) {
        const SceneLayout layout = SceneLayout::compute(scene, size);
        const ViewTransform view = fitSceneView(scene, size);
        QVERIFY(!layout.titleRect.isEmpty());
        QVERIFY(!layout.legendRect.isEmpty());
        const QRectF bounds = SceneLayout::fieldBounds(scene.field);
        const QPointF a = view.fieldToView(Vec2(bounds.left(), bounds.top()));
        const QPointF b = view.fieldToView(Vec2(bounds.right(), bounds.bottom()));
        const QRectF shown = QRectF(a, b).normalized();
        QVERIFY2(layout.fieldArea.adjusted(-0.01, -0.01, 0.01, 0.01).contains(shown),
                 qPrintable(QStringLiteral("size %1x%2").arg(size.width()).arg(size.height())));
    }
}

void TestRender::bundledFontIsUsed()
{
    const BundledFont &font = BundledFont::get(FontWeight::Regular);
    QVERIFY(font.isValid());
    QVERIFY(BundledFont::get(FontWeight::Bold).isValid());
    // DejaVu Sans's digits all advance 0.636 em: a fixed property of the
    // bundled file, whatever fonts the machine has.
    QCOMPARE(qRound(font.textWidth(u"1234567890", 100) * 10), 6362);
    QCOMPARE(BundledFont::familyName(), QStringLiteral("DejaVu Sans"));
}

// A role name longer than two letters stays inside its
// robot's disc: smaller, or abbreviated (the legend has the full name).
void TestRender::longRoleNamesFitTheDisc()
{
    const BundledFont &font = BundledFont::get(FontWeight::Bold);
    const double radius = 14, size = 14.7;
    for (const QString &name : {QStringLiteral("A"), QStringLiteral("B2"),
                                QStringLiteral("Striker"), QStringLiteral("LeftWing"),
                                QStringLiteral("Goalkeeper"), QStringLiteral("left wing back")}) {
        const scenepainter::DiscLabel label = scenepainter::fitDiscLabel(name, radius, size);
        QVERIFY2(font.textWidth(label.text, label.size) <= 2 * radius * 0.9,
                 qPrintable(name + QStringLiteral(" -> ") + label.text));
        QVERIFY2(label.size >= 6, qPrintable(name));
    }
    // Short names keep their size; long ones are abbreviated by initials.
    QCOMPARE(scenepainter::fitDiscLabel(QStringLiteral("A"), radius, size).size, size);
    QCOMPARE(scenepainter::fitDiscLabel(QStringLiteral("LeftWing"), radius, size).text,
             QStringLiteral("LW"));
    QCOMPARE(scenepainter::fitDiscLabel(QStringLiteral("Goalkeeper"), radius, size).text,
             QStringLiteral("Go"));
}

void TestRender::planSceneWholePlan()
{
    const Planbase pb = renderfixtures::planbase();
    const FieldScene scene = buildPlanScene(pb, 0, std::nullopt);
    QCOMPARE(scene.title, QStringLiteral("wing-pass"));
    QCOMPARE(scene.arrows.size(), std::size_t(4));
    QSet<QString> labels;
    for (const SceneArrow &a : scene.arrows) {
        labels.insert(a.label);
        QVERIFY(!a.dimmed && !a.highlighted);
    }
    QCOMPARE(labels,
             (QSet<QString>{QStringLiteral("1"), QStringLiteral("2"), QStringLiteral("3")}));
    QCOMPARE(scene.arrows[0].kind, ArrowKind::Dribble);
    QCOMPARE(scene.arrows[1].kind, ArrowKind::Move);
    QCOMPARE(scene.arrows[2].kind, ArrowKind::Pass);
    QCOMPARE(scene.arrows[3].kind, ArrowKind::Goalshot);
    // The variant's condition regions: A, B and the opponents' head count.
    QCOMPARE(scene.regions.size(), std::size_t(3));
    QCOMPARE(scene.regions[0].color, style::roleColor(0));
    QCOMPARE(scene.regions[1].color, style::roleColor(1));
    QVERIFY(scene.regions[2].dashedOutline);
    QCOMPARE(scene.corridors.size(), std::size_t(1));
    int roles = 0;
    for (const SceneRobot &r : scene.robots)
        roles += !r.ghost && !r.role.isEmpty();
    QCOMPARE(roles, 2);
    QVERIFY(scene.ball);
}

void TestRender::planSceneStep()
{
    const Planbase pb = renderfixtures::planbase();
    const FieldScene scene = buildPlanScene(pb, 0, 2);
    int highlighted = 0;
    for (const SceneArrow &a : scene.arrows) {
        QCOMPARE(a.highlighted, a.label == QStringLiteral("2"));
        QCOMPARE(a.dimmed, a.label != QStringLiteral("2"));
        highlighted += a.highlighted;
    }
    QCOMPARE(highlighted, 1);
    // Step 2's conditions: A in 34, B in 47; both stand there now.
    QCOMPARE(scene.regions.size(), std::size_t(2));
    QCOMPARE(scene.regions[0].regions, RegionSet::single(34));
    const Field f;
    for (const SceneRobot &r : scene.robots) {
        if (r.role == QStringLiteral("A")) {
            QVERIFY((r.position - f.regionCenter(34)).norm() < 1e-9);
            QVERIFY(r.ballCarrier);
        }
    }
    QVERIFY(scene.subtitle.contains(QStringLiteral("A passes to B")));
    // Out of range: the plain field.
    QVERIFY(buildPlanScene(pb, 0, 4).arrows.empty());
}

void TestRender::planSceneWithSituation()
{
    const Planbase pb = renderfixtures::planbase();
    const Situation st = renderfixtures::wingSituation();
    const Binding binding = renderfixtures::wingBinding();
    const FieldScene scene = buildPlanScene(pb, 0, std::nullopt, &st, &binding);
    int own = 0, opponents = 0;
    for (const SceneRobot &r : scene.robots) {
        if (r.ghost)
            continue;
        if (r.team == SceneTeam::Opponent) {
            ++opponents;
            continue;
        }
        ++own;
        if (r.id == 3) {
            QCOMPARE(r.role, QStringLiteral("A"));
            QVERIFY(r.ballCarrier);
        } else if (r.id == 5) {
            QCOMPARE(r.role, QStringLiteral("B"));
        } else {
            QVERIFY(r.role.isEmpty());
        }
    }
    QCOMPARE(own, 6);
    QCOMPARE(opponents, 6);
    // The pass leaves from robot 3's position, where the dribble took it.
    QVERIFY((scene.arrows[0].from - st.own[3].position).norm() < 1e-9);
    QCOMPARE(*scene.ball, *st.ball);
}

void TestRender::noteIsDrawnOnTheStepBoard()
{
    Planbase pb = renderfixtures::planbase();
    const QString note = QStringLiteral("B checks the far post, then calls for the ball");
    pb.plans[0].steps[1].note = note;
    QCOMPARE(buildPlanScene(pb, 0, 2).note, note);
    // Only the step the note belongs to shows it; the whole plan none.
    QVERIFY(buildPlanScene(pb, 0, 1).note.isEmpty());
    QVERIFY(buildPlanScene(pb, 0).note.isEmpty());

    OffscreenRenderer renderer;
    QVERIFY(renderer.isValid());
    const QSize size(640, 420);
    const QImage with = renderer.render(buildPlanScene(pb, 0, 2), size);
    pb.plans[0].steps[1].note.clear();
    const QImage without = renderer.render(buildPlanScene(pb, 0, 2), size);
    // The note box: in the top right quarter, paper coloured, and nowhere else.
    qsizetype paper = 0;
    qsizetype elsewhere = 0;
    for (int y = 0; y < size.height(); ++y)
        for (int x = 0; x < size.width(); ++x) {
            if (with.pixel(x, y) == without.pixel(x, y))
                continue;
            const bool corner = x >= size.width() / 2 && y < size.height() / 2;
            (corner ? paper : elsewhere) += 1;
        }
    QVERIFY2(paper > 2000, qPrintable(QString::number(paper)));
    QCOMPARE(elsewhere, 0);
}

void TestRender::playbookPrintsTheNoteUnderItsStep()
{
    // A one-step plan has no step board: only the text can show the note.
    Planbase pb = renderfixtures::planbase();
    pb.plans.resize(1);
    pb.plans[0].steps.resize(1);
    auto page = [&] {
        QImage image(QSize(595, 842), QImage::Format_RGB32);
        image.fill(Qt::white);
        QPainter painter(&image);
        PlaybookWriter(pb, Theme::Print).paintPage(painter, QRectF(0, 0, 595, 842), 2);
        return image;
    };
    const QImage without = page();
    pb.plans[0].steps[0].note = QStringLiteral("Dribble only if the full back has stepped up");
    QVERIFY(differingPixels(page(), without) > 200);
}

void TestRender::renderDrawsTheBoard()
{
    OffscreenRenderer renderer;
    QVERIFY2(renderer.isValid(), qPrintable(renderer.errorString()));
    const FieldScene scene = buildPlanScene(renderfixtures::planbase(), 0, std::nullopt);
    const QSize size(900, 600);
    const QImage image = renderer.render(scene, size);
    QCOMPARE(image.size(), size);
    QVERIFY(!image.hasAlphaChannel() || image.pixelColor(0, 0).alpha() == 255);
    const ViewTransform view = fitSceneView(scene, QSizeF(size));
    // Chalk on the halfway line, dark slate in an empty cell, the ball carrier's colour at A.
    const QColor line(pixelAtField(image, view, Vec2(0, -2200)));
    QVERIFY2(line.lightness() > 150, qPrintable(line.name()));
    const QColor slate(pixelAtField(image, view, Vec2(-4050, -2700)));
    QVERIFY2(slate.lightness() < 70, qPrintable(slate.name()));
    const QColor a(pixelAtField(image, view, Vec2(-1800, 750) + Vec2(-40, 40)));
    const QColor yellow = style::roleColor(0);
    QVERIFY2(std::abs(a.hue() - yellow.hue()) < 12 && a.saturation() > 120, qPrintable(a.name()));
}

void TestRender::renderIsDeterministic()
{
    const FieldScene scene = buildPlanScene(renderfixtures::planbase(), 1, 3, nullptr, nullptr, 0);
    QImage first;
    {
        OffscreenRenderer renderer;
        first = renderer.render(scene, QSize(800, 520)).copy();
    }
    OffscreenRenderer renderer;
    const QImage second = renderer.render(scene, QSize(800, 520));
    QCOMPARE(differingPixels(first, second), qsizetype(0));
    // And the same renderer again, with its board and glyphs cached.
    QCOMPARE(differingPixels(first, renderer.render(scene, QSize(800, 520))), qsizetype(0));
}

void TestRender::stepsGiveDifferentImages()
{
    OffscreenRenderer renderer;
    const Planbase pb = renderfixtures::planbase();
    const QSize size(640, 420);
    const QImage whole = renderer.render(buildPlanScene(pb, 0, std::nullopt), size).copy();
    const QImage step1 = renderer.render(buildPlanScene(pb, 0, 1), size).copy();
    const QImage step2 = renderer.render(buildPlanScene(pb, 0, 2), size).copy();
    const qsizetype total = qsizetype(size.width()) * size.height();
    QVERIFY(differingPixels(whole, step1) > total / 100);
    QVERIFY(differingPixels(step1, step2) > total / 100);
}

void TestRender::edgesAreAntialiased()
{
    // A robot's rim blends into the slate: between the disc's colour and
    // the background there are intermediate shades, not a hard step.
    FieldScene scene;
    scene.showGrid = false;
    scene.showRegionNumbers = false;
    SceneRobot robot;
    robot.position = Vec2(-2000, 1100);
    robot.color = QColor(255, 216, 77);
    scene.robots.push_back(robot);
    scene.robotRadius = 400;
    OffscreenRenderer renderer;
    const QSize size(600, 400);
    const QImage image = renderer.render(scene, size);
    const ViewTransform view = fitSceneView(scene, QSizeF(size));
    const QPointF c = view.fieldToView(robot.position);
    const double r = view.toView(scene.robotRadius);
    QSet<int> shades;
    for (double dx = r - 3; dx <= r + 3; dx += 1)
        shades.insert(QColor(image.pixel(int(c.x() + dx), int(c.y()))).lightness());
    QVERIFY2(shades.size() >= 4, "the rim has no intermediate shades");
}

void TestRender::devicePixelRatioScales()
{
    OffscreenRenderer renderer;
    const FieldScene scene = buildPlanScene(renderfixtures::planbase(), 0, std::nullopt);
    const QImage one = renderer.render(scene, QSize(400, 260), 1).copy();
    const QImage two = renderer.render(scene, QSize(400, 260), 2);
    QCOMPARE(two.size(), QSize(800, 520));
    QCOMPARE(two.devicePixelRatio(), 2.0);
    // Downscaled, the 2x frame is the 1x frame, only sharper.
    const QImage down = two.scaled(one.size(), Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    qint64 sum = 0;
    for (int y = 0; y < one.height(); ++y)
        for (int x = 0; x < one.width(); ++x)
            sum += std::abs(qGray(one.pixel(x, y)) - qGray(down.pixel(x, y)));
    const double mean = double(sum) / (one.width() * one.height());
    QVERIFY2(mean < 6, qPrintable(QString::number(mean)));
}

void TestRender::renderPlanImageErrors()
{
    const Planbase pb = renderfixtures::planbase();
    QString error;
    QVERIFY(renderPlanImage(pb, 7, std::nullopt, nullptr, QSize(400, 300), nullptr, 0, &error)
                .isNull());
    QVERIFY(error.contains(QStringLiteral("no plan")));
    QVERIFY(renderPlanImage(pb, 0, 9, nullptr, QSize(400, 300), nullptr, 0, &error).isNull());
    QVERIFY2(error.contains(QStringLiteral("out of range")), qPrintable(error));
    QVERIFY(!renderPlanImage(pb, 0, 3, nullptr, QSize(400, 300)).isNull());
}

void TestRender::playbookPdf()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("playbook.pdf"));
    QString error;
    QVERIFY2(writePlaybookPdf(renderfixtures::planbase(), path, &error), qPrintable(error));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray pdf = file.readAll();
    QVERIFY(pdf.startsWith("%PDF-"));
    // One page per plan, with the panels as images.
    const QRegularExpression page(QStringLiteral("/Type\\s*/Page[^s]"));
    // The title page with the index, then one page per plan, the boards
    // drawn as vectors: no image at all, and the text in the bundled font.
    QCOMPARE(QString::fromLatin1(pdf).count(page), 3);
    QCOMPARE(pdf.count("/Subtype /Image"), 0);
    QVERIFY(pdf.contains("DejaVuSans"));
    const QString missing = dir.filePath(QStringLiteral("missing/dir/playbook.pdf"));
    QVERIFY(!writePlaybookPdf(renderfixtures::planbase(), missing, &error));
    QVERIFY2(error.startsWith(missing + QStringLiteral(": error: ")), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("No such file or directory")), qPrintable(error));

    // Progress page by page, and a stop writes nothing at all.
    std::vector<std::pair<int, int>> seen;
    const QString stopped = dir.filePath(QStringLiteral("stopped.pdf"));
    QVERIFY(!writePlaybookPdf(renderfixtures::planbase(), stopped, &error, Theme::Print, nullptr,
                              [&seen](int page, int pages) {
                                  seen.emplace_back(page, pages);
                                  return page < 2;
                              }));
    QCOMPARE(seen, (std::vector<std::pair<int, int>>{{1, 3}, {2, 3}}));
    QVERIFY2(error.contains(QStringLiteral("cancelled")), qPrintable(error));
    QVERIFY(!QFileInfo::exists(stopped));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("playbook.pdf")});
}

void TestRender::playbookPanels()
{
    // Every variant's whole plan, then each step; a one-step plan has no
    // step board repeating its one board.
    Plan twoVariants = renderfixtures::planbase().plans[0];
    twoVariants.variants.push_back(twoVariants.variants.front());
    twoVariants.steps.resize(3, twoVariants.steps.front());
    const auto panels = PlaybookWriter::panels(twoVariants);
    QCOMPARE(panels.size(), std::size_t(2 + 3));
    QCOMPARE(panels[0].variant, 0);
    QCOMPARE(panels[1].variant, 1);
    QVERIFY(!panels[0].step && !panels[1].step);
    QCOMPARE(panels[2].step, std::optional<int>(1));
    QCOMPARE(panels[4].step, std::optional<int>(3));
    Plan oneStep = twoVariants;
    oneStep.variants.resize(1);
    oneStep.steps.resize(1);
    QCOMPARE(PlaybookWriter::panels(oneStep).size(), std::size_t(1));

    // The index pages come first, and the index names each plan's page.
    Planbase many;
    many.name = QStringLiteral("Many");
    many.plans.assign(60, oneStep);
    const PlaybookWriter writer(many, Theme::Print);
    QCOMPARE(writer.pageCount(), 2 + 60); // 56 index rows a page
    QCOMPARE(writer.pageOf(0), 3);
    QCOMPARE(writer.pageOf(59), 62);
}

void TestRender::bundledPlaybookIsSmall()
{
    // 47 plans in at most 3 MB, every board sharp at any zoom.
    const PlanbaseReadResult read =
        readPlanbaseFile(QStringLiteral(SC_SOURCE_DIR "/planbases/ssl-offense.planbase.xml"));
    QVERIFY(read.value);
    QCOMPARE(read.value->plans.size(), std::size_t(47));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("ssl-offense.pdf"));
    QString error;
    int pages = 0;
    QVERIFY2(writePlaybookPdf(*read.value, path, &error, Theme::Print, &pages), qPrintable(error));
    QCOMPARE(pages, 48);
    const qint64 size = QFileInfo(path).size();
    QVERIFY2(size > 100'000 && size <= 3'000'000, qPrintable(QString::number(size)));
}

void TestRender::printTheme()
{
    QCOMPARE(themed(Theme::Board, style::kSlate), style::kSlate);
    QCOMPARE(themed(Theme::Print, style::kSlate), QColor(Qt::white));
    const QColor ink = themed(Theme::Print, style::kChalk);
    QVERIFY(ink.lightnessF() < 0.2);
    QCOMPARE(themed(Theme::Print, style::kChalkDim).alpha(), style::kChalkDim.alpha());
    // Chalk colours turn dark and keep their hue.
    const QColor role = style::roleColor(0);
    const QColor printed = themed(Theme::Print, role);
    QVERIFY(printed.lightnessF() < role.lightnessF());
    QVERIFY(std::abs(printed.hslHueF() - role.hslHueF()) < 0.01);
    QCOMPARE(parseTheme(u"print"), std::optional<Theme>(Theme::Print));
    QCOMPARE(parseTheme(u"chalk"), std::nullopt);

    // A print PNG: white around the field, dark lines, the same layout.
    OffscreenRenderer renderer;
    QVERIFY(renderer.isValid());
    FieldScene scene = buildPlanScene(renderfixtures::planbase(), 0);
    const QImage board = renderer.render(scene, QSize(480, 320)).copy();
    scene.theme = Theme::Print;
    const QImage print = renderer.render(scene, QSize(480, 320)).copy();
    QCOMPARE(QColor(print.pixel(2, 2)), QColor(Qt::white));
    QCOMPARE(QColor(board.pixel(2, 2)), style::kSlate);
}

void TestRender::vectorPaintingMatchesTheRenderer_data()
{
    QTest::addColumn<int>("theme");
    QTest::addColumn<std::optional<int>>("step");
    QTest::newRow("board, whole plan") << int(Theme::Board) << std::optional<int>();
    QTest::newRow("print, step 2") << int(Theme::Print) << std::optional<int>(2);
    // Step 1 of the second fixture plan has a note: both painters draw its box.
    QTest::newRow("board, step 1 with a note") << int(Theme::Board) << std::optional<int>(-1);
}

void TestRender::vectorPaintingMatchesTheRenderer()
{
    // The playbook's vector boards are the renderer's boards: painted from
    // the same shape batches, they differ from the OpenGL frame only by
    // antialiasing and the chalk grain.
    QFETCH(int, theme);
    QFETCH(std::optional<int>, step);
    OffscreenRenderer renderer;
    QVERIFY(renderer.isValid());
    Planbase pb = renderfixtures::planbase();
    pb.plans[0].steps[0].note = QStringLiteral("A looks up before the dribble; B starts late");
    FieldScene scene = buildPlanScene(pb, 0, step == -1 ? std::optional<int>(1) : step);
    QCOMPARE(scene.note.isEmpty(), step != -1);
    scene.theme = Theme(theme);
    const QSize size(640, 420);
    const QImage gl = renderer.render(scene, size).convertToFormat(QImage::Format_RGB32);
    QImage vector(size, QImage::Format_RGB32);
    vector.fill(Qt::magenta); // shows through wherever the vector board left a gap
    {
        QPainter painter(&vector);
        vectorpainter::paint(painter, QRectF(QPointF(0, 0), QSizeF(size)), scene, QSizeF(size));
    }
    double sum = 0;
    qsizetype far = 0;
    for (int y = 0; y < size.height(); ++y)
        for (int x = 0; x < size.width(); ++x) {
            const QColor a = gl.pixelColor(x, y);
            const QColor b = vector.pixelColor(x, y);
            const int d = std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
                          std::abs(a.blue() - b.blue());
            sum += d;
            far += d > 200;
        }
    const double mean = sum / (size.width() * size.height());
    qInfo("mean difference %.2f of 765, %lld pixels far apart", mean, qlonglong(far));
    QVERIFY2(mean < 4, qPrintable(QString::number(mean)));
    QVERIFY2(far < size.width() * size.height() / 200, qPrintable(QString::number(far)));
}

QTEST_MAIN(TestRender)
#include "tst_render.moc"
