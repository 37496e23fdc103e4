// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The Strategist window with ssl-offense open, for the Situation mode tests:
// where robots are drawn, where they stand, and the mode switch by key.

#include "editordriver.h"

#include "ui/editor/documents/situationdocument.h"
#include "ui/editor/situation/situationcontroller.h"

#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>

namespace sc::test {

inline const QString kSslOffense =
    QStringLiteral(SC_SOURCE_DIR "/planbases/ssl-offense.planbase.xml");
inline const QString kBylineCutback =
    QStringLiteral(SC_SOURCE_DIR "/planbases/situations/byline-cutback.situation.xml");

inline bool near(const Vec2 &a, const Vec2 &b, double tolerance = 1e-6)
{
    return (a - b).norm() <= tolerance;
}

class SituationFixture
{
public:
    void open()
    {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear(); // no dock layout remembered from an earlier run
        mDir = std::make_unique<QTemporaryDir>();
        mWindow = std::make_unique<MainWindow>(nullptr, mDir->filePath(QStringLiteral("recovery")));
        mWindow->resize(1400, 900);
        mWindow->show();
        QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
        QCOMPARE(mWindow->openFiles({kSslOffense}), 1);
    }
    void close()
    {
        if (mWindow && document())
            document()->undoStack()->setClean();
        mWindow.reset();
        mDir.reset();
    }

    SituationController *controller() const { return mWindow->situationController(); }
    SituationDocument *document() const { return controller()->document(); }
    FieldCanvas *canvas() const { return mWindow->canvas(); }
    /// Where the robot is drawn, in canvas pixels.
    QPoint robotPoint(Team team, int id) const
    {
        const std::optional<Vec2> p = controller()->drawnPosition(RobotRef{team, id});
        return p ? canvas()->fieldToWidget(*p).toPoint() : QPoint(-1, -1);
    }
    Vec2 robotPosition(Team team, int id) const { return document()->robot(team, id)->position; }
    void enterSituationMode()
    {
        QTest::keyClick(mWindow.get(), Qt::Key_E, Qt::ControlModifier);
        QCOMPARE(mWindow->mode(), EditorMode::Situation);
        QVERIFY(document());
    }

protected:
    std::unique_ptr<QTemporaryDir> mDir;
    std::unique_ptr<MainWindow> mWindow;
};

} // namespace sc::test
