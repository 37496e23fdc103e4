// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/shell/multilineedit.h"

#include <QApplication>
#include <QKeyEvent>

namespace sc {

MultiLineEdit::MultiLineEdit(const QString &text, QWidget *parent) : QPlainTextEdit(text, parent)
{
    setTabChangesFocus(true);
}

void MultiLineEdit::keyPressEvent(QKeyEvent *event)
{
    const bool enter = event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter;
    if (enter && event->modifiers().testFlag(Qt::ControlModifier)) {
        emit editingFinished();
        event->accept();
        return;
    }
    QPlainTextEdit::keyPressEvent(event);
}

void MultiLineEdit::focusOutEvent(QFocusEvent *event)
{
    QPlainTextEdit::focusOutEvent(event);
    // As QLineEdit: opening the field's own context menu is not leaving it.
    const QWidget *popup = QApplication::activePopupWidget();
    if (event->reason() == Qt::PopupFocusReason && popup && popup->parentWidget() == this)
        return;
    emit editingFinished();
}

} // namespace sc
