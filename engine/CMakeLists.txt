# SPDX-License-Identifier: GPL-3.0-or-later
# The Coach engine and the planbase model: Qt6::Core and Eigen only.
add_library(sc_engine STATIC
    action.cpp action.h
    actioncontext.cpp actioncontext.h
    beta22.cpp beta22.h
    betasampling.cpp betasampling.h
    binding.h
    alldifferent.cpp alldifferent.h
    cliquebound.cpp cliquebound.h
    coach.cpp coach.h
    coachmap.cpp coachmap.h
    changedetector.cpp changedetector.h
    coachoptions.cpp coachoptions.h
    compiledplan.cpp compiledplan.h
    consistency.cpp consistency.h
    condition.cpp condition.h
    diagnostic.cpp diagnostic.h
    executor.cpp executor.h
    ballwatcher.cpp ballwatcher.h
    planrun.cpp planrun.h
    selectioncycle.cpp selectioncycle.h
    playevent.cpp playevent.h
    explanation.cpp explanation.h
    expert.cpp expert.h
    field.cpp field.h
    fieldio.cpp fieldio.h
    gamestate.cpp gamestate.h
    memory.cpp memory.h
    memoryio.cpp memoryio.h
    memoryfilename.cpp memoryfilename.h
    memorystore.cpp memorystore.h
    memorysync.cpp memorysync.h
    memorywriter.cpp memorywriter.h
    messagetext.cpp messagetext.h
    opponentprofile.cpp opponentprofile.h
    outcome.cpp outcome.h
    passlinecache.cpp passlinecache.h
    planbase.cpp planbase.h
    planmirror.cpp planmirror.h
    planname.cpp planname.h
    plantimeline.cpp plantimeline.h
    planbasereader.cpp planbasereader.h
    planbasevalidator.cpp planbasevalidator.h
    planbasewriter.cpp planbasewriter.h
    planfilter.cpp planfilter.h
    readresult.h
    regionset.cpp regionset.h
    rng.cpp rng.h
    savefile.cpp savefile.h
    simulator.cpp simulator.h
    situation.cpp situation.h
    situationio.cpp situationio.h
    teamcoach.cpp teamcoach.h
    version.cpp version.h
    thompsonsampler.cpp thompsonsampler.h
    world.cpp world.h
    wrapping.h
    xmldocumentreader.cpp xmldocumentreader.h
    xmldocumentwriter.cpp xmldocumentwriter.h
    xmlsource.cpp xmlsource.h
)
add_library(sc::engine ALIAS sc_engine)
sc_precompile(sc_engine <QVarLengthArray> <QXmlStreamReader> <QXmlStreamWriter>)
# Installed as StrategistCoach::engine (docs/embedding.md): headers under
# include/strategist-coach/engine/, included as "engine/coach.h" here and there.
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
install(FILES ${sc_engine_headers}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/strategist-coach/engine COMPONENT Development)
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
