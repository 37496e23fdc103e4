// SPDX-License-Identifier: GPL-3.0-or-later
// The main window with a plan open, compared with a golden picture: the
// board, the panels and the step strip as a coach sees them.
//
// After an intended change of the look: run with SC_UPDATE_SNAPSHOTS=1,
// look at tests/snapshots/editor-*.png and commit them with the change.
#include "editordriver.h"

#include "ui/editor/planbasetree.h"

#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

using namespace sc;
using namespace sc::test;

namespace {

// The whole window includes widget text from the system's fonts, so allow
// a little more than the renderer's own snapshots do.
constexpr int kChannelTolerance = 8;
constexpr double kDifferingShare = 0.01;

double differingShare(const QImage &actual, const QImage &golden)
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

void compareWithGolden(const QImage &actual, const QString &name)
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

} // namespace

class TestEditorSnapshot : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void mainWindowWithPlanOpen();
};

void TestEditorSnapshot::initTestCase()
{
    // No remembered dock layout from an earlier run.
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
}

void TestEditorSnapshot::mainWindowWithPlanOpen()
{
    QTemporaryDir dir;
    MainWindow window(nullptr, dir.filePath(QStringLiteral("recovery")));
    window.resize(1400, 860);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.openFiles({QStringLiteral(SC_SOURCE_DIR "/planbases/paper-fig6.planbase.xml")}),
             1);
    window.documentManager()->setCurrentPath(ElementPath::ofStep(0, 1));
    QTRY_VERIFY(window.canvas()->scene().arrows.size() > 0);
    QCoreApplication::processEvents();
    // The board shows step 2 of plan A: the pass, with the dribble before it dimmed.
    const QImage frame = window.canvas()->grabFrame();
    QVERIFY(!frame.isNull());
    QCOMPARE(window.planbaseTree()->currentItem()->text(0), QStringLiteral("Step 2"));
    compareWithGolden(window.grab().toImage(), QStringLiteral("editor-main-window"));
}

QTEST_MAIN(TestEditorSnapshot)
#include "tst_editor_snapshot.moc"
