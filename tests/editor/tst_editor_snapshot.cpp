// SPDX-License-Identifier: GPL-3.0-or-later
// The main window with a plan open, compared with a golden picture: the
// board, the panels and the step strip as a coach sees them.
//
// After an intended change of the look: run with SC_UPDATE_SNAPSHOTS=1,
// look at tests/snapshots/editor-*.png and commit them with the change.
#include "editordriver.h"
#include "snapshotcompare.h"

#include "ui/editor/plan/planbasetree.h"

#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

using namespace sc;
using namespace sc::test;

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
