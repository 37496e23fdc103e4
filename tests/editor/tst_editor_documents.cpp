// SPDX-License-Identifier: GPL-3.0-or-later
// One document base: planbases and situations keep their file, undo stack
// and modified state in Document and save through the one DocumentSaver,
// alone and behind the window's file actions of each kind; and the one
// DocumentFollower with which views follow the current document.
#include "situationfixture.h"

#include "ui/editor/documents/document.h"
#include "ui/editor/documents/documentfollower.h"
#include "ui/editor/documents/filecontroller.h"
#include "ui/editor/documents/planbasecommands.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/documents/situationcommands.h"
#include "ui/editor/situation/situationactions.h"

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTimer>

using namespace sc;
using namespace sc::test;

namespace {

/// A document of @p kind, as its file actions make one, and an edit to it.
std::unique_ptr<Document> makeDocument(const QString &kind)
{
    if (kind == QLatin1String("planbase")) {
        auto document = std::make_unique<PlanbaseDocument>();
        document->undoStack()->push(
            new SetPlanbaseProperties(document.get(), QStringLiteral("Kick-offs"), QString()));
        return document;
    }
    auto document = std::make_unique<SituationDocument>(SituationDocument::kickOff());
    document->undoStack()->push(new SetBallCarrier(document.get(), 3));
    return document;
}

QByteArray contents(const QString &fileName)
{
    QFile file(fileName);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class TestEditorDocuments : public QObject, public SituationFixture
{
    Q_OBJECT
private slots:
    void init() { open(); }
    void cleanup() { close(); }
    void bothKindsSaveThroughTheBase_data();
    void bothKindsSaveThroughTheBase();
    void unsavedAnswersAreTheSameForBothKinds_data();
    void unsavedAnswersAreTheSameForBothKinds();
    void fileActionsOfBothKindsShareTheSaver();
    void followerHearsOnlyTheDocumentFollowed();
};

void TestEditorDocuments::bothKindsSaveThroughTheBase_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("suggested");
    QTest::newRow("planbase") << QStringLiteral("planbase")
                              << QStringLiteral("kick-offs.planbase.xml");
    QTest::newRow("situation") << QStringLiteral("situation")
                               << QStringLiteral("new-situation.situation.xml");
}

void TestEditorDocuments::bothKindsSaveThroughTheBase()
{
    QFETCH(QString, kind);
    QFETCH(QString, suggested);
    std::unique_ptr<Document> document = makeDocument(kind);
    QVERIFY(document->isModified());
    QCOMPARE(document->suggestedFileName(), suggested);
    QSignalSpy modified(document.get(), &Document::modifiedChanged);
    QSignalSpy renamed(document.get(), &Document::fileNameChanged);
    DocumentSaver saver;
    QSignalSpy saved(&saver, &DocumentSaver::saved);
    QSignalSpy failed(&saver, &DocumentSaver::saveFailed);
    QSignalSpy message(&saver, &DocumentSaver::message);

    // A folder that is not there: the save fails and nothing changes.
    const QString unwritable = mDir->filePath(QStringLiteral("missing/") + suggested);
    QVERIFY(!saver.saveAs(document.get(), unwritable, [] { return QString(); }));
    QCOMPARE(failed.size(), 1);
    QCOMPARE(failed.at(0).at(0).toString(), unwritable);
    QVERIFY(!failed.at(0).at(1).toString().isEmpty());
    QVERIFY(document->isModified());
    QVERIFY(document->fileName().isEmpty());
    QVERIFY(!QFile::exists(unwritable));

    // No name and the prompt cancelled: nothing is written or reported.
    QVERIFY(!saver.save(document.get(), [] { return QString(); }));
    QCOMPARE(failed.size(), 1);
    QCOMPARE(saved.size(), 0);
    QVERIFY(document->isModified());

    // Save asks for the name it does not have, writes the kind's XML, takes
    // the name and marks the document clean.
    const QString target = mDir->filePath(suggested);
    QVERIFY(saver.save(document.get(), [&] { return target; }));
    QCOMPARE(contents(target), document->toXml());
    QVERIFY(!document->toXml().isEmpty());
    QCOMPARE(document->fileName(), target);
    QVERIFY(!document->isModified());
    QCOMPARE(renamed.size(), 1);
    QCOMPARE(renamed.at(0).at(0).toString(), target);
    QCOMPARE(modified.size(), 1);
    QCOMPARE(modified.at(0).at(0).toBool(), false);
    QCOMPARE(saved.size(), 1);
    QCOMPARE(saved.at(0).at(1).toString(), target);
    QCOMPARE(message.size(), 1);
    QCOMPARE(message.at(0).at(0).toString(), QStringLiteral("Saved ") + suggested);
    QCOMPARE(document->suggestedFileName(), target);

    // Undo past the save point: modified again, and a failing save keeps it so.
    document->undoStack()->undo();
    QVERIFY(document->isModified());
    QCOMPARE(modified.size(), 2);
    QVERIFY(!saver.saveAs(document.get(), unwritable, [] { return QString(); }));
    QVERIFY(document->isModified());
    QCOMPARE(document->fileName(), target);
    QCOMPARE(renamed.size(), 1);
}

void TestEditorDocuments::unsavedAnswersAreTheSameForBothKinds_data()
{
    QTest::addColumn<QString>("kind");
    QTest::newRow("planbase") << QStringLiteral("planbase");
    QTest::newRow("situation") << QStringLiteral("situation");
}

void TestEditorDocuments::unsavedAnswersAreTheSameForBothKinds()
{
    QFETCH(QString, kind);
    std::unique_ptr<Document> document = makeDocument(kind);
    DocumentSaver saver;
    int asked = 0;
    const QString target = mDir->filePath(QStringLiteral("answered.xml"));
    auto askName = [&] {
        ++asked;
        return target;
    };
    QVERIFY(!saver.settleUnsaved(document.get(), QMessageBox::Cancel, askName));
    QVERIFY(saver.settleUnsaved(document.get(), QMessageBox::Discard, askName));
    QCOMPARE(asked, 0);
    QVERIFY(document->isModified());
    QVERIFY(saver.settleUnsaved(document.get(), QMessageBox::Save, askName));
    QCOMPARE(asked, 1);
    QVERIFY(!document->isModified());
    QCOMPARE(contents(target), document->toXml());
}

void TestEditorDocuments::fileActionsOfBothKindsShareTheSaver()
{
    enterSituationMode();
    Document *situation = document();
    controller()->push(new SetBallCarrier(document(), 2));
    PlanbaseDocument *planbase = mWindow->documentManager()->currentDocument();
    QVERIFY(planbase);
    planbase->undoStack()->push(
        new SetPlanbaseProperties(planbase, QStringLiteral("Saved twice"), QString()));
    FileController *files = mWindow->fileController();
    SituationActions *situations = mWindow->situationActions();
    QSignalSpy planbaseFailed(files, &FileController::saveFailed);
    QSignalSpy situationFailed(situations, &SituationActions::saveFailed);
    QSignalSpy planbaseMessage(files, &FileController::message);
    QSignalSpy situationMessage(situations, &SituationActions::message);
    // The window tells of a failed save in a message box: dismiss it.
    int warned = 0;
    auto dismissWarning = [this, &warned] {
        QTimer::singleShot(0, this, [&warned] {
            if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
                ++warned;
                box->reject();
            }
        });
    };

