find_package(doctest REQUIRED)
include(doctest)

# Two test programs keep the build lean: the core suite never includes CGAL;
# the kernel suite holds every test that needs the CGAL kernel (one heavy TU set).
file(GLOB HEXCUT_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cc)
file(GLOB HEXCUT_KERNEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernel/*.cc)

add_executable(hexcut_core_tests main.cc ${HEXCUT_CORE_TESTS})
target_link_libraries(hexcut_core_tests PRIVATE hexcut::hexcut doctest::doctest)
target_compile_definitions(hexcut_core_tests PRIVATE
  HEXCUT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HEXCUT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
doctest_discover_tests(hexcut_core_tests)

add_executable(hexcut_kernel_tests main.cc ${HEXCUT_KERNEL_TESTS})
target_link_libraries(hexcut_kernel_tests PRIVATE hexcut::cgal doctest::doctest)
target_compile_definitions(hexcut_kernel_tests PRIVATE
  HEXCUT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HEXCUT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
doctest_discover_tests(hexcut_kernel_tests)

# Packaging: cmake --install into a temp prefix, then build and run tests/consumer against it.
# Runs the whole install, so it needs the build to be complete (ctest after cmake --build).
add_test(NAME hexcut_install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DHEXCUT_BINARY_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DCONFIG=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(hexcut_install_consumer PROPERTIES TIMEOUT 900 LABELS packaging)
