# SPDX-License-Identifier: GPL-3.0-or-later
# Frame times of the renderer through OSMesa; run by hand, never by ctest.
qt_add_executable(bench_render bench_render.cpp)
set_target_properties(bench_render PROPERTIES MACOSX_BUNDLE OFF)
target_link_libraries(bench_render PRIVATE sc::render sc::warnings)
