# SPDX-License-Identifier: Apache-2.0
sluice_unit_test(generation test_ParticleGenerator.cpp)
target_compile_definitions(test_generation PRIVATE SLUICE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
