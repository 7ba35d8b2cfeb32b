add_executable(checkCase checkCase.cpp)
target_link_libraries(checkCase PRIVATE sluice::io sluice::core sluice::kernels)
sluice_set_warnings(checkCase)
install(TARGETS checkCase RUNTIME DESTINATION bin)
