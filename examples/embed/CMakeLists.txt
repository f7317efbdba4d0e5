# A program that uses an installed Luz: cmake -S examples/embed -B embed-build -DCMAKE_PREFIX_PATH=P
cmake_minimum_required(VERSION 3.25)
project(luz_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Luz 0.1 REQUIRED)
add_executable(luz_embed main.cpp)
target_link_libraries(luz_embed PRIVATE Luz::luz)
