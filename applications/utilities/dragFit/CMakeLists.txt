# dragFit: fits C_D = a eps^b Re^c to resolved drag data (framework-free)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.70 REQUIRED)   # header-only Boost.Math (Student t)
find_package(CLI11 CONFIG REQUIRED)

add_library(powerLawFit INTERFACE)
target_include_directories(powerLawFit INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(powerLawFit INTERFACE Eigen3::Eigen Boost::headers)

add_executable(dragFit dragFit.cpp)
target_link_libraries(dragFit PRIVATE powerLawFit seedTable1 CLI11::CLI11)
