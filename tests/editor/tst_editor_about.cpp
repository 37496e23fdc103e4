// SPDX-License-Identifier: GPL-3.0-or-later
// The Strategist's About box: the version, the commit and the formats.
#include "engine/version.h"
#include "ui/editor/shell/aboutbox.h"
#include "ui/editor/shell/mainwindow.h"

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QStandardPaths>
#include <QTest>

using namespace sc;

class TestEditorAbout : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void textNamesVersionAndCommit();
    void helpMenuOffersIt();
};

void TestEditorAbout::textNamesVersionAndCommit()
{
    QCOMPARE(versionString(), QStringLiteral(SC_PROJECT_VERSION));
    QVERIFY(!gitCommit().isEmpty());
    const QString text = aboutText();
    QVERIFY2(text.contains(QStringLiteral("Strategist " SC_PROJECT_VERSION)), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("commit ") + gitCommit().toHtmlEscaped()),
             qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("Planbase format 1, coach memory format 1")),
             qPrintable(text));
}

void TestEditorAbout::helpMenuOffersIt()
{
    MainWindow window;
    const QList<QAction *> menus = window.menuBar()->actions();
    QVERIFY(!menus.isEmpty());
    QCOMPARE(menus.last()->text(), QStringLiteral("&Help"));
    auto *about = window.findChild<QAction *>(QStringLiteral("aboutAction"));
    QVERIFY(about);
    QVERIFY(menus.last()->menu()->actions().contains(about));
}

QTEST_MAIN(TestEditorAbout)
#include "tst_editor_about.moc"
