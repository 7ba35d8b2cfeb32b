# Time integration (header-only so far: leapfrog and symplectic Euler).
add_library(sluice_integration INTERFACE)
add_library(sluice::integration ALIAS sluice_integration)
target_include_directories(sluice_integration INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sluice_integration INTERFACE sluice::particles)
