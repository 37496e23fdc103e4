// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"

#include <QPointF>
#include <Qt>

class QKeyEvent;

namespace sc {

/// A mouse event on the canvas, already mapped to the field.
struct CanvasMouseEvent
{
    Vec2 field = Vec2::Zero(); ///< mm
    int region = 0;            ///< 1..80, 0 outside the field
    QPointF widgetPos;
    Qt::MouseButton button = Qt::NoButton; ///< the button that changed (none for moves)
    Qt::MouseButtons buttons;              ///< buttons held
    Qt::KeyboardModifiers modifiers;
};

/// What the editor's tools implement to receive the canvas's input. The
/// canvas keeps the middle button (pan) and the wheel (zoom) for itself and
/// forwards left and right buttons, moves and keys here.
class CanvasInputHandler
{
public:
    virtual ~CanvasInputHandler();
    virtual void mousePressed(const CanvasMouseEvent &) {}
    virtual void mouseMoved(const CanvasMouseEvent &) {}
    virtual void mouseReleased(const CanvasMouseEvent &) {}
    virtual void mouseDoubleClicked(const CanvasMouseEvent &) {}
    /// Return true if the key was used; otherwise the canvas may use it.
    virtual bool keyPressed(QKeyEvent *) { return false; }
    /// A key let go (a modifier that changes what a click would do).
    virtual bool keyReleased(QKeyEvent *) { return false; }
    virtual void hoverLeft() {}
};

} // namespace sc
