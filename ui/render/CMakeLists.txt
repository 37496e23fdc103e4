# SPDX-License-Identifier: GPL-3.0-or-later
# The one field renderer (OpenGL 3.3 core) and its offscreen target.
# Qt6::Gui and OSMesa only, no Widgets: the `coach-render` helper (which
# `coach render` and `coach map --output` run) links it, besides the canvas.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
    pkg_check_modules(OSMesa IMPORTED_TARGET osmesa)
endif()
if(NOT TARGET PkgConfig::OSMesa)
    find_library(OSMESA_LIBRARY NAMES OSMesa OSMesa32 REQUIRED)
    find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
    add_library(PkgConfig::OSMesa UNKNOWN IMPORTED)
    set_target_properties(PkgConfig::OSMesa PROPERTIES
        IMPORTED_LOCATION ${OSMESA_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${OSMESA_INCLUDE_DIR})
endif()

add_library(sc_render STATIC
    paint/arrowpainter.cpp paint/arrowpainter.h
    paint/boardpainter.cpp paint/boardpainter.h
    scene/coachmapscene.cpp scene/coachmapscene.h
    gl/bundledfont.cpp gl/bundledfont.h
    gl/fieldrenderer.cpp gl/fieldrenderer.h
    scene/fieldscene.h
    gl/glfunctions.cpp gl/glfunctions.h
    gl/glprogram.cpp gl/glprogram.h
    gl/glyphatlas.cpp gl/glyphatlas.h
    gl/guiapplication.cpp gl/guiapplication.h
    gl/offscreenrenderer.cpp gl/offscreenrenderer.h
    paint/overlaypainter.cpp paint/overlaypainter.h
    scene/planscene.cpp scene/planscene.h
    scene/planwording.cpp scene/planwording.h
    playbookwriter.cpp playbookwriter.h
    renderjobs.cpp renderjobs.h
    scene/renderstyle.cpp scene/renderstyle.h
    scene/scenelayout.cpp scene/scenelayout.h
    paint/scenepainter.cpp paint/scenepainter.h
    gl/shaders.cpp gl/shaders.h
    gl/shapebatch.cpp gl/shapebatch.h
    scene/situationscene.cpp scene/situationscene.h
    scene/theme.cpp scene/theme.h
    paint/vectorpainter.cpp paint/vectorpainter.h
    scene/viewtransform.cpp scene/viewtransform.h
)
add_library(sc::render ALIAS sc_render)
sc_precompile(sc_render <QColor> <QImage> <QPainter> <QPointF> <QRectF> <QSizeF>)
target_link_libraries(sc_render
    PUBLIC sc::engine Qt6::Gui
    PRIVATE sc::warnings PkgConfig::OSMesa)

# The bundled font, compiled in so that every machine draws the same text.
set(SC_FONT_DIR ${PROJECT_SOURCE_DIR}/resources/fonts)
qt_add_resources(sc_render sc_render_fonts
    PREFIX /sc/fonts
    BASE ${SC_FONT_DIR}
    FILES ${SC_FONT_DIR}/DejaVuSans.ttf ${SC_FONT_DIR}/DejaVuSans-Bold.ttf)

add_subdirectory(bench)