    const QString missing = mDir->filePath(QStringLiteral("missing/"));
    dismissWarning();
    QVERIFY(!files->saveAs(planbase, missing + QStringLiteral("a.planbase.xml")));
    dismissWarning();
    QVERIFY(!situations->saveAs(missing + QStringLiteral("a.situation.xml")));
    QCOMPARE(warned, 2);
    QCOMPARE(planbaseFailed.size(), 1);
    QCOMPARE(situationFailed.size(), 1);
    QVERIFY(planbase->isModified());
    QVERIFY(situation->isModified());
    QVERIFY(mWindow->isWindowModified());

    const QString planbaseFile = mDir->filePath(QStringLiteral("b.planbase.xml"));
    const QString situationFile = mDir->filePath(QStringLiteral("b.situation.xml"));
    QVERIFY(files->saveAs(planbase, planbaseFile));
    QVERIFY(situations->saveAs(situationFile));
    for (Document *saved : {static_cast<Document *>(planbase), situation}) {
        QVERIFY(!saved->isModified());
        QCOMPARE(contents(saved->fileName()), saved->toXml());
    }
    QCOMPARE(planbase->fileName(), planbaseFile);
    QCOMPARE(situation->fileName(), situationFile);
    QCOMPARE(planbaseMessage.last().at(0).toString(), QStringLiteral("Saved b.planbase.xml"));
    QCOMPARE(situationMessage.last().at(0).toString(), QStringLiteral("Saved b.situation.xml"));
    // Only planbases are recent files.
    QCOMPARE(files->recentFiles().value(0), QFileInfo(planbaseFile).absoluteFilePath());
    QVERIFY(!files->recentFiles().contains(QFileInfo(situationFile).absoluteFilePath()));
}

void TestEditorDocuments::followerHearsOnlyTheDocumentFollowed()
{
    auto first = std::make_unique<PlanbaseDocument>();
    auto second = std::make_unique<PlanbaseDocument>();
    auto rename = [](PlanbaseDocument *document, const QString &name) {
        document->undoStack()->push(new SetPlanbaseProperties(document, name, QString()));
    };
    QObject view;
    int heard = 0;
    DocumentFollower<PlanbaseDocument> followed;
    auto connectTo = [&](PlanbaseDocument *document) {
        return std::vector{
            QObject::connect(document, &PlanbaseDocument::changed, &view, [&] { ++heard; })};
    };
    QVERIFY(!followed.follow(nullptr, connectTo));
    QVERIFY(followed.follow(first.get(), connectTo));
    QVERIFY(!followed.follow(first.get(), connectTo));
    rename(first.get(), QStringLiteral("one"));
    QCOMPARE(heard, 1); // connected once, though followed twice

    QVERIFY(followed.follow(second.get(), connectTo));
    QCOMPARE(followed.document(), second.get());
    rename(first.get(), QStringLiteral("two"));
    QCOMPARE(heard, 1);
    rename(second.get(), QStringLiteral("two"));
    QCOMPARE(heard, 2);
    // Other connections of the view to the document it left are its own.
    int kept = 0;
    QObject::connect(second.get(), &PlanbaseDocument::changed, &view, [&] { ++kept; });
    QVERIFY(followed.follow(first.get(), connectTo));
    rename(second.get(), QStringLiteral("three"));
    QCOMPARE(kept, 1);
    QCOMPARE(heard, 2);

    first.reset();
    QCOMPARE(followed.document(), nullptr);
    QVERIFY(followed.follow(second.get(), connectTo));
    rename(second.get(), QStringLiteral("four"));
    QCOMPARE(heard, 3);
}

QTEST_MAIN(TestEditorDocuments)
#include "tst_editor_documents.moc"
