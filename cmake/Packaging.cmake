# SPDX-License-Identifier: GPL-3.0-or-later
# `cpack` (run in the build directory) makes the Debian packages:
#   strategist-coach      coach, coach-render, coach-ssl, the Strategist, the
#                         planbases, desktop entry, icon, MIME types, metainfo,
#                         man pages
#   strategist-coach-dev  the engine for a team's own software (docs/embedding.md)
# Dependencies come from dpkg-shlibdeps (dpkg-dev), run on the binaries.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME strategist-coach)
set(CPACK_PACKAGE_VENDOR "Strategist & Coach")
set(CPACK_PACKAGE_CONTACT "Strategist & Coach maintainers <maintainers@example.invalid>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/COPYING)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL Runtime Development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${PROJECT_HOMEPAGE_URL})

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME strategist-coach)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
# Desktop databases (MIME types, icons) are refreshed by Debian's triggers.
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "Robot-soccer tactics board (Strategist) and plan-selecting Coach (coach)\n"
    "Draw offensive plans for RoboCup Small Size League teams; the Coach finds the\n"
    "plans applicable in a game situation, assesses them from what it learnt and\n"
    "picks one.")

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME strategist-coach-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "qt6-base-dev (>= 6.4), libeigen3-dev (>= 3.3)")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "The Coach engine of Strategist & Coach for a team's own software\n"
    "A static C++ library, its headers and a CMake package:\n"
    "find_package(StrategistCoach 0.1) and StrategistCoach::engine.")

include(CPack)
