# SPDX-License-Identifier: GPL-3.0-or-later
# What makes the programs install like any other: the MIME types of the
# documents, the AppStream metainfo and the man pages. (The desktop entry
# and the icon are installed with the Strategist, app/strategist.)

install(FILES strategist-coach-mime.xml
    DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME strategist-coach.xml)

# The component ID is reverse DNS under a domain nobody can own:
# strategist.example.invalid (.invalid is reserved for good, RFC 6761). The
# project has no domain of its own, and a hosting name (io.github.NAME) or
# a guessed one would be somebody else's and could collide with a real
# project; AppStream only notes that it does not know the TLD (an info,
# cid-maybe-not-rdns). A project that gets a domain changes it here, in the
# file's name and in tests/package/deb_test.cmake.
set(SC_METAINFO_URL "")
if(SC_PACKAGE_HOMEPAGE)
    set(SC_METAINFO_URL "  <url type=\"homepage\">${SC_PACKAGE_HOMEPAGE}</url>\n")
endif()
configure_file(invalid.example.strategist.metainfo.xml.in
    ${CMAKE_CURRENT_BINARY_DIR}/invalid.example.strategist.metainfo.xml @ONLY)
if(TARGET strategist)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/invalid.example.strategist.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
endif()

# A sanitizer build (SC_BUILD_FUZZERS) is for the fuzz targets, not to
# install: it would run an instrumented coach for the man pages. The man
# page lists every command's options, read from coach and its helpers.
if(SC_BUILD_FUZZERS OR NOT TARGET coach-render OR NOT TARGET coach-ssl)
    return()
endif()
# coach(1) and strategist(1) from man/manpages.txt, with coach's commands
# read from the built program; compressed as Debian wants them.
set(SC_MAN_DIR ${CMAKE_CURRENT_BINARY_DIR}/man)
set(SC_MAN_PAGES ${SC_MAN_DIR}/coach.1 ${SC_MAN_DIR}/strategist.1)
find_program(SC_GZIP gzip)
set(sc_man_outputs ${SC_MAN_PAGES})
set(sc_man_compress)
if(SC_GZIP)
    set(sc_man_outputs ${SC_MAN_DIR}/coach.1.gz ${SC_MAN_DIR}/strategist.1.gz)
    set(sc_man_compress COMMAND ${SC_GZIP} -9nkf ${SC_MAN_PAGES})
endif()
add_custom_command(OUTPUT ${sc_man_outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SC_MAN_DIR}
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/man/manpages.txt
            -DCOACH=$<TARGET_FILE:coach> -DOUT_DIR=${SC_MAN_DIR} -DVERSION=${PROJECT_VERSION}
            -P ${PROJECT_SOURCE_DIR}/cmake/ManPages.cmake
    ${sc_man_compress}
    DEPENDS man/manpages.txt ${PROJECT_SOURCE_DIR}/cmake/ManPages.cmake coach coach-render coach-ssl
    COMMENT "Writing the man pages coach.1 and strategist.1"
    VERBATIM)
add_custom_target(man-pages ALL DEPENDS ${sc_man_outputs})
list(GET sc_man_outputs 0 sc_coach_man)
install(FILES ${sc_coach_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
if(TARGET strategist)
    list(GET sc_man_outputs 1 sc_strategist_man)
    install(FILES ${sc_strategist_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
