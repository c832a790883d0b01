# A downstream project: builds against an installed hexcut (tests/consumer_test.cmake drives it).
cmake_minimum_required(VERSION 3.16)
project(hexcut_consumer LANGUAGES CXX)

# -DHEXCUT_CONSUMER_CGAL=OFF: a core-only consumer, which asks for the core component and must
# configure without CGAL (tests/core_only_test.cmake runs it against a core-only package).
option(HEXCUT_CONSUMER_CGAL "Also build the consumer of hexcut::cgal" ON)
if(HEXCUT_CONSUMER_CGAL)
  find_package(hexcut 0.1 REQUIRED)
else()
  find_package(hexcut 0.1 REQUIRED COMPONENTS core)
endif()
message(STATUS "hexcut ${hexcut_VERSION} from ${hexcut_DIR} (cgal component found: ${hexcut_cgal_FOUND})")

add_executable(hexcut_consumer main.cc)
target_link_libraries(hexcut_consumer PRIVATE hexcut::hexcut)

if(HEXCUT_CONSUMER_CGAL)
  add_executable(hexcut_consumer_cgal main_cgal.cc)
  target_link_libraries(hexcut_consumer_cgal PRIVATE hexcut::cgal)
endif()
