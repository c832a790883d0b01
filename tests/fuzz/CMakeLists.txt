# Fuzz targets for the readers: fuzz_mesh (VTK, MSH, INP, VTU behind a selector byte), fuzz_tool
# (STL, OFF, OBJ, PLY and the tool check), and one per newer reader with the whole input as the
# file: fuzz_exodus (Exodus II through a scratch file), fuzz_vtu, fuzz_inp (with *INCLUDE).
#
# Always: a replay build of each (replay_main.cc instead of libFuzzer) that runs the seed corpus
# and the regression inputs as a ctest, with the ordinary compiler and under HEXCUT_SANITIZE.
# With -DHEXCUT_BUILD_FUZZERS=ON and clang: the libFuzzer binaries (scripts/fuzz.sh SECONDS).
set(HEXCUT_FUZZ_TARGETS mesh tool vtu inp)
if(HEXCUT_WITH_EXODUS)
  list(APPEND HEXCUT_FUZZ_TARGETS exodus)
endif()
set(HEXCUT_FUZZ_TARGETS ${HEXCUT_FUZZ_TARGETS} PARENT_SCOPE)
foreach(_t ${HEXCUT_FUZZ_TARGETS})
  add_executable(hexcut_replay_${_t} fuzz_${_t}.cc replay_main.cc)
  target_link_libraries(hexcut_replay_${_t} PRIVATE hexcut::hexcut hexcut_exodus)
  add_test(NAME hexcut_fuzz_regression_${_t}
           COMMAND hexcut_replay_${_t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_t} ${CMAKE_CURRENT_SOURCE_DIR}/regression/${_t})
  # every input of the corpus is small: a slow one is a hang
  set_tests_properties(hexcut_fuzz_regression_${_t} PROPERTIES TIMEOUT 120 LABELS fuzz)
endforeach()

option(HEXCUT_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(HEXCUT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HEXCUT_BUILD_FUZZERS needs clang (libFuzzer); configure with CXX=clang++")
  endif()
  foreach(_t ${HEXCUT_FUZZ_TARGETS})
    add_executable(hexcut_fuzz_${_t} fuzz_${_t}.cc)
    target_link_libraries(hexcut_fuzz_${_t} PRIVATE hexcut::hexcut hexcut_exodus)
    target_compile_options(hexcut_fuzz_${_t} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    target_link_options(hexcut_fuzz_${_t} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
