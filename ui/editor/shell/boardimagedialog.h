// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/shell/boardimagewriter.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QLineEdit;
class QSpinBox;

namespace sc {

/// Asks where and how to export the board: the file (PNG or SVG, by its
/// suffix), what the canvas shows (its zoom and pan) or the whole board,
/// the canvas's size or one of the coach's, and the theme (the
/// board's slate or the print theme's white). OK is enabled only for a
/// name ending in .png or .svg.
class BoardImageDialog : public QDialog
{
    Q_OBJECT
public:
    /// @p canvasView: what the canvas shows now (its zoom and pan).
    BoardImageDialog(QSize canvasSize, const ViewTransform &canvasView,
                     const QString &suggestedPath, QWidget *parent = nullptr);

    BoardImageRequest request() const;

private:
    void browse();
    void updateState();

    QSize mCanvasSize;
    ViewTransform mCanvasView;
    QLineEdit *mPath;
    QCheckBox *mCanvasViewBox;
    QCheckBox *mCanvasSizeBox;
    QSpinBox *mWidth, *mHeight;
    QComboBox *mTheme;
    QDialogButtonBox *mButtons;
};

} // namespace sc
