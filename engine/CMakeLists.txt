# SPDX-License-Identifier: GPL-3.0-or-later
# The Coach engine and the planbase model: Qt6::Core and Eigen only.
add_library(sc_engine STATIC
    action.cpp action.h
    binding.h
    condition.cpp condition.h
    diagnostic.cpp diagnostic.h
    field.cpp field.h
    memory.cpp memory.h
    planbase.cpp planbase.h
    regionset.cpp regionset.h
    situation.cpp situation.h
)
add_library(sc::engine ALIAS sc_engine)
target_include_directories(sc_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sc_engine
    PUBLIC Qt6::Core Eigen3::Eigen
    PRIVATE sc::warnings)
target_compile_definitions(sc_engine PUBLIC QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
