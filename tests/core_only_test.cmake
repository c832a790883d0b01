# cmake -P script run by ctest (test hexcut_core_only_build): a core-only hexcut needs no CGAL.
# Configures SOURCE_DIR afresh with -DHEXCUT_WITH_CGAL=OFF -DCMAKE_DISABLE_FIND_PACKAGE_CGAL=ON
# (tests on; examples and benchmarks as in the calling build, so their CMake is configured
# without CGAL too), checks that no CGAL target was made, then installs that tree (header-only:
# nothing is compiled) and builds and runs tests/consumer's core program against the package
# with consumer_test.cmake (WITH_CGAL=OFF). Only that one small program is compiled.
# Inputs (-D): SOURCE_DIR, WORK_DIR, GENERATOR, CXX_COMPILER, CONSUMER_SCRIPT,
#              CONSUMER_SOURCE_DIR, [LAUNCHER], [CONFIG], [BUILD_EXAMPLES], [BUILD_BENCHMARKS]
foreach(v SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER CONSUMER_SCRIPT CONSUMER_SOURCE_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "core_only_test.cmake: -D${v}=... missing")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()
foreach(v BUILD_EXAMPLES BUILD_BENCHMARKS)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    set(${v} OFF)
  endif()
endforeach()
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

set(extra)
if(LAUNCHER)
  list(APPEND extra -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
message(STATUS "[core-only] configure ${SOURCE_DIR} without CGAL")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${build} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=${CONFIG} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    -DHEXCUT_WITH_CGAL=OFF -DCMAKE_DISABLE_FIND_PACKAGE_CGAL=ON
    -DHEXCUT_BUILD_TESTS=ON -DHEXCUT_BUILD_EXAMPLES=${BUILD_EXAMPLES}
    -DHEXCUT_BUILD_BENCHMARKS=${BUILD_BENCHMARKS} ${extra}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "[core-only] configure without CGAL failed (${rc})")
endif()
if(NOT out MATCHES "HEXCUT_WITH_CGAL is OFF")
  message(FATAL_ERROR "[core-only] configure did not report the core-only build")
endif()
# no CGAL was looked up, and the CGAL targets are not in the build
file(STRINGS ${build}/CMakeCache.txt cgal_dir REGEX "^CGAL_DIR:")
if(cgal_dir AND NOT cgal_dir MATCHES "=(.*-NOTFOUND)?$")
  message(FATAL_ERROR "[core-only] CGAL was found: ${cgal_dir}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${build} --target help
  RESULT_VARIABLE rc OUTPUT_VARIABLE targets ERROR_QUIET)
if(rc EQUAL 0)
  foreach(t hexcut_kernel_tests hexcut-cli bench_cut)
    if(targets MATCHES "(^|[ \n:.])${t}([ \n:]|$)")
      message(FATAL_ERROR "[core-only] target ${t} exists without CGAL")
    endif()
  endforeach()
  if(NOT targets MATCHES "hexcut_core_tests")
    message(FATAL_ERROR "[core-only] target hexcut_core_tests missing without CGAL")
  endif()
endif()

execute_process(COMMAND ${CMAKE_COMMAND}
    -DHEXCUT_BINARY_DIR=${build}
    -DCONSUMER_SOURCE_DIR=${CONSUMER_SOURCE_DIR}
    -DWORK_DIR=${WORK_DIR}/consumer
    -DGENERATOR=${GENERATOR}
    -DCXX_COMPILER=${CXX_COMPILER}
    -DLAUNCHER=${LAUNCHER}
    -DCONFIG=${CONFIG}
    -DWITH_CGAL=OFF
    -P ${CONSUMER_SCRIPT}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "[core-only] the core consumer failed against the core-only package (${rc})")
endif()
message(STATUS "[core-only] OK")
