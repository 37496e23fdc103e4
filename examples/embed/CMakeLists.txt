# SPDX-License-Identifier: GPL-3.0-or-later
# A team's agent using the installed Coach:
#   cmake -S examples/embed -B build/embed -DCMAKE_PREFIX_PATH=/where/it/is/installed
cmake_minimum_required(VERSION 3.25)
project(embed-agent LANGUAGES CXX)
# No CMAKE_CXX_STANDARD: StrategistCoach::engine requires C++20 itself.

find_package(StrategistCoach 0.1 REQUIRED)

add_executable(agent agent.cpp)
target_link_libraries(agent PRIVATE StrategistCoach::engine)
