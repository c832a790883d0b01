# A downstream project: builds against an installed hexcut (tests/consumer_test.cmake drives it).
cmake_minimum_required(VERSION 3.16)
project(hexcut_consumer LANGUAGES CXX)

find_package(hexcut 0.1 REQUIRED)
message(STATUS "hexcut ${hexcut_VERSION} from ${hexcut_DIR}")

add_executable(hexcut_consumer main.cc)
target_link_libraries(hexcut_consumer PRIVATE hexcut::hexcut)

add_executable(hexcut_consumer_cgal main_cgal.cc)
target_link_libraries(hexcut_consumer_cgal PRIVATE hexcut::cgal)
