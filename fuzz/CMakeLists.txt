# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (fuzz/README.md), built by the sanitize preset with clang-14, ASan and UBSan.
# The libraries the targets read through (core, io, generation) and the targets themselves are
# compiled with libFuzzer's coverage instrumentation; the solvers are not, so that the unit and
# case tests of the same build run at the sanitizers' speed alone.
foreach(library sluice_core sluice_io sluice_generation)
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
foreach(target fuzzDictionary fuzzCaseDictionaries fuzzParticleFile fuzzSurface)
    add_executable(${target} ${target}.cpp)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${target} PRIVATE sluice::core sluice::io sluice::generation)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
