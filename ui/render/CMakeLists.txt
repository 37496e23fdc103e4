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
    arrowpainter.cpp arrowpainter.h
    boardpainter.cpp boardpainter.h
    coachmapscene.cpp coachmapscene.h
    bundledfont.cpp bundledfont.h
    fieldrenderer.cpp fieldrenderer.h
    fieldscene.h
    glfunctions.cpp glfunctions.h
    glprogram.cpp glprogram.h
    glyphatlas.cpp glyphatlas.h
    guiapplication.cpp guiapplication.h
    offscreenrenderer.cpp offscreenrenderer.h
    overlaypainter.cpp overlaypainter.h
    planscene.cpp planscene.h
    planwording.cpp planwording.h
    playbookwriter.cpp playbookwriter.h
    renderjobs.cpp renderjobs.h
    renderstyle.cpp renderstyle.h
    scenelayout.cpp scenelayout.h
    scenepainter.cpp scenepainter.h
    shaders.cpp shaders.h
    shapebatch.cpp shapebatch.h
    situationscene.cpp situationscene.h
    theme.cpp theme.h
    vectorpainter.cpp vectorpainter.h
    viewtransform.cpp viewtransform.h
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
