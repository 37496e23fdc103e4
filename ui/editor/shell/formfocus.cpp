// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/shell/formfocus.h"

#include <QApplication>
#include <QFormLayout>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextCursor>

#include <algorithm>

namespace sc {

namespace {

QWidget *fieldAt(QFormLayout *form, int row)
{
    QLayoutItem *item = form->itemAt(row, QFormLayout::FieldRole);
    return item ? item->widget() : nullptr;
}

} // namespace

FormFocus formFocus(QFormLayout *form)
{
    QWidget *focus = QApplication::focusWidget();
    for (int row = 0; focus && row < form->rowCount(); ++row) {
        QWidget *field = fieldAt(form, row);
        if (!field || (field != focus && !field->isAncestorOf(focus)))
            continue;
        if (auto *line = qobject_cast<QLineEdit *>(focus))
            return {row, line->cursorPosition()};
        if (auto *text = qobject_cast<QPlainTextEdit *>(focus))
            return {row, text->textCursor().position()};
        return {row, -1};
    }
    return {};
}

void restoreFormFocus(QFormLayout *form, const FormFocus &focus)
{
    QWidget *field = focus.row >= 0 ? fieldAt(form, focus.row) : nullptr;
    if (!field)
        return;
    // The layout shows new fields later; a hidden widget takes no focus.
    field->show();
    if (field->focusPolicy() == Qt::NoFocus)
        for (auto *child : field->findChildren<QWidget *>())
            if (child->focusPolicy() != Qt::NoFocus) {
                field = child;
                break;
            }
    field->setFocus(Qt::OtherFocusReason);
    if (auto *line = qobject_cast<QLineEdit *>(field); line && focus.cursor >= 0)
        line->setCursorPosition(focus.cursor);
    if (auto *text = qobject_cast<QPlainTextEdit *>(field); text && focus.cursor >= 0) {
        QTextCursor cursor = text->textCursor();
        cursor.setPosition(std::min(focus.cursor, int(text->toPlainText().size())));
        text->setTextCursor(cursor);
    }
}

} // namespace sc
