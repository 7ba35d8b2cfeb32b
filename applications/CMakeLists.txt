add_subdirectory(utilities/particleGen)
add_subdirectory(utilities/checkCase)
add_subdirectory(solvers/wcsphSolver)
add_subdirectory(solvers/iisphSolver)
