// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Drives the real Strategist window the way a coach does: tool buttons,
// clicks and drags on the canvas, typing into the inspector.

#include "engine/io/planbasereader.h"
#include "ui/canvas/fieldcanvas.h"
#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/plan/boardcontroller.h"
#include "ui/editor/plan/planactions.h"
#include "ui/editor/shell/mainwindow.h"
#include "ui/editor/tools/abstracttool.h"
#include "ui/editor/tools/toolmanager.h"

#include <QAction>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <memory>

namespace sc::test {

class EditorDriver
{
public:
    explicit EditorDriver(MainWindow *window) : mWindow(window) {}

    MainWindow *window() const { return mWindow; }
    FieldCanvas *canvas() const { return mWindow->canvas(); }
    PlanbaseDocument *document() const { return mWindow->documentManager()->currentDocument(); }

    void trigger(const QString &objectName)
    {
        auto *action = mWindow->findChild<QAction *>(objectName);
        QVERIFY2(action, qPrintable(objectName));
        QVERIFY2(action->isEnabled(), qPrintable(objectName + QStringLiteral(" is disabled")));
        action->trigger();
    }
    void useTool(const QString &toolName) { trigger(toolName + QStringLiteral("Action")); }

    QPoint regionPoint(int region) const
    {
        const Field f = mWindow->board()->field();
        return canvas()->fieldToWidget(f.regionCenter(region)).toPoint();
    }
    QPoint rolePoint(const QString &role) const
    {
        const auto p = mWindow->board()->rolePosition(role);
        if (!p)
            return {-1, -1};
        return canvas()->fieldToWidget(*p).toPoint();
    }

    void click(QPoint at)
    {
        QTest::mouseMove(canvas(), at);
        QTest::mouseClick(canvas(), Qt::LeftButton, {}, at);
    }
    void clickRegion(int region) { click(regionPoint(region)); }
    /// Press, move through @p via, release at the last point: one drag.
    void drag(const std::vector<QPoint> &points, Qt::KeyboardModifiers modifiers = {})
    {
        QTest::mouseMove(canvas(), points.front());
        QTest::mousePress(canvas(), Qt::LeftButton, modifiers, points.front());
        for (size_t i = 1; i < points.size(); ++i) {
            // Two steps per leg so that the tool sees the pointer travel.
            const QPoint mid = (points[i - 1] + points[i]) / 2;
            QTest::mouseMove(canvas(), mid);
            QTest::mouseMove(canvas(), points[i]);
        }
        QTest::mouseRelease(canvas(), Qt::LeftButton, modifiers, points.back());
    }
    void paint(const std::vector<int> &regions)
    {
        std::vector<QPoint> points;
        for (int r : regions)
            points.push_back(regionPoint(r));
        drag(points);
    }

    template <class Widget> Widget *field(const QString &objectName) const
    {
        return mWindow->findChild<Widget *>(objectName);
    }
    void typeInto(QWidget *widget, const QString &text)
    {
        QVERIFY(widget);
        widget->setFocus();
        QTest::keyClicks(widget, text);
    }
    void typeLine(const QString &objectName, const QString &text)
    {
        auto *edit = field<QLineEdit>(objectName);
        QVERIFY2(edit, qPrintable(objectName));
        edit->selectAll();
        typeInto(edit, text);
        QTest::keyClick(edit, Qt::Key_Return);
    }
    /// Replaces the text of the multi-line field @p objectName by typing
    /// @p text, a '\n' as Enter. Applies nothing by itself: Ctrl+Enter or
    /// leaving the field does.
    void typeText(const QString &objectName, const QString &text)
    {
        auto *edit = field<QPlainTextEdit>(objectName);
        QVERIFY2(edit, qPrintable(objectName));
        edit->setFocus();
        edit->selectAll();
        if (text.isEmpty())
            QTest::keyClick(edit, Qt::Key_Delete);
        const QStringList lines = text.split(u'\n');
        for (qsizetype i = 0; i < lines.size(); ++i) {
            if (i > 0)
                QTest::keyClick(edit, Qt::Key_Return);
            QTest::keyClicks(edit, lines[i]);
        }
    }
    /// Ctrl+Enter in the multi-line field @p objectName.
    void finishText(const QString &objectName)
    {
        auto *edit = field<QPlainTextEdit>(objectName);
        QVERIFY2(edit, qPrintable(objectName));
        QTest::keyClick(edit, Qt::Key_Return, Qt::ControlModifier);
        // QTest leaves QGuiApplication::keyboardModifiers() at Ctrl after a
        // click with it, and a later drop in the tree would copy: let go.
        QTest::keyRelease(edit, Qt::Key_Control);
    }
    void typeDescription(const QString &objectName, const QString &text)
    {
        auto *edit = field<QPlainTextEdit>(objectName);
        QVERIFY2(edit, qPrintable(objectName));
        edit->selectAll();
        typeInto(edit, text);
    }
    void clickButton(const QString &objectName)
    {
        auto *button = field<QToolButton>(objectName);
        QVERIFY2(button, qPrintable(objectName));
        QTest::mouseClick(button, Qt::LeftButton);
    }

private:
    MainWindow *mWindow;
};

inline Planbase readExpected(const QString &fileName)
{
    PlanbaseReadResult result = readPlanbaseFile(fileName);
    if (!result.value)
        return {};
    return *result.value;
}

/// The Strategist's window for one test function, for a suite's init():
/// a recovery directory of its own, shown, active.
inline void showTestWindow(std::unique_ptr<QTemporaryDir> &dir, std::unique_ptr<MainWindow> &window)
{
    dir = std::make_unique<QTemporaryDir>();
    window = std::make_unique<MainWindow>(nullptr, dir->filePath(QStringLiteral("recovery")));
    window->resize(1400, 900);
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window.get()));
}

