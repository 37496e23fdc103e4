// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPlainTextEdit>

namespace sc {

/// A plain-text field of a few lines that says when typing is done, as
/// QLineEdit does with editingFinished(): when it loses the keyboard and on
/// Ctrl+Enter (Enter alone starts a new line). Tab moves to the next field.
/// Fields that apply a whole value at once (a step's note) use it, so that
/// one edit is one undo step and half-typed text never reaches the document.
class MultiLineEdit : public QPlainTextEdit
{
    Q_OBJECT
public:
    explicit MultiLineEdit(const QString &text = {}, QWidget *parent = nullptr);

signals:
    /// Typing is done: Ctrl+Enter, or the focus went elsewhere (not to this
    /// field's own context menu).
    void editingFinished();

protected:
    void keyPressEvent(QKeyEvent *event) override;
    void focusOutEvent(QFocusEvent *event) override;
};

} // namespace sc
