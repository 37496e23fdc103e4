// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/shell/aboutbox.h"

#include "engine/model/planbase.h"
#include "engine/selection/memory.h"
#include "engine/version.h"

#include <QApplication>
#include <QCoreApplication>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>

namespace sc {

QString aboutText()
{
    return QCoreApplication::translate(
               "AboutBox",
               "<h3>Strategist %1</h3>"
               "<p>Built from commit %2.</p>"
               "<p>Draw robot-soccer plays on a tactics board; let the Coach pick and "
               "learn them.</p>"
               "<p>Planbase format %3, coach memory format %4.</p>"
               "<p>Licensed under the GNU General Public License, version 3 or later.</p>")
        .arg(versionString().toHtmlEscaped(), gitCommit().toHtmlEscaped())
        .arg(Planbase::kFormat)
        .arg(CoachMemory::kFormat);
}

void addHelpMenu(QMainWindow *window)
{
    QMenu *help = window->menuBar()->addMenu(QCoreApplication::translate("AboutBox", "&Help"));
    QAction *about = help->addAction(
        QCoreApplication::translate("AboutBox", "&About Strategist"), window, [window] {
            QMessageBox::about(window, QCoreApplication::translate("AboutBox", "About Strategist"),
                               aboutText());
        });
    about->setObjectName(QStringLiteral("aboutAction"));
    about->setMenuRole(QAction::AboutRole);
    help->addAction(QCoreApplication::translate("AboutBox", "About &Qt"), qApp,
                    &QApplication::aboutQt);
}

} // namespace sc