/// For a suite's cleanup(): every document marked clean, so closing the
/// window asks nothing.
inline void closeTestWindow(std::unique_ptr<QTemporaryDir> &dir,
                            std::unique_ptr<MainWindow> &window)
{
    for (int i = 0; i < window->documentManager()->documentCount(); ++i)
        window->documentManager()->document(i)->undoStack()->setClean();
    window.reset();
    dir.reset();
}

/// Opens planbases/@p fileName, one of the bundled planbases.
inline void openBundledPlanbase(MainWindow &window, const QString &fileName)
{
    QCOMPARE(window.openFiles({QStringLiteral(SC_SOURCE_DIR "/planbases/") + fileName}), 1);
    QCoreApplication::processEvents();
}

} // namespace sc::test

namespace sc::test {

/// The variant both of the paper's plans share: A with the ball in 35 36 45
/// 46, B in 38 39 48 49, the pass line between them free.
inline void drawPaperVariant(EditorDriver &d)
{
    d.useTool(QStringLiteral("ballCarrierTool"));
    d.clickRegion(35);
    d.useTool(QStringLiteral("paintTool"));
    d.paint({36, 46, 45});
    d.useTool(QStringLiteral("playerTool"));
    d.clickRegion(38);
    d.useTool(QStringLiteral("paintTool"));
    d.paint({39, 49, 48});
    d.useTool(QStringLiteral("passLineFreeTool"));
    d.drag({d.rolePoint(QStringLiteral("A")), d.rolePoint(QStringLiteral("B"))});
}

/// The paper's plans A and B (Fig. 5) drawn from an empty planbase with the
/// mouse; names and descriptions typed into the inspector.
/// A new plan, named and described in the inspector.
inline void startPlan(EditorDriver &d, const Plan &plan)
{
    d.trigger(QStringLiteral("addPlanAction"));
    QCoreApplication::processEvents();
    d.typeLine(QStringLiteral("planName"), plan.name);
    QCoreApplication::processEvents();
    d.typeDescription(QStringLiteral("planDescription"), plan.description);
    drawPaperVariant(d);
}

/// The last step: A is not needed any more, B shoots.
inline void finishWithGoalshot(EditorDriver &d)
{
    d.clickButton(QStringLiteral("addStepButton"));
    // The new step starts with everyone where the plan left them.
    d.useTool(QStringLiteral("deleteTool"));
    d.click(d.rolePoint(QStringLiteral("A")));
    d.useTool(QStringLiteral("goalshotTool"));
    d.click(d.rolePoint(QStringLiteral("B")));
}

inline void drawPaperPlanbase(EditorDriver &d, const Planbase &expected)
{
    const QString A = QStringLiteral("A"), B = QStringLiteral("B");
    d.typeLine(QStringLiteral("planbaseName"), expected.name);
    d.typeDescription(QStringLiteral("planbaseDescription"), expected.description);

    // Plan A: dribble, pass, goal shot.
    startPlan(d, expected.plans.at(0));
    d.useTool(QStringLiteral("dribbleTool"));
    d.drag({d.rolePoint(A), d.regionPoint(37)});
    d.clickButton(QStringLiteral("addStepButton"));
    d.useTool(QStringLiteral("passTool"));
    d.drag({d.rolePoint(A), d.rolePoint(B)});
    finishWithGoalshot(d);

    // Plan B: pass, goal shot.
    startPlan(d, expected.plans.at(1));
    d.useTool(QStringLiteral("passTool"));
    d.drag({d.rolePoint(A), d.rolePoint(B)});
    finishWithGoalshot(d);
    QCoreApplication::processEvents();
}

} // namespace sc::test
