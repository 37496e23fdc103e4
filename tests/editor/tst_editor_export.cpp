// SPDX-License-Identifier: GPL-3.0-or-later
// A mirrored copy of a plan (Plan ▸ Mirror as new plan) and the
// exports from the File menu (a board image as PNG or SVG, the playbook as
// PDF with a progress dialog that cancels), each through the real window
// and its real dialogs.
#include "editordriver.h"
#include "engine/model/planmirror.h"

#include "ui/canvas/fieldcanvas.h"
#include "ui/editor/plan/planedit.h"
#include "ui/editor/shell/boardimagewriter.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QMenu>
#include <QProgressDialog>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTimer>
#include <QXmlStreamReader>

#include <cmath>

#include <functional>
#include <optional>

using namespace sc;
using namespace sc::test;

namespace {

/// Runs @p answer on the first visible widget of type T once the event
/// loop turns (a dialog's exec(), a progress dialog's setValue()); asks
/// again each turn until then. Tied to @p context (the test's window), so
/// that a poller never outlives its test.
template <class T> void whenShown(QObject *context, std::function<void(T *)> answer)
{
    QTimer::singleShot(0, context, [context, answer] {
        for (QWidget *w : QApplication::topLevelWidgets())
            if (auto *dialog = qobject_cast<T *>(w); dialog && dialog->isVisible()) {
                answer(dialog);
                return;
            }
        whenShown<T>(context, answer);
    });
}

/// Answers the next save-file dialog with @p path.
void answerFileDialog(QObject *context, const QString &path)
{
    whenShown<QFileDialog>(context, [path](QFileDialog *dialog) {
        dialog->selectFile(path);
        static_cast<QDialog *>(dialog)->accept();
    });
}

/// The Board image dialog's file, and its size unless the canvas's.
void fillBoardDialog(QDialog *dialog, const QString &file, std::optional<QSize> size)
{
    dialog->findChild<QLineEdit *>(QStringLiteral("boardImagePath"))->setText(file);
    dialog->findChild<QCheckBox *>(QStringLiteral("boardImageCanvasSize"))->setChecked(!size);
    if (size) {
        dialog->findChild<QSpinBox *>(QStringLiteral("boardImageWidth"))->setValue(size->width());
        dialog->findChild<QSpinBox *>(QStringLiteral("boardImageHeight"))->setValue(size->height());
    }
}

int pdfPageCount(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return -1;
    static const QRegularExpression page(QStringLiteral("/Type\\s*/Page[^s]"));
    return int(QString::fromLatin1(file.readAll()).count(page));
}

} // namespace

class TestEditorExport : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { showTestWindow(mDir, mWindow); }
    void cleanup() { closeTestWindow(mDir, mWindow); }
    void mirrorAsNewPlan();
    void mirrorAsNewIsOnTheTreeMenu();
    void boardImagePng();
    void boardImageSvg();
    void boardImageFollowsTheView();
    void playbookPdf();
    void playbookCancelWritesNothing();

private:
    /// Exports the board through the Board image dialog, filled in by @p fill.
    void exportBoard(const std::function<void(QDialog *)> &fill);
    QString path(const QString &name) const { return mDir->filePath(name); }

    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

// The copy is the engine's mirror of the plan under the other wing's name,
// right after the original, selected, and one undo step; in-place mirror stays.
void TestEditorExport::mirrorAsNewPlan()
{
    openBundledPlanbase(*mWindow, QStringLiteral("ssl-offense.planbase.xml"));
    EditorDriver d(mWindow.get());
    const Planbase before = d.document()->planbase();
    QCOMPARE(before.plans[0].name, QStringLiteral("left-wing-cross"));
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    d.trigger(QStringLiteral("mirrorPlanAsNewAction"));
    QCOMPARE(d.document()->planCount(), int(before.plans.size()) + 1);
    // "right-wing-cross" is taken (plan 2): made unique as Duplicate does.
    Plan expected = mirroredPlan(before.plans[0]);
    expected.name = QStringLiteral("right-wing-cross 2");
    QCOMPARE(d.document()->plan(1), expected);
    QCOMPARE(d.document()->plan(0), before.plans[0]);
    QCOMPARE(d.document()->plan(2), before.plans[1]);
    QCOMPARE(mWindow->documentManager()->currentPath().plan, 1);
    QCOMPARE(d.document()->undoStack()->count(), 1);
    QVERIFY(d.document()->undoStack()->text(0).contains(QStringLiteral("right-wing-cross 2")));

    // The copy mirrored as a copy again: the original's plan, the name back.
    d.trigger(QStringLiteral("mirrorPlanAsNewAction"));
    QCOMPARE(d.document()->plan(2).name, QStringLiteral("left-wing-cross 2"));
    QCOMPARE(d.document()->plan(2).steps, before.plans[0].steps);
    QCOMPARE(d.document()->plan(2).variants, before.plans[0].variants);

    d.document()->undoStack()->undo();
    d.document()->undoStack()->undo();
    QCOMPARE(d.document()->planbase(), before);

    // A name without a side word, and the in-place mirror (Ctrl+M) as before.
    openBundledPlanbase(*mWindow, QStringLiteral("paper-fig6.planbase.xml"));
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    d.trigger(QStringLiteral("mirrorPlanAsNewAction"));
    QCOMPARE(d.document()->plan(1).name, QStringLiteral("A (mirrored)"));
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    const Plan original = d.document()->plan(0);
    d.trigger(QStringLiteral("mirrorPlanAction"));
    QCOMPARE(d.document()->planCount(), 3);
    QCOMPARE(d.document()->plan(0).name, original.name);
    QCOMPARE(d.document()->plan(0).variants, d.document()->plan(1).variants);
}

