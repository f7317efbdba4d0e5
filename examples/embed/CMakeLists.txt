# Programs that use an installed Luz: cmake -S examples/embed -B embed-build -DCMAKE_PREFIX_PATH=P
#   luz_embed     the smallest: render a scene, print what it got
#   luz_api_tour  the README's tour of the API (render, crop, Renderer, verify, info, bench)
cmake_minimum_required(VERSION 3.25)
project(luz_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Luz 0.1 REQUIRED)
add_executable(luz_embed main.cpp)
target_link_libraries(luz_embed PRIVATE Luz::luz)
add_executable(luz_api_tour api_tour.cpp)
target_link_libraries(luz_api_tour PRIVATE Luz::luz)
