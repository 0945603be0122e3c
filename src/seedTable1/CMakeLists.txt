# The seed paper's Table 1 conventions (particle counts, porosities, flow
# states), header-only
add_library(seedTable1 INTERFACE)
target_include_directories(seedTable1 INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seedTable1 INTERFACE correlations io)
