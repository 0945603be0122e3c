# GoogleTest of the framework-free 2D DEM (src/dem). One binary; ctest names
# are prefixed "dem." so that `ctest -R dem` selects them.
find_package(nlohmann_json 3 REQUIRED)

add_executable(TestDem
    TestContactLaws.cpp
    TestCollisions.cpp
    TestFriction.cpp
    TestNeighbour.cpp
    TestStatics.cpp
    TestHertz.cpp
    TestPacking.cpp
    TestParallel.cpp
    TestCaseInput.cpp
    TestOutput.cpp
    TestCoupling.cpp
    TestState.cpp
)
target_link_libraries(TestDem PRIVATE dem nlohmann_json::nlohmann_json
    GTest::gtest_main)
if(TARGET demPack)
    add_dependencies(TestDem demPack)
    target_compile_definitions(TestDem PRIVATE
        DEMPACK_EXE="$<TARGET_FILE:demPack>")
endif()
gtest_discover_tests(TestDem
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    TEST_PREFIX dem.
    DISCOVERY_TIMEOUT 60
    # One thread unless a test asks for more (TestParallel sets 1 and 2
    # itself). (A second ENVIRONMENT entry would be split by
    # gtest_discover_tests and break the properties.)
    PROPERTIES LABELS dem ENVIRONMENT OMP_NUM_THREADS=1
)
