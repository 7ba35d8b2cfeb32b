# SPDX-License-Identifier: Apache-2.0
add_library(sluice_generation ParticleGenerator.cpp Shapes.cpp)
add_library(sluice::generation ALIAS sluice_generation)
target_include_directories(sluice_generation PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sluice_generation PUBLIC sluice::core sluice::io sluice::particles sluice::models)
sluice_set_warnings(sluice_generation)
