# SPDX-License-Identifier: GPL-3.0-or-later
# The Coach engine and the planbase model: Qt6::Core and Eigen only.
add_library(sc_engine STATIC
    model/action.cpp model/action.h
    selection/actioncontext.cpp selection/actioncontext.h
    selection/beta22.cpp selection/beta22.h
    selection/betasampling.cpp selection/betasampling.h
    model/binding.h
    applicability/alldifferent.cpp applicability/alldifferent.h
    applicability/cliquebound.cpp applicability/cliquebound.h
    selection/coach.cpp selection/coach.h
    selection/coachmap.cpp selection/coachmap.h
    selection/changedetector.cpp selection/changedetector.h
    selection/coachoptions.cpp selection/coachoptions.h
    applicability/compiledplan.cpp applicability/compiledplan.h
    applicability/consistency.cpp applicability/consistency.h
    model/condition.cpp model/condition.h
    io/diagnostic.cpp io/diagnostic.h
    execution/executor.cpp execution/executor.h
    execution/ballwatcher.cpp execution/ballwatcher.h
    execution/planrun.cpp execution/planrun.h
    selection/selectioncycle.cpp selection/selectioncycle.h
    execution/playevent.cpp execution/playevent.h
    applicability/explanation.cpp applicability/explanation.h
    selection/expert.cpp selection/expert.h
    model/field.cpp model/field.h
    io/fieldio.cpp io/fieldio.h
    model/gamestate.cpp model/gamestate.h
    selection/memory.cpp selection/memory.h
    io/memoryio.cpp io/memoryio.h
    io/memoryfilename.cpp io/memoryfilename.h
    io/memorystore.cpp io/memorystore.h
    io/memorysync.cpp io/memorysync.h
    io/memorywriter.cpp io/memorywriter.h
    io/messagetext.cpp io/messagetext.h
    model/opponentprofile.cpp model/opponentprofile.h
    model/outcome.cpp model/outcome.h
    applicability/passlinecache.cpp applicability/passlinecache.h
    model/planbase.cpp model/planbase.h
    model/planmirror.cpp model/planmirror.h
    model/planname.cpp model/planname.h
    execution/plantimeline.cpp execution/plantimeline.h
    io/planbasereader.cpp io/planbasereader.h
    io/planbasevalidator.cpp io/planbasevalidator.h
    io/planbasewriter.cpp io/planbasewriter.h
    model/planfilter.cpp model/planfilter.h
    io/readresult.h
    model/regionset.cpp model/regionset.h
    selection/rng.cpp selection/rng.h
    io/savefile.cpp io/savefile.h
    execution/simulator.cpp execution/simulator.h
    model/situation.cpp model/situation.h
    io/situationio.cpp io/situationio.h
    selection/teamcoach.cpp selection/teamcoach.h
    version.cpp version.h
    selection/thompsonsampler.cpp selection/thompsonsampler.h
    applicability/world.cpp applicability/world.h
    model/wrapping.h
    io/xmldocumentreader.cpp io/xmldocumentreader.h
    io/xmldocumentwriter.cpp io/xmldocumentwriter.h
    io/xmlsource.cpp io/xmlsource.h
)
add_library(sc::engine ALIAS sc_engine)
sc_precompile(sc_engine <QVarLengthArray> <QXmlStreamReader> <QXmlStreamWriter>)
# Installed as StrategistCoach::engine (docs/embedding.md): headers under
# include/strategist-coach/engine/, included as "engine/selection/coach.h" here and there.
set_target_properties(sc_engine PROPERTIES
    EXPORT_NAME engine
    OUTPUT_NAME strategist-coach-engine)
target_include_directories(sc_engine PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/strategist-coach>)
# Its headers are C++20 (defaulted operator==, std::popcount): a team's
# project gets the standard from the target, whatever it sets itself.
target_compile_features(sc_engine PUBLIC cxx_std_20)
target_link_libraries(sc_engine
    PUBLIC Qt6::Core Eigen3::Eigen
    PRIVATE $<BUILD_INTERFACE:sc::warnings>)
# The project's own string discipline; a team's code is not held to it.
target_compile_definitions(sc_engine PUBLIC
    $<BUILD_INTERFACE:QT_NO_CAST_FROM_ASCII> $<BUILD_INTERFACE:QT_NO_CAST_TO_ASCII>)

# The version and the git commit, for `coach --version` and the About box.
include(${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake)
if(NOT DEFINED SC_GIT_COMMIT)
    sc_git_commit(SC_GIT_COMMIT ${PROJECT_SOURCE_DIR})
endif()
configure_file(buildinfo.h.in ${CMAKE_CURRENT_BINARY_DIR}/buildinfo/buildinfo.h @ONLY)
target_include_directories(sc_engine PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/buildinfo)

# The CMake package for a team's project: find_package(StrategistCoach 0.1)
# and StrategistCoach::engine. A static library: the agent is one binary
# with nothing of ours to install beside it, only Qt Core to link.
include(CMakePackageConfigHelpers)
set(SC_CMAKE_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/StrategistCoach)
get_target_property(sc_engine_sources sc_engine SOURCES)
set(sc_engine_headers ${sc_engine_sources})
list(FILTER sc_engine_headers INCLUDE REGEX "\\.h$")
install(TARGETS sc_engine EXPORT StrategistCoachTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development)
# Each room's headers in a folder of the same name: "engine/selection/teamcoach.h".
foreach(header IN LISTS sc_engine_headers)
    get_filename_component(room ${header} DIRECTORY)
    install(FILES ${header} COMPONENT Development
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/strategist-coach/engine/${room})
endforeach()
install(EXPORT StrategistCoachTargets NAMESPACE StrategistCoach::
    DESTINATION ${SC_CMAKE_PACKAGE_DIR} COMPONENT Development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/StrategistCoachConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/StrategistCoachConfig.cmake
    INSTALL_DESTINATION ${SC_CMAKE_PACKAGE_DIR})
# 0.x: a minor release may change the API, so 0.1 accepts 0.1.* only.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/StrategistCoachConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/StrategistCoachConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/StrategistCoachConfigVersion.cmake
    DESTINATION ${SC_CMAKE_PACKAGE_DIR} COMPONENT Development)
