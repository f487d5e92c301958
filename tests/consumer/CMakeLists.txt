# A planner outside the mtmr source tree: it finds the installed package
# (cmake --install build --prefix P; then -DCMAKE_PREFIX_PATH=P here) and uses
# the public headers only.  tests/consumer_test.sh builds and runs it in CI.
cmake_minimum_required(VERSION 3.22)
project(mtmr_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mtmr CONFIG REQUIRED)

add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE mtmr::realize mtmr::sim)