void TestEditorExport::mirrorAsNewIsOnTheTreeMenu()
{
    auto *planActions = mWindow->findChild<PlanActions *>();
    QVERIFY(planActions);
    QMenu menu;
    planActions->populate(&menu);
    QVERIFY(menu.actions().contains(planActions->mirrorPlanAsNew()));
    QVERIFY(menu.actions().contains(planActions->mirrorPlan()));
}

void TestEditorExport::exportBoard(const std::function<void(QDialog *)> &fill)
{
    bool shown = false;
    whenShown<QDialog>(mWindow.get(), [&shown, fill](QDialog *dialog) {
        QCOMPARE(dialog->objectName(), QStringLiteral("boardImageDialog"));
        shown = true;
        fill(dialog);
        dialog->findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok)->click();
    });
    EditorDriver(mWindow.get()).trigger(QStringLiteral("exportBoardImageAction"));
    QVERIFY(shown);
}

// PNG at the canvas's size in the board's colours, then at a chosen size in print colours.
void TestEditorExport::boardImagePng()
{
    openBundledPlanbase(*mWindow, QStringLiteral("paper-fig6.planbase.xml"));
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    const QString board = path(QStringLiteral("board.png"));
    exportBoard([board](QDialog *dialog) { fillBoardDialog(dialog, board, std::nullopt); });
    const QImage slate(board);
    QVERIFY2(!slate.isNull(), qPrintable(board));
    QCOMPARE(slate.size(), mWindow->canvas()->size());

    const QString print = path(QStringLiteral("print.png"));
    exportBoard([print](QDialog *dialog) {
        fillBoardDialog(dialog, print, QSize(640, 400));
        auto *theme = dialog->findChild<QComboBox *>(QStringLiteral("boardImageTheme"));
        theme->setCurrentIndex(theme->findData(int(Theme::Print)));
    });
    const QImage paper(print);
    QCOMPARE(paper.size(), QSize(640, 400));
    // The corner is the board's surround: slate on screen, white on paper.
    QVERIFY(qGray(slate.pixel(2, 2)) < 100);
    QVERIFY(qGray(paper.pixel(2, 2)) > 200);
}

// SVG: vector drawing (paths) with the text of the board, at the chosen size.
void TestEditorExport::boardImageSvg()
{
    openBundledPlanbase(*mWindow, QStringLiteral("paper-fig6.planbase.xml"));
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    QCoreApplication::processEvents();
    const QString svg = path(QStringLiteral("board.svg"));
    exportBoard([svg](QDialog *dialog) { fillBoardDialog(dialog, svg, QSize(800, 500)); });
    QFile file(svg);
    QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(svg));
    QXmlStreamReader xml(&file);
    int paths = 0;
    int glyphs = 0;
    QString viewBox;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        if (xml.name() == u"svg")
            viewBox = xml.attributes().value(QStringLiteral("viewBox")).toString();
        if (xml.name() == u"path")
            ++paths;
        if (xml.name() == u"text" || xml.name() == u"tspan")
            ++glyphs;
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(viewBox, QStringLiteral("0 0 800 500"));
    // Field lines, region grid, robots and arrows are paths; the region
    // numbers and role names are text (or glyph outlines, more paths).
    QVERIFY2(paths > 20, qPrintable(QString::number(paths)));
    QVERIFY2(glyphs > 0 || paths > 200, qPrintable(QString::number(glyphs)));
}

