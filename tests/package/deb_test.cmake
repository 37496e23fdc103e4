# SPDX-License-Identifier: GPL-3.0-or-later
# tst_deb_package: make the Debian packages with cpack, unpack
# strategist-coach into a temporary root with dpkg -x, check its
# dependencies and desktop files, and run the unpacked coach on the
# unpacked planbases (validate; render, which runs the unpacked coach-render;
# replay --help, which runs the unpacked coach-ssl).
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DCPACK=... -P deb_test.cmake
cmake_policy(VERSION 3.25)
function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
    endif()
    set(out "${out}" PARENT_SCOPE)
endfunction()
# expect("A STREQUAL B" "why"): the condition as if() reads it.
function(expect condition message)
    cmake_language(EVAL CODE
        "if(${condition})\nelse()\nmessage(FATAL_ERROR [==[${message}]==])\nendif()")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
run(${CPACK} -G DEB --config ${BUILD_DIR}/CPackConfig.cmake -B ${WORK_DIR}/out)
file(GLOB deb ${WORK_DIR}/out/strategist-coach_*.deb)
file(GLOB dev ${WORK_DIR}/out/strategist-coach-dev_*.deb)
expect(deb "no strategist-coach_*.deb in ${WORK_DIR}/out")
expect(dev "no strategist-coach-dev_*.deb in ${WORK_DIR}/out")

# Dependencies from dpkg-shlibdeps: Qt Core (every binary) at least.
run(dpkg-deb -f ${deb} Depends)
string(STRIP "${out}" depends)
message(STATUS "Depends: ${depends}")
expect(depends "the package has no Depends")
string(FIND "${depends}" "libqt6core6" at)
expect("NOT at EQUAL -1" "Depends does not name libqt6core6: ${depends}")
run(dpkg-deb -f ${deb} Package)
string(STRIP "${out}" name)
expect("name STREQUAL \"strategist-coach\"" "the package is called '${name}'")

set(root ${WORK_DIR}/root)
run(dpkg -x ${deb} ${root})
foreach(f bin/coach bin/strategist libexec/strategist-coach/coach-render
          libexec/strategist-coach/coach-ssl
          share/applications/strategist.desktop share/icons/hicolor/scalable/apps/strategist.svg
          share/mime/packages/strategist-coach.xml
          share/metainfo/invalid.example.strategist.metainfo.xml
          share/man/man1/coach.1.gz share/man/man1/strategist.1.gz
          share/strategist-coach/planbases/ssl-offense.planbase.xml)
    expect("EXISTS ${root}/usr/${f}" "the package has no /usr/${f}")
endforeach()
# Nothing for developers in the user's package.
expect("NOT EXISTS ${root}/usr/include" "strategist-coach installs headers")

# A double-click on a planbase opens the Strategist.
file(READ ${root}/usr/share/applications/strategist.desktop desktop)
expect("desktop MATCHES \"MimeType=[^\\n]*application/x-strategist-planbase\\\\+xml\""
       "the desktop entry does not open planbases")
find_program(UPDATE_MIME update-mime-database)
if(UPDATE_MIME)
    file(MAKE_DIRECTORY ${WORK_DIR}/mime/packages)
    file(COPY ${root}/usr/share/mime/packages/strategist-coach.xml
        DESTINATION ${WORK_DIR}/mime/packages)
    run(${UPDATE_MIME} ${WORK_DIR}/mime)
    file(READ ${WORK_DIR}/mime/globs2 globs)
    expect("globs MATCHES \"application/x-strategist-planbase\\\\+xml:\\\\*\\\\.planbase\\\\.xml\""
           "no *.planbase.xml glob: ${globs}")
    expect("globs MATCHES \"application/x-strategist-situation\\\\+xml:\\\\*\\\\.situation\\\\.xml\""
           "no *.situation.xml glob: ${globs}")
endif()
find_program(APPSTREAMCLI appstreamcli)
if(APPSTREAMCLI)
    run(${APPSTREAMCLI} validate --no-net
        ${root}/usr/share/metainfo/invalid.example.strategist.metainfo.xml)
endif()
# The man page lists the commands the program has.
run(gzip -dc ${root}/usr/share/man/man1/coach.1.gz)
expect("out MATCHES \"\\\\.TH COACH 1\" AND out MATCHES \"coach validate\"
        AND out MATCHES \"coach map\" AND out MATCHES \"coach replay\""
       "coach.1 lacks its title or commands:\n${out}")

# The unpacked programs, on the unpacked planbases.
file(GLOB planbases ${root}/usr/share/strategist-coach/planbases/*.planbase.xml)
run(${root}/usr/bin/coach validate ${planbases})
message(STATUS "coach validate:\n${out}")
expect("out MATCHES \"ssl-offense.planbase.xml\"" "validate said: ${out}")
run(${root}/usr/bin/coach --version)
expect("out MATCHES \"^coach [0-9]+\\\\.[0-9]+\\\\.[0-9]+\\ncommit: \"" "--version said: ${out}")
set(png ${WORK_DIR}/drawn.png)
run(${CMAKE_COMMAND} -E env --unset=SC_COACH_RENDER
    ${root}/usr/bin/coach render ${root}/usr/share/strategist-coach/planbases/ssl-offense.planbase.xml
    --plan left-underlap --output ${png} --size 320x200)
expect("EXISTS ${png}" "the unpacked coach render wrote no picture")
run(${CMAKE_COMMAND} -E env --unset=SC_COACH_SSL ${root}/usr/bin/coach replay --help)
expect("out MATCHES \"^Usage: coach replay LOG\"" "the unpacked coach replay --help said: ${out}")
