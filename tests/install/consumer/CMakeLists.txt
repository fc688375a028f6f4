# A downstream project that uses only the installed extractor: no Bullet, OSMesa or PCL.
cmake_minimum_required(VERSION 3.22)
project(supportbench_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(supportbench REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE supportbench::core)
