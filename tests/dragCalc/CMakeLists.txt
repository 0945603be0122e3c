# Tests of dragCalc: unit tests of its pure parts (CSV reader, Table 1
# conventions) and end-to-end tests that run the built binary.
set(dragCalcDir ${CMAKE_SOURCE_DIR}/applications/utilities/dragCalc)
# The seed paper's Table 1 (validation/seedTable1/table1.csv)
set(table1Csv ${CMAKE_SOURCE_DIR}/validation/seedTable1/table1.csv)

add_executable(TestDragCalcUnits TestCsvReader.cpp)
target_include_directories(TestDragCalcUnits PRIVATE ${dragCalcDir})
target_link_libraries(TestDragCalcUnits PRIVATE correlations seedTable1 GTest::gtest_main)
target_compile_definitions(TestDragCalcUnits PRIVATE TABLE1_CSV="${table1Csv}")
gtest_discover_tests(TestDragCalcUnits
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} TEST_PREFIX dragCalc.)

add_executable(TestDragCalcCli TestDragCalcCli.cpp)
target_include_directories(TestDragCalcCli PRIVATE ${dragCalcDir})
target_link_libraries(TestDragCalcCli PRIVATE correlations seedTable1 GTest::gtest_main)
target_compile_definitions(TestDragCalcCli PRIVATE
    DRAGCALC_BIN="$<TARGET_FILE:dragCalc>"
    DRAGCALC_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
    TABLE1_CSV="${table1Csv}")
# The tests run the binary, so it must be built first
add_dependencies(TestDragCalcCli dragCalc)
gtest_discover_tests(TestDragCalcCli
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} TEST_PREFIX dragCalc.)
