# SPDX-License-Identifier: GPL-3.0-or-later
# The field canvas widget: FieldRenderer in a QOpenGLWidget on desktops with
# OpenGL 3.3, through OSMesa everywhere else.
add_library(sc_canvas STATIC
    canvasinputhandler.cpp canvasinputhandler.h
    fieldcanvas.cpp fieldcanvas.h
    glcanvasview.cpp glcanvasview.h
)
add_library(sc::canvas ALIAS sc_canvas)
target_link_libraries(sc_canvas
    PUBLIC sc::render Qt6::Widgets
    PRIVATE sc::warnings Qt6::OpenGLWidgets)
