// SPDX-License-Identifier: GPL-3.0-or-later
// Unsaved work survives a crash: the recovery file is written while the
// coach edits, and a later editor offers it back.
#include "editordriver.h"

#include "engine/io/planbasereader.h"
#include "engine/io/planbasewriter.h"
#include "ui/editor/documents/filecontroller.h"
#include "ui/editor/documents/recoverymanager.h"

#include <QDirIterator>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>

using namespace sc;
using namespace sc::test;

namespace {

// What a crash leaves: the session folder without a live lock.
void copyAsCrashedSession(const QString &sessionDir, const QString &recoveryRoot)
{
    const QString crashed = QDir(recoveryRoot).filePath(QStringLiteral("crashed-session"));
    QDir().mkpath(crashed);
    for (const QString &name : QDir(sessionDir).entryList(QDir::Files))
        if (name != QStringLiteral("session.lock"))
            QFile::copy(QDir(sessionDir).filePath(name), QDir(crashed).filePath(name));
}

/// Shows the session's window the way a coach sees it.
bool shown(MainWindow &window)
{
    window.resize(1400, 900);
    window.show();
    return QTest::qWaitForWindowExposed(&window);
}

} // namespace

class TestEditorRecovery : public QObject
{
    Q_OBJECT
private slots:
    void recoveredAfterCrash();
    void savedWorkLeavesNothingToRecover();
    void liveEditorIsNotRecovered();
    void newPlanbaseIsOfferedByItsName();
    void unfinishedWorkIsRecoveredAndReopens();
};

void TestEditorRecovery::recoveredAfterCrash()
{
    QTemporaryDir dir;
    const QString root = dir.filePath(QStringLiteral("recovery"));
    const QString original = dir.filePath(QStringLiteral("team.planbase.xml"));
    const Planbase expected =
        readExpected(QStringLiteral(SC_SOURCE_DIR "/planbases/paper-fig6.planbase.xml"));
    QByteArray edited;
    {
        MainWindow window(nullptr, root);
        QVERIFY(shown(window));
        window.fileController()->newDocument();
        QVERIFY(
            window.fileController()->saveAs(window.documentManager()->currentDocument(), original));
        EditorDriver d(&window);
        drawPaperPlanbase(d, expected);
        PlanbaseDocument *document = d.document();
        QVERIFY(document->isModified());
        edited = document->toXml();
        // The timer's work, done now rather than in five seconds.
        window.recoveryManager()->writeNow();
        const QString session = window.recoveryManager()->sessionDirectory();
        const QStringList files =
            QDir(session).entryList({QStringLiteral("*.planbase.xml")}, QDir::Files);
        QCOMPARE(files.size(), 1);
        QFile recovery(QDir(session).filePath(files.first()));
        QVERIFY(recovery.open(QIODevice::ReadOnly));
        QCOMPARE(recovery.readAll(), edited);
        copyAsCrashedSession(session, root);
        document->undoStack()->setClean(); // close without the prompt
    }

    MainWindow window(nullptr, root);
    const auto pending = window.recoveryManager()->pendingRecoveries();
    QCOMPARE(int(pending.size()), 1);
    QCOMPARE(pending.front().originalFile, original);
    PlanbaseDocument *restored = window.recoveryManager()->restore(pending.front());
    QVERIFY(restored);
    QCOMPARE(restored->toXml(), edited);
    QCOMPARE(restored->fileName(), original);
    QVERIFY(restored->isModified());
    QCOMPARE(window.documentManager()->currentDocument(), restored);
    // Offered once: restoring removes what was recovered.
    QVERIFY(window.recoveryManager()->pendingRecoveries().empty());
    restored->undoStack()->setClean();
}

void TestEditorRecovery::savedWorkLeavesNothingToRecover()
{
    QTemporaryDir dir;
    const QString root = dir.filePath(QStringLiteral("recovery"));
    MainWindow window(nullptr, root);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    PlanbaseDocument *document = window.fileController()->newDocument();
    EditorDriver d(&window);
    d.trigger(QStringLiteral("addPlanAction"));
    window.recoveryManager()->writeNow();
    const QString session = window.recoveryManager()->sessionDirectory();
    QCOMPARE(QDir(session).entryList({QStringLiteral("*.planbase.xml")}, QDir::Files).size(), 1);
    QVERIFY(window.fileController()->saveAs(document,
                                            dir.filePath(QStringLiteral("saved.planbase.xml"))));
    QCOMPARE(QDir(session).entryList({QStringLiteral("*.planbase.xml")}, QDir::Files).size(), 0);
}

