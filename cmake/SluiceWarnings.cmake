# SPDX-License-Identifier: Apache-2.0
# sluice_set_warnings(<target>): the project's warning set, on a target rather than globally.
function(sluice_set_warnings target)
    # -Wno-restrict: GCC 12 reports false positives inside std::string at -O3.
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-restrict)
    if(SLUICE_NATIVE)
        target_compile_options(${target} PRIVATE -march=native)
    endif()
endfunction()
