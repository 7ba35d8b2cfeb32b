# SPDX-License-Identifier: Apache-2.0
# A downstream project of Sluice's installed libraries (issue 18, item 5): found with
# find_package(Sluice) from an installed prefix (CMAKE_PREFIX_PATH), nothing of the source tree.
# tests/cases/install/run.sh builds and runs it.
cmake_minimum_required(VERSION 3.25)
project(SluiceConsumer LANGUAGES CXX)
find_package(Sluice 0.1 REQUIRED)
add_executable(stepCase stepCase.cpp)
target_link_libraries(stepCase PRIVATE sluice::solvers)
