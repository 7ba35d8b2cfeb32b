# Physical models. Header-only so far (the equation of state); models with sources join later.
add_library(sluice_models INTERFACE)
add_library(sluice::models ALIAS sluice_models)
target_include_directories(sluice_models INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_compile_features(sluice_models INTERFACE cxx_std_20)
