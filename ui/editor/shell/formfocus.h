// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

class QFormLayout;

namespace sc {

/// Where the keyboard was in a form before a rebuild: the field's row and
/// the text cursor, so that typing goes on in the new widgets (a rebuild
/// deletes the focused widget, and keys would reach the tool shortcuts).
struct FormFocus
{
    int row = -1;
    int cursor = -1;
};

/// The row of @p form whose field holds the focus, if any.
FormFocus formFocus(QFormLayout *form);
/// Gives the focus back to the field in the same row (and its text cursor).
void restoreFormFocus(QFormLayout *form, const FormFocus &focus);

} // namespace sc
