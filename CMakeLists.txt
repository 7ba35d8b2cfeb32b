# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(Sluice VERSION 0.1.0 DESCRIPTION "Smoothed particle hydrodynamics in OpenFOAM-style cases"
        LANGUAGES C CXX) # C: for OpenMP::OpenMP_C, which SUNDIALS::nvecopenmp links

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SLUICE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SLUICE_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(SLUICE_BUILD_VALIDATION "Build the validation tests (with SLUICE_BUILD_TESTS)" ON)
option(SLUICE_NATIVE "Tune for this CPU (-march=native); for benchmarks only" OFF)
option(SLUICE_FUZZ "Build the libFuzzer targets of fuzz/ (clang; the sanitize preset)" OFF)

# Every executable (applications, tests, benchmarks) lands in <build>/bin, which the case tests
# put first on PATH; ./Allwmake installs the applications into <source>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# No code reads errno after a math function: without it, sqrt is one instruction, not an
# instruction and a branch to the library for negative arguments in every pair loop.
add_compile_options(-fno-math-errno)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SluiceWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS C CXX)
find_package(yaml-cpp REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonComputationalGeometry
    FiltersCore FiltersGeneral FiltersModeling FiltersSources IOCore IOGeometry IOLegacy IOPLY IOXML
    IOXMLParser IOParallelXML)
find_package(SUNDIALS REQUIRED)
# Parallel runs (src/parallel): Open MPI and Zoltan.
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Zoltan REQUIRED)

add_subdirectory(src)
add_subdirectory(applications)
include(SluiceInstall)

if(SLUICE_FUZZ)
    add_subdirectory(fuzz)
endif()

if(SLUICE_BUILD_BENCH)
    add_subdirectory(bench)
endif()

if(SLUICE_BUILD_TESTS)
    find_package(GTest REQUIRED)
    enable_testing()
    add_subdirectory(tests)
endif()
