# SPDX-License-Identifier: GPL-3.0-or-later
# The simulated defenders (docs/formats.md, "Simulated opponents:
# behaviours"): pure geometry on sim/robotcommand.h, no physics, so the
# engine is all they need.
add_library(sc_sim_defence STATIC
    assignment.cpp assignment.h
    controller.cpp controller.h
    defence.cpp defence.h
    keeper.cpp keeper.h
    marker.cpp marker.h
    presser.cpp presser.h
    stand.h
    steering.cpp steering.h
    viewhistory.cpp viewhistory.h
    zone.cpp zone.h
    ${PROJECT_SOURCE_DIR}/sim/robotcommand.h
)
add_library(sc::sim_defence ALIAS sc_sim_defence)
target_link_libraries(sc_sim_defence
    PUBLIC sc::engine
    PRIVATE sc::warnings)
sc_precompile(sc_sim_defence <deque> <map> <set>)
