# GoogleTest of the framework-free io layer (src/io); ctest -R io. (or -L
# io) selects them.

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
