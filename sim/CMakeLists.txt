# SPDX-License-Identifier: GPL-3.0-or-later
# Plans played in physics (docs/simulation.md): the ODE world, the skills
# that turn plan actions into robot commands, the defending opponents and
# the episode runner that judges each episode with the engine's PlanRun.
# Never a dependency of the engine or of `coach` itself: coach-sim links it.
add_subdirectory(defence)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

add_library(sc_sim STATIC
    robotcommand.h
    physics/physicsoptions.h
    physics/ballmodel.cpp physics/ballmodel.h
    physics/physicsworld.cpp physics/physicsworld.h
    skills/motion.cpp skills/motion.h
    skills/planskills.cpp skills/planskills.h
    episode/episode.cpp episode/episode.h
    episode/episodesource.cpp episode/episodesource.h
    episode/episodetally.cpp episode/episodetally.h
)
add_library(sc::sim ALIAS sc_sim)
target_link_libraries(sc_sim PUBLIC sc::engine sc::sim_defence PRIVATE PkgConfig::ODE sc::warnings)
sc_precompile(sc_sim)

# The recorder writes SSL logs (`coach play --record`): protobuf, so a
# library of its own that only coach-sim links.
if(SC_BUILD_SSL)
    add_library(sc_sim_record STATIC episode/recorder.cpp episode/recorder.h)
    add_library(sc::sim_record ALIAS sc_sim_record)
    target_link_libraries(sc_sim_record PUBLIC sc::sim PRIVATE sc::ssl sc::warnings)
endif()
