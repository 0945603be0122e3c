# squareArrayDrag: the IMB's accuracy on periodic square arrays (CLI11)
find_package(CLI11 CONFIG REQUIRED)
add_executable(squareArrayDrag squareArrayDrag.cpp)
target_link_libraries(squareArrayDrag PRIVATE lbmImb CLI11::CLI11)
