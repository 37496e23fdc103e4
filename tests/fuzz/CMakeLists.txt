# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets for the readers (SC_BUILD_FUZZERS=ON, clang only; run
# them with scripts/fuzz.sh). Not part of the default test run.
foreach(target planbase situation memory opponent)
    add_executable(fuzz_${target} fuzz_${target}.cpp fuzzcommon.h)
    target_link_libraries(fuzz_${target} PRIVATE sc::engine sc::warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The SSL log reader with the world model and the live Coach behind it.
add_executable(fuzz_ssllog fuzz_ssllog.cpp fuzzcommon.h)
target_link_libraries(fuzz_ssllog PRIVATE sc::ssl sc::warnings)
target_link_options(fuzz_ssllog PRIVATE -fsanitize=fuzzer)
