# cmake -P script run by ctest (test hexcut_install_consumer): installs the hexcut build tree
# into a fresh prefix, then configures, builds and runs tests/consumer against that prefix.
# Inputs (-D): HEXCUT_BINARY_DIR, CONSUMER_SOURCE_DIR, WORK_DIR, GENERATOR, CXX_COMPILER,
#              [LAUNCHER], [CONFIG]
foreach(v HEXCUT_BINARY_DIR CONSUMER_SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consumer_test.cmake: -D${v}=... missing")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(step name)
  message(STATUS "[consumer] ${name}: ${ARGN}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "[consumer] ${name} failed (${rc})")
  endif()
endfunction()

step(install ${CMAKE_COMMAND} --install ${HEXCUT_BINARY_DIR} --prefix ${prefix} --config ${CONFIG})
set(extra)
if(LAUNCHER)
  list(APPEND extra -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
step(configure ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${build} -G ${GENERATOR}
     -DCMAKE_BUILD_TYPE=${CONFIG} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF ${extra})
# The package must come from the fresh prefix, not from a system copy or the build tree.
file(STRINGS ${build}/CMakeCache.txt dir REGEX "^hexcut_DIR:")
string(REGEX REPLACE "^hexcut_DIR:[A-Z]*=" "" dir "${dir}")
string(FIND "${dir}" "${prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "[consumer] hexcut found at '${dir}', not under ${prefix}")
endif()
step(build ${CMAKE_COMMAND} --build ${build} --config ${CONFIG} -j 2)
foreach(exe hexcut_consumer hexcut_consumer_cgal)
  set(path ${build}/${exe})
  if(NOT EXISTS ${path})
    set(path ${build}/${CONFIG}/${exe})
  endif()
  step(run ${path})
endforeach()
message(STATUS "[consumer] OK")
