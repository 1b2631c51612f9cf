# A project of its own that uses the installed poise package:
#   cmake --install build --prefix PREFIX
#   cmake -S examples/cpp_consumer -B consumer-build -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build consumer-build && consumer-build/poise_consumer models/dodo/dodo.yaml
cmake_minimum_required(VERSION 3.18)
project(poise_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(poise 0.1 REQUIRED)
add_executable(poise_consumer main.cc)
target_link_libraries(poise_consumer PRIVATE poise::poise)
