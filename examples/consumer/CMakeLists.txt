# A program that uses mmocap as an installed package, as someone else's project would:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<mmocap's install prefix>
# scripts/test.sh builds and runs it against `cmake --install` of the tested build.
cmake_minimum_required(VERSION 3.25)
project(mmocap_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mmocap 0.1 REQUIRED)
add_executable(mmocap_consumer main.cpp)
target_link_libraries(mmocap_consumer PRIVATE mmocap::estimator)
