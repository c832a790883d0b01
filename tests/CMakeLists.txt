find_package(doctest REQUIRED)
include(doctest)

# Two test programs keep the build lean: the core suite never includes CGAL;
# the kernel suite holds every test that needs the CGAL kernel (one heavy TU set).
file(GLOB HEXCUT_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cc)
file(GLOB HEXCUT_KERNEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernel/*.cc)

add_subdirectory(fuzz)

add_executable(hexcut_core_tests main.cc ${HEXCUT_CORE_TESTS})
target_link_libraries(hexcut_core_tests PRIVATE hexcut::hexcut hexcut_exodus doctest::doctest)
target_compile_definitions(hexcut_core_tests PRIVATE
  HEXCUT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HEXCUT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
# Tests named "shared: ..." read ../shared (tests/shared_data.hh); without it each prints one
# "hexcut-skipped:" line and ctest reports it skipped.
set(HEXCUT_DOCTEST_PROPERTIES SKIP_REGULAR_EXPRESSION "hexcut-skipped:")
doctest_discover_tests(hexcut_core_tests PROPERTIES ${HEXCUT_DOCTEST_PROPERTIES})

# Compile-fail checks of the policy concepts: each target breaks one policy of a good traits
# bundle (tests/compile_fail/bad_policies.cc); building it must stop with the static_assert that
# names the missing member. Not part of the build; each test builds its target and matches the
# message (core only: the bundle uses the Eigen kernel).
set(_hexcut_bad_QUALITY "QualityMetric: needs `static constexpr double acceptable\\(\\)`")
set(_hexcut_bad_KERNEL "IntersectionKernel: needs `Closest closest_on_patch\\(const Vec3&, int\\) const`")
set(_hexcut_bad_WEIGHTS "Weights: needs `double a\\(\\) const`")
set(_hexcut_bad_PATHFINDER "PathFinder: needs `std::vector<int> find\\(const PathGraph&, const PathRequest&\\) const`")
foreach(_bad QUALITY KERNEL WEIGHTS PATHFINDER)
  string(TOLOWER ${_bad} _name)
  add_executable(hexcut_bad_${_name} EXCLUDE_FROM_ALL compile_fail/bad_policies.cc)
  target_link_libraries(hexcut_bad_${_name} PRIVATE hexcut::hexcut)
  target_compile_definitions(hexcut_bad_${_name} PRIVATE HEXCUT_BAD_${_bad})
  add_test(NAME hexcut_compile_fail_${_name}
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target hexcut_bad_${_name} --config $<CONFIG>)
  set_tests_properties(hexcut_compile_fail_${_name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${_hexcut_bad_${_bad}}" TIMEOUT 300 LABELS compile_fail)
endforeach()

# (hexcut::cgal links hexcut::hexcut, which brings TBB::tbb and HEXCUT_WITH_TBB when oneTBB is on:
# kernel/test_determinism.cc then cuts under 1, 2 and 4 threads, else once, serially.)
if(HEXCUT_WITH_CGAL)
  add_executable(hexcut_kernel_tests main.cc ${HEXCUT_KERNEL_TESTS})
  target_link_libraries(hexcut_kernel_tests PRIVATE hexcut::cgal doctest::doctest)
  target_compile_definitions(hexcut_kernel_tests PRIVATE
    HEXCUT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HEXCUT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  doctest_discover_tests(hexcut_kernel_tests PROPERTIES ${HEXCUT_DOCTEST_PROPERTIES})
else()
  message(STATUS "hexcut: no CGAL: the kernel tests (hexcut_kernel_tests) are skipped")
endif()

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
    -DWITH_CGAL=${HEXCUT_WITH_CGAL}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(hexcut_install_consumer PROPERTIES TIMEOUT 900 LABELS packaging)

# Packaging: a core-only build needs no CGAL. Configures this source tree afresh with CGAL
# disabled, installs it (header-only: nothing to compile) and builds and runs the core consumer
# against that package, which must not look for CGAL. One small program: well under a minute.
add_test(NAME hexcut_core_only_build
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/core_only
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DCONFIG=$<CONFIG>
    -DBUILD_EXAMPLES=${HEXCUT_BUILD_EXAMPLES}
    -DBUILD_BENCHMARKS=${HEXCUT_BUILD_BENCHMARKS}
    -DCONSUMER_SCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/core_only_test.cmake)
set_tests_properties(hexcut_core_only_build PROPERTIES TIMEOUT 600 LABELS packaging)

# --- Command-line checks of the built programs (tests/cli/, scripts/) ---------------------------
# They run build/examples/hexcut and hexcut-info, so they need HEXCUT_BUILD_EXAMPLES (and CGAL,
# which the programs cut with). Exit code 77 means "skipped" (no evaluator / no cases at test time).
if(HEXCUT_BUILD_EXAMPLES AND NOT HEXCUT_WITH_CGAL)
  message(STATUS "hexcut: no CGAL: the command-line checks (tests/cli) are skipped")
endif()
if(HEXCUT_BUILD_EXAMPLES AND HEXCUT_WITH_CGAL)
  find_program(HEXCUT_BASH bash REQUIRED)
  find_program(HEXCUT_PYTHON3 python3 REQUIRED)
  set(HEXCUT_SHARED_PATH ${PROJECT_SOURCE_DIR}/../shared CACHE PATH
    "Folder with eval/ and cases/ for the command-line checks (registered only if present)")
  set(_hexcut_shared ${HEXCUT_SHARED_PATH})

  # Bad input files (written at test time): exit code 2, one line on stderr, no output left.
  add_test(NAME hexcut_cli_bad_inputs
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_inputs.sh
      $<TARGET_FILE:hexcut-info> $<TARGET_FILE:hexcut-cli> ${_hexcut_shared}/eval)
  set_tests_properties(hexcut_cli_bad_inputs PROPERTIES TIMEOUT 600 LABELS cli SKIP_RETURN_CODE 77)

  # Validity first on the command line: exit 3 and --keep-invalid on a void, several tools per run.
  add_test(NAME hexcut_cli_validity
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/validity_cli.sh
      $<TARGET_FILE:hexcut-cli> ${PROJECT_SOURCE_DIR}/examples/data)
  set_tests_properties(hexcut_cli_validity PROPERTIES TIMEOUT 300 LABELS cli)
  add_test(NAME hexcut_cli_paths
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/paths_cli.sh
      $<TARGET_FILE:hexcut-cli> ${PROJECT_SOURCE_DIR}/examples/data)
  set_tests_properties(hexcut_cli_paths PROPERTIES TIMEOUT 300 LABELS cli)
  add_test(NAME hexcut_cli_msh_groups
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/msh_groups_cli.sh
      $<TARGET_FILE:hexcut-cli> ${PROJECT_SOURCE_DIR}/examples/data)
  set_tests_properties(hexcut_cli_msh_groups PROPERTIES TIMEOUT 300 LABELS cli)
  add_test(NAME hexcut_cli_render
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_cli.sh
      $<TARGET_FILE:hexcut-cli> ${PROJECT_SOURCE_DIR}/examples/data ${PROJECT_SOURCE_DIR}/scripts/render.py)
  set_tests_properties(hexcut_cli_render PROPERTIES TIMEOUT 300 LABELS cli)
  add_test(NAME hexcut_cli_inp
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/inp_cli.sh
      $<TARGET_FILE:hexcut-cli> ${PROJECT_SOURCE_DIR}/examples/data)
  set_tests_properties(hexcut_cli_inp PROPERTIES TIMEOUT 300 LABELS cli)
  add_test(NAME hexcut_cli_vtu
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/vtu_cli.sh
      $<TARGET_FILE:hexcut-cli> ${PROJECT_SOURCE_DIR}/examples/data)
  set_tests_properties(hexcut_cli_vtu PROPERTIES TIMEOUT 300 LABELS cli)
  add_test(NAME hexcut_cli_fuzz_regression
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/fuzz_regression_cli.sh $<TARGET_FILE:hexcut-cli>
      ${PROJECT_SOURCE_DIR}/examples/data ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
  set_tests_properties(hexcut_cli_fuzz_regression PROPERTIES TIMEOUT 300 LABELS "cli;fuzz")
  add_test(NAME hexcut_cli_signal
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/signal_cli.sh $<TARGET_FILE:hexcut-cli>)
  set_tests_properties(hexcut_cli_signal PROPERTIES TIMEOUT 300 LABELS cli)

  # The checks below read ../shared (the evaluator, its cases, the reproducers); a clone
  # without it says so here, once.
  if(NOT IS_DIRECTORY ${_hexcut_shared})
    message(STATUS "hexcut: ${_hexcut_shared} not found: the evaluator checks (repro, families, info vs eval, nages) are skipped")
  endif()
  # The real-parts classes in six synthetic cases (no download): never an invalid mesh with exit 0,
  # no crash, no hang (60 s a case); the table shows quality and fidelity. REALPARTS_STRICT=1 in the
  # environment also requires fidelity. The whole corpus: scripts/realparts.sh.
  add_test(NAME hexcut_cli_realparts
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/realparts_ctest.sh
      $<TARGET_FILE:hexcut-cli> ${_hexcut_shared}/eval ${CMAKE_CURRENT_BINARY_DIR}/realparts)
  set_tests_properties(hexcut_cli_realparts PROPERTIES TIMEOUT 600 LABELS "cli;realparts" SKIP_RETURN_CODE 77)
  # Inputs that once crashed, hung, over-read, ran out of memory or cut invalidly
  # (../shared/repro): each ends as its row says; skipped in one line without them.
  add_test(NAME hexcut_cli_repro
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/repro_cli.sh
      $<TARGET_FILE:hexcut-cli> ${_hexcut_shared}/repro)
  set_tests_properties(hexcut_cli_repro PROPERTIES TIMEOUT 1200 LABELS cli SKIP_RETURN_CODE 77)
  # Each public case's output cut again by its own tool: exit 0, unchanged (issue 27).
  add_test(NAME hexcut_cli_recut
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/recut_cli.sh $<TARGET_FILE:hexcut-cli> ${_hexcut_shared}/cases)
  set_tests_properties(hexcut_cli_recut PROPERTIES TIMEOUT 600 LABELS cli SKIP_RETURN_CODE 77)
  # Every reader on its fuzz corpus and regression inputs under a 1.5 GiB address-space limit:
  # exit 0, or exit 2 in one line naming the file (never a bare std::bad_alloc).
  add_test(NAME hexcut_cli_reader_memory
    COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/reader_memory_cli.sh $<TARGET_FILE:hexcut-info>
      ${PROJECT_SOURCE_DIR}/examples/data ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
  set_tests_properties(hexcut_cli_reader_memory PROPERTIES TIMEOUT 600 LABELS "cli;fuzz")
  if(EXISTS ${_hexcut_shared}/eval/gen_family.py)
    # One case of each random family (fixed seed), judged by the evaluator: never an invalid
    # mesh with exit 0 (scripts/families.sh runs whole batches).
    add_test(NAME hexcut_families
      COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/families_ctest.sh
        $<TARGET_FILE:hexcut-cli> ${_hexcut_shared}/eval ${CMAKE_CURRENT_BINARY_DIR}/families)
    set_tests_properties(hexcut_families PROPERTIES TIMEOUT 1800 LABELS "cli;eval" SKIP_RETURN_CODE 77)
  endif()

  if(EXISTS ${_hexcut_shared}/eval/evaluate.py)
    # hexcut-info --json vs ../shared/eval/evaluate.py on every case mesh (and a jittered copy).
    add_test(NAME hexcut_info_vs_eval
      COMMAND ${HEXCUT_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_info_vs_eval.py
        --info $<TARGET_FILE:hexcut-info> --cases ${_hexcut_shared}/cases --eval ${_hexcut_shared}/eval)
    set_tests_properties(hexcut_info_vs_eval PROPERTIES TIMEOUT 900 LABELS "cli;eval" SKIP_RETURN_CODE 77)
  endif()

  if(IS_DIRECTORY ${_hexcut_shared}/cases)
    # hexcut --nages on every case, judged by scripts/check_nages.py against truth/features.json.
    add_test(NAME hexcut_nages_cases
      COMMAND ${HEXCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/nages_cases.sh
        $<TARGET_FILE:hexcut-cli> ${_hexcut_shared}/cases)
    set_tests_properties(hexcut_nages_cases PROPERTIES TIMEOUT 900 LABELS "cli;eval" SKIP_RETURN_CODE 77)
  endif()
endif()
