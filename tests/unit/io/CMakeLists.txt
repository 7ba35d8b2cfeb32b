# SPDX-License-Identifier: Apache-2.0
sluice_unit_test(io test_ParticleFile.cpp test_CaseFiles.cpp)
target_link_libraries(test_io PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOParallelXML)
target_compile_definitions(test_io PRIVATE SLUICE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
