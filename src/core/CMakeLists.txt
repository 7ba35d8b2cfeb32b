# SPDX-License-Identifier: Apache-2.0
# The git commit of a build from a checkout, for -version, the banner and particles.vtp. CMake
# runs again when HEAD or the branch it names moves, so the commit stays that of the sources.
set(SLUICE_GIT_COMMIT "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE SLUICE_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --symbolic-full-name HEAD
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE sluice_git_ref OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/.git/HEAD")
    foreach(watched "${PROJECT_SOURCE_DIR}/.git/${sluice_git_ref}" "${PROJECT_SOURCE_DIR}/.git/packed-refs")
        if(sluice_git_ref AND EXISTS "${watched}")
            set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${watched}")
        endif()
    endforeach()
endif()
configure_file(Version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/Version.cpp @ONLY)

add_library(sluice_core
    Application.cpp
    Clock.cpp
    Dictionary.cpp
    InputError.cpp
    Log.cpp
    Memory.cpp
    Strings.cpp
    Time.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/Version.cpp
)
add_library(sluice::core ALIAS sluice_core)
target_include_directories(sluice_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include/sluice>)
target_link_libraries(sluice_core PUBLIC yaml-cpp Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
sluice_set_warnings(sluice_core)
