# GoogleTest of the framework-free io layer (src/io); ctest -R io. (or -L
# io) selects them.
# The JSON case schema validator and the CSV file reader
add_executable(TestIo
    TestCaseSchema.cpp
    TestCsvFile.cpp
)
target_link_libraries(TestIo PRIVATE io GTest::gtest_main)
gtest_discover_tests(TestIo
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    TEST_PREFIX io.
    PROPERTIES LABELS io
)

# The lbmImb2D and DEM case readers over the validator (two binaries: the
# two libraries both have a Simulation.hpp on their include path)
add_executable(TestIoLbmCase TestLbmCaseFile.cpp)
target_link_libraries(TestIoLbmCase PRIVATE lbmImb GTest::gtest_main)
gtest_discover_tests(TestIoLbmCase
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    TEST_PREFIX io.
    PROPERTIES LABELS "io;lbm"
)
add_executable(TestIoDemCase TestDemCaseFile.cpp)
# (nlohmann-json comes with io)
target_link_libraries(TestIoDemCase PRIVATE dem GTest::gtest_main)
gtest_discover_tests(TestIoDemCase
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    TEST_PREFIX io.
    PROPERTIES LABELS "io;dem"
)

# The HDF5 + XDMF series writer
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/TestHdf5Series.cpp)
    add_executable(TestIoHdf5 TestHdf5Series.cpp)
    target_link_libraries(TestIoHdf5 PRIVATE io GTest::gtest_main)
    gtest_discover_tests(TestIoHdf5
        WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
        TEST_PREFIX io.
        PROPERTIES LABELS io
    )
endif()
