# io: the framework-free input/output layer shared by src/lbm, src/dem, the
# coupling library and the tools (never includes OpenFOAM)
find_package(nlohmann_json 3.9 REQUIRED)
# HDF5 C API for the series writer (FindHDF5 probes the wrappers with a C
# test program)
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(io STATIC
    caseSchema.cpp
    hdf5Series.cpp
    xdmfIndex.cpp
)
target_include_directories(io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(io PUBLIC cxx_std_17)
# Public: caseSchema.hpp takes nlohmann::json
target_link_libraries(io PUBLIC nlohmann_json::nlohmann_json)
# Public: the lbm and dem tests read the HDF5 output back
target_include_directories(io PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(io PUBLIC ${HDF5_C_LIBRARIES})
