// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/shell/boardimagedialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace sc {

namespace {

QSpinBox *sizeBox(const QString &objectName, int value)
{
    auto *box = new QSpinBox;
    box->setObjectName(objectName);
    box->setRange(16, 8192);
    box->setSuffix(QStringLiteral(" px"));
    box->setValue(value);
    return box;
}

} // namespace

BoardImageDialog::BoardImageDialog(QSize canvasSize, const ViewTransform &canvasView,
                                   const QString &suggestedPath, QWidget *parent)
    : QDialog(parent), mCanvasSize(canvasSize), mCanvasView(canvasView),
      mPath(new QLineEdit(suggestedPath)),
      mCanvasViewBox(new QCheckBox(tr("As the board shows it (zoom and pan)"))),
      mCanvasSizeBox(new QCheckBox(
          tr("The canvas's size (%1 \u00d7 %2)").arg(canvasSize.width()).arg(canvasSize.height()))),
      mWidth(sizeBox(QStringLiteral("boardImageWidth"), canvasSize.width())),
      mHeight(sizeBox(QStringLiteral("boardImageHeight"), canvasSize.height())),
      mTheme(new QComboBox),
      mButtons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel))
{
    setObjectName(QStringLiteral("boardImageDialog"));
    setWindowTitle(tr("Export board image"));
    mPath->setObjectName(QStringLiteral("boardImagePath"));
    mPath->setToolTip(tr("A .png picture or a .svg drawing"));
    mPath->setMinimumWidth(mPath->fontMetrics().averageCharWidth() * 48);
    auto *browse = new QPushButton(tr("Browse\u2026"));
    browse->setObjectName(QStringLiteral("boardImageBrowse"));
    auto *pathRow = new QHBoxLayout;
    pathRow->addWidget(mPath, 1);
    pathRow->addWidget(browse);
    mCanvasViewBox->setObjectName(QStringLiteral("boardImageCanvasView"));
    mCanvasViewBox->setToolTip(tr("Unchecked: the whole board, as the playbook draws it"));
    mCanvasViewBox->setChecked(canvasView.isValid());
    mCanvasViewBox->setEnabled(canvasView.isValid());
    mCanvasSizeBox->setObjectName(QStringLiteral("boardImageCanvasSize"));
    mCanvasSizeBox->setChecked(true);
    auto *sizeRow = new QHBoxLayout;
    sizeRow->addWidget(mWidth);
    sizeRow->addWidget(new QLabel(QStringLiteral("\u00d7")));
    sizeRow->addWidget(mHeight);
    sizeRow->addStretch(1);
    mTheme->setObjectName(QStringLiteral("boardImageTheme"));
    mTheme->addItem(tr("Board (chalk on slate)"), int(Theme::Board));
    mTheme->addItem(tr("Print (white, little toner)"), int(Theme::Print));

    auto *form = new QFormLayout(this);
    // A label of its own: a row of a layout gets no buddy, and so no mnemonic.
    auto *pathLabel = new QLabel(tr("&File:"));
    pathLabel->setBuddy(mPath);
    form->addRow(pathLabel, pathRow);
    form->addRow(tr("View:"), mCanvasViewBox);
    form->addRow(tr("Size:"), mCanvasSizeBox);
    form->addRow(QString(), sizeRow);
    form->addRow(tr("&Theme:"), mTheme);
    form->addRow(mButtons);

    connect(browse, &QPushButton::clicked, this, &BoardImageDialog::browse);
    connect(mPath, &QLineEdit::textChanged, this, &BoardImageDialog::updateState);
    connect(mCanvasSizeBox, &QCheckBox::toggled, this, &BoardImageDialog::updateState);
    connect(mButtons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(mButtons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    updateState();
}

BoardImageRequest BoardImageDialog::request() const
{
    BoardImageRequest r;
    r.path = mPath->text().trimmed();
    r.size = mCanvasSizeBox->isChecked() ? mCanvasSize : QSize(mWidth->value(), mHeight->value());
    r.theme = Theme(mTheme->currentData().toInt());
    if (mCanvasViewBox->isChecked())
        r.view = mCanvasView;
    return r;
}

void BoardImageDialog::browse()
{
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export board image"), mPath->text(),
                                     tr("PNG picture (*.png);;SVG drawing (*.svg)"));
    if (!path.isEmpty())
        mPath->setText(path);
}

void BoardImageDialog::updateState()
{
    mWidth->setEnabled(!mCanvasSizeBox->isChecked());
    mHeight->setEnabled(!mCanvasSizeBox->isChecked());
    mButtons->button(QDialogButtonBox::Ok)->setEnabled(isBoardImageFormat(mPath->text().trimmed()));
}

} // namespace sc
