// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

class QAction;
class QMenu;
class QWidget;

namespace sc {

class DocumentManager;
class FieldCanvas;

/// *File ▸ Export*: the board as a PNG or SVG image, and the current
/// planbase as a playbook PDF, through the code `coach render` uses
/// (boardimagewriter.h, writePlaybookPdf()). The playbook is drawn page by
/// page under a progress dialog that can cancel it; a cancelled or failed
/// export writes nothing.
class ExportActions : public QObject
{
    Q_OBJECT
public:
    ExportActions(DocumentManager *manager, FieldCanvas *canvas, QWidget *dialogParent,
                  QObject *parent = nullptr);

    /// Adds the Export submenu.
    void populateFileMenu(QMenu *menu) const;

    QAction *exportBoardImage() const { return mBoardImage; }
    QAction *exportPlaybook() const { return mPlaybook; }

signals:
    void message(const QString &text);
    void saveFailed(const QString &fileName, const QString &error);

private:
    void doExportBoardImage();
    void doExportPlaybook();
    void updateEnabled();
    /// @p suffix next to the current planbase's file, named after @p name.
    QString suggestedPath(const QString &name, const QString &suffix) const;

    DocumentManager *mManager;
    FieldCanvas *mCanvas;
    QWidget *mDialogParent;
    QAction *mBoardImage, *mPlaybook;
};

} // namespace sc