void TestEditorRecovery::liveEditorIsNotRecovered()
{
    QTemporaryDir dir;
    const QString root = dir.filePath(QStringLiteral("recovery"));
    MainWindow first(nullptr, root);
    first.fileController()->newDocument();
    EditorDriver d(&first);
    d.trigger(QStringLiteral("addPlanAction"));
    first.recoveryManager()->writeNow();
    // A second editor running at the same time must not take the first one's work.
    MainWindow second(nullptr, root);
    QVERIFY(second.recoveryManager()->pendingRecoveries().empty());
    first.documentManager()->currentDocument()->undoStack()->setClean();
}

// The offer names unsaved new work by the name asked for
// on New, not as "an unsaved new planbase".
void TestEditorRecovery::newPlanbaseIsOfferedByItsName()
{
    QTemporaryDir dir;
    const QString root = dir.filePath(QStringLiteral("recovery"));
    {
        MainWindow window(nullptr, root);
        QVERIFY(shown(window));
        window.fileController()->newDocument(QStringLiteral("Kick-off drills"));
        EditorDriver d(&window);
        // A whole plan: recovery reads the file back as strictly as Open does.
        const Planbase paper =
            readExpected(QStringLiteral(SC_SOURCE_DIR "/planbases/paper-fig6.planbase.xml"));
        startPlan(d, paper.plans.at(1));
        d.useTool(QStringLiteral("passTool"));
        d.drag({d.rolePoint(QStringLiteral("A")), d.rolePoint(QStringLiteral("B"))});
        finishWithGoalshot(d);
        window.recoveryManager()->writeNow();
        copyAsCrashedSession(window.recoveryManager()->sessionDirectory(), root);
        d.document()->undoStack()->setClean();
    }
    MainWindow window(nullptr, root);
    const auto pending = window.recoveryManager()->pendingRecoveries();
    QCOMPARE(int(pending.size()), 1);
    QCOMPARE(pending.front().planbaseName, QStringLiteral("Kick-off drills"));
    QVERIFY2(RecoveryManager::describe(pending.front()).contains(QStringLiteral("Kick-off drills")),
             qPrintable(RecoveryManager::describe(pending.front())));
    window.recoveryManager()->discard(pending.front());
}

// Unfinished work is work too: a plan without a ball carrier yet breaks a
// rule of the format, but a crash or a save must not make it unreadable to
// the editor. It opens, and the Problems panel says what is left to do.
void TestEditorRecovery::unfinishedWorkIsRecoveredAndReopens()
{
    QTemporaryDir dir;
    const QString root = dir.filePath(QStringLiteral("recovery"));
    const QString saved = dir.filePath(QStringLiteral("unfinished.planbase.xml"));
    QByteArray edited;
    {
        MainWindow window(nullptr, root);
        QVERIFY(shown(window));
        window.fileController()->newDocument(QStringLiteral("Half done"));
        EditorDriver d(&window);
        d.trigger(QStringLiteral("addPlanAction"));
        QCOMPARE(d.document()->planCount(), 1);
        edited = d.document()->toXml();
        // The Coach could not load it: the strict reader refuses it.
        QVERIFY(!readPlanbase(edited, QStringLiteral("x")).value);
        QVERIFY(window.fileController()->saveAs(d.document(), saved));
        d.trigger(QStringLiteral("addPlanAction")); // and more, unsaved
        edited = d.document()->toXml();
        window.recoveryManager()->writeNow();
        copyAsCrashedSession(window.recoveryManager()->sessionDirectory(), root);
        d.document()->undoStack()->setClean();
    }
    MainWindow window(nullptr, root);
    const auto pending = window.recoveryManager()->pendingRecoveries();
    QCOMPARE(int(pending.size()), 1);
    QCOMPARE(pending.front().planbaseName, QStringLiteral("Half done"));
    PlanbaseDocument *restored = window.recoveryManager()->restore(pending.front());
    QVERIFY(restored);
    QCOMPARE(restored->toXml(), edited);
    QCOMPARE(restored->planCount(), 2);
    restored->undoStack()->setClean();
    // The saved file opens as well, its problems listed (a copy: the
    // original is open already, as the restored work's file).
    const QString copy = dir.filePath(QStringLiteral("copy.planbase.xml"));
    QVERIFY(QFile::copy(saved, copy));
    QCOMPARE(window.openFiles({copy}), 1);
    QCOMPARE(window.documentManager()->currentDocument()->planCount(), 1);
    auto *problems = window.findChild<QTreeWidget *>(QStringLiteral("problemsPanel"));
    QVERIFY(problems);
    QTRY_VERIFY(problems->topLevelItemCount() > 0);
    QVERIFY(!problems->topLevelItem(0)->text(0).contains(QStringLiteral("No problems")));
}

QTEST_MAIN(TestEditorRecovery)
#include "tst_editor_recovery.moc"
