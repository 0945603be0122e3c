# io: the framework-free input/output layer shared by src/lbm, src/dem, the
# coupling library and the tools (never includes OpenFOAM)
add_library(io INTERFACE)
target_include_directories(io INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(io INTERFACE cxx_std_17)
