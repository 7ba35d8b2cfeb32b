add_subdirectory(utilities/particleGen)
add_subdirectory(utilities/checkCase)
