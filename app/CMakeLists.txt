# SPDX-License-Identifier: GPL-3.0-or-later
add_subdirectory(coach)
if(SC_BUILD_GUI)
    add_subdirectory(strategist)
endif()