// The current view, zoomed: the picture is the canvas's frame; unchecked,
// the whole board as before.
void TestEditorExport::boardImageFollowsTheView()
{
    openBundledPlanbase(*mWindow, QStringLiteral("paper-fig6.planbase.xml"));
    mWindow->documentManager()->setCurrentPath(ElementPath::ofPlan(0));
    FieldCanvas *canvas = mWindow->canvas();
    QCoreApplication::processEvents();
    const QString whole = path(QStringLiteral("whole.png"));
    exportBoard([whole](QDialog *dialog) { fillBoardDialog(dialog, whole, std::nullopt); });
    canvas->zoomAt(QPointF(canvas->width() * 0.7, canvas->height() * 0.4), 2.5);
    QCoreApplication::processEvents();
    const QString zoomed = path(QStringLiteral("zoomed.png"));
    exportBoard([zoomed](QDialog *dialog) {
        auto *view = dialog->findChild<QCheckBox *>(QStringLiteral("boardImageCanvasView"));
        QVERIFY(view && view->isChecked()); // the default: what the board shows
        fillBoardDialog(dialog, zoomed, std::nullopt);
    });
    const QString unzoomed = path(QStringLiteral("unzoomed.png"));
    exportBoard([unzoomed](QDialog *dialog) {
        dialog->findChild<QCheckBox *>(QStringLiteral("boardImageCanvasView"))->setChecked(false);
        fillBoardDialog(dialog, unzoomed, std::nullopt);
    });
    const QImage frame = canvas->grabFrame().convertToFormat(QImage::Format_RGB32);
    const QImage picture = QImage(zoomed).convertToFormat(QImage::Format_RGB32);
    QCOMPARE(picture.size(), frame.size());
    auto meanDifference = [](const QImage &a, const QImage &b) {
        double sum = 0;
        for (int y = 0; y < a.height(); ++y)
            for (int x = 0; x < a.width(); ++x) {
                const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
                sum += std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) +
                       std::abs(qBlue(p) - qBlue(q));
            }
        return sum / (a.width() * a.height());
    };
    const QImage full = QImage(whole).convertToFormat(QImage::Format_RGB32);
    QVERIFY2(meanDifference(picture, frame) < 3,
             qPrintable(QString::number(meanDifference(picture, frame))));
    QVERIFY2(meanDifference(picture, full) > 10,
             qPrintable(QString::number(meanDifference(picture, full))));
    QCOMPARE(QImage(unzoomed).convertToFormat(QImage::Format_RGB32), full);
    // At twice the size the same part of the field, twice as large.
    const ViewTransform view = canvas->viewTransform();
    const ViewTransform twice = viewForImage(view, (view.viewport() * 2).toSize());
    QVERIFY(std::abs(twice.scale() - 2 * view.scale()) < 1e-9 * view.scale());
    QVERIFY((twice.center() - view.center()).norm() < 1e-6);
}

// The playbook of the whole planbase: a title page and one page per plan.
void TestEditorExport::playbookPdf()
{
    openBundledPlanbase(*mWindow, QStringLiteral("paper-fig6.planbase.xml"));
    const QString pdf = path(QStringLiteral("paper.pdf"));
    int lastPage = 0;
    int pages = 0;
    whenShown<QProgressDialog>(mWindow.get(), [&](QProgressDialog *progress) {
        lastPage = progress->value();
        pages = progress->maximum();
    });
    answerFileDialog(mWindow.get(), pdf);
    EditorDriver(mWindow.get()).trigger(QStringLiteral("exportPlaybookAction"));
    QCOMPARE(pdfPageCount(pdf), 3);
    // The progress dialog was up while pages were drawn.
    QCOMPARE(pages, 3);
    QVERIFY(lastPage >= 1 && lastPage <= 3);
}

void TestEditorExport::playbookCancelWritesNothing()
{
    openBundledPlanbase(*mWindow, QStringLiteral("ssl-offense.planbase.xml"));
    const QString pdf = path(QStringLiteral("offense.pdf"));
    int cancelledAt = 0;
    answerFileDialog(mWindow.get(), pdf);
    whenShown<QProgressDialog>(mWindow.get(), [&cancelledAt](QProgressDialog *progress) {
        cancelledAt = progress->value();
        progress->findChild<QPushButton *>()->click();
    });
    EditorDriver(mWindow.get()).trigger(QStringLiteral("exportPlaybookAction"));
    QVERIFY(cancelledAt >= 1 && cancelledAt < 48);
    QVERIFY(!QFileInfo::exists(pdf));
    // Nor a temporary file of the atomic save.
    QCOMPARE(QDir(mDir->path()).entryList(QDir::Files), QStringList());
}

QTEST_MAIN(TestEditorExport)
#include "tst_editor_export.moc"
