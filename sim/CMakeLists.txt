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
)
add_library(sc::sim ALIAS sc_sim)
target_link_libraries(sc_sim PUBLIC sc::engine sc::sim_defence PRIVATE PkgConfig::ODE sc::warnings)
sc_precompile(sc_sim)
