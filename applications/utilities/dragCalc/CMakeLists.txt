# dragCalc: command-line calculator for the drag laws (framework-free, CLI11)
find_package(CLI11 CONFIG REQUIRED)

add_executable(dragCalc
    dragCalc.cpp
    cliInput.cpp
    lawOptions.cpp
    listCommand.cpp
    pointCommand.cpp
    csvCommand.cpp
    table1Command.cpp
    table1Print.cpp
)
target_link_libraries(dragCalc PRIVATE correlations seedTable1 CLI11::CLI11)
# The tests include table1.hpp and dragCalcCore.hpp from here
target_include_directories(dragCalc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
