add_library(sluice_core
    Application.cpp
    Dictionary.cpp
    InputError.cpp
    Log.cpp
    Strings.cpp
    Time.cpp
)
add_library(sluice::core ALIAS sluice_core)
target_include_directories(sluice_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sluice_core PUBLIC yaml-cpp Eigen3::Eigen)
sluice_set_warnings(sluice_core)
