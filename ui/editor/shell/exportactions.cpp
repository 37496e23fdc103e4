// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/shell/exportactions.h"

#include "ui/canvas/fieldcanvas.h"
#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/shell/boardimagedialog.h"
#include "ui/render/renderjobs.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QProgressDialog>

namespace sc {

ExportActions::ExportActions(DocumentManager *manager, FieldCanvas *canvas, QWidget *dialogParent,
                             QObject *parent)
    : QObject(parent), mManager(manager), mCanvas(canvas), mDialogParent(dialogParent),
      mBoardImage(new QAction(tr("&Board image\u2026"), this)),
      mPlaybook(new QAction(tr("&Playbook PDF\u2026"), this))
{
    mBoardImage->setObjectName(QStringLiteral("exportBoardImageAction"));
    mBoardImage->setStatusTip(tr("Save the board as a PNG picture or an SVG drawing"));
    mPlaybook->setObjectName(QStringLiteral("exportPlaybookAction"));
    mPlaybook->setStatusTip(tr("Save every plan of the planbase as a printable PDF playbook"));
    connect(mBoardImage, &QAction::triggered, this, &ExportActions::doExportBoardImage);
    connect(mPlaybook, &QAction::triggered, this, &ExportActions::doExportPlaybook);
    connect(manager, &DocumentManager::currentChanged, this, &ExportActions::updateEnabled);
    updateEnabled();
}

void ExportActions::populateFileMenu(QMenu *menu) const
{
    QMenu *exportMenu = menu->addMenu(tr("E&xport"));
    exportMenu->setObjectName(QStringLiteral("exportMenu"));
    exportMenu->addActions({mBoardImage, mPlaybook});
}

void ExportActions::updateEnabled()
{
    // A planbase without plans is refused in words by the playbook writer.
    const bool document = mManager->currentDocument();
    mBoardImage->setEnabled(document);
    mPlaybook->setEnabled(document);
}

QString ExportActions::suggestedPath(const QString &name, const QString &suffix) const
{
    const PlanbaseDocument *document = mManager->currentDocument();
    const QString dir = document && !document->fileName().isEmpty()
                            ? QFileInfo(document->fileName()).absolutePath()
                            : QDir::homePath();
    QString base = name.trimmed();
    base.replace(QChar(u'/'), QChar(u'-'));
    return QDir(dir).filePath((base.isEmpty() ? QStringLiteral("board") : base) + suffix);
}

void ExportActions::doExportBoardImage()
{
    const PlanbaseDocument *document = mManager->currentDocument();
    const int plan = mManager->currentPath().plan;
    const QString name = document && plan >= 0 ? document->plan(plan).name : QString();
    BoardImageDialog dialog(mCanvas->size(), mCanvas->viewTransform(),
                            suggestedPath(name, QStringLiteral(".png")), mDialogParent);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const BoardImageRequest request = dialog.request();
    QString error;
    if (!writeBoardImage(mCanvas->scene(), request, &error)) {
        emit saveFailed(request.path, error);
        return;
    }
    emit message(tr("Board saved as %1").arg(QDir::toNativeSeparators(request.path)));
}

void ExportActions::doExportPlaybook()
{
    const PlanbaseDocument *document = mManager->currentDocument();
    if (!document)
        return;
    QString path = QFileDialog::getSaveFileName(
        mDialogParent, tr("Export playbook"),
        suggestedPath(document->planbase().name, QStringLiteral(".pdf")), tr("PDF (*.pdf)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".pdf");

    QProgressDialog progress(tr("Drawing the playbook\u2026"), tr("Cancel"), 0, 1, mDialogParent);
    progress.setObjectName(QStringLiteral("playbookProgress"));
    progress.setWindowTitle(tr("Export playbook"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    progress.setValue(0);
    QString error;
    const bool written = writePlaybookPdf(
        document->planbase(), path, &error, Theme::Print, nullptr,
        [&progress](int page, int pages) {
            progress.setMaximum(pages);
            progress.setLabelText(tr("Drawing page %1 of %2\u2026").arg(page).arg(pages));
            // A modal progress dialog handles events here: Cancel is heard.
            progress.setValue(page);
            return !progress.wasCanceled();
        });
    if (progress.wasCanceled()) {
        emit message(tr("Playbook export cancelled; nothing was written"));
        return;
    }
    progress.reset();
    if (!written) {
        emit saveFailed(path, error);
        return;
    }
    emit message(tr("Playbook saved as %1").arg(QDir::toNativeSeparators(path)));
}

} // namespace sc
