# Every example is a target, built and run in CI. examples/foo_bar.cc becomes the program
# foo-bar in build/examples/. hexcut.cc gives the target hexcut-cli (the name hexcut belongs to
# the library target) whose program is still called hexcut.
# Every example cuts with the default (CGAL) kernel (hexcut/hexcut.hh): none without CGAL.
if(NOT HEXCUT_WITH_CGAL)
  message(STATUS "hexcut: no CGAL: the example programs (examples/) are skipped")
  return()
endif()
set(HEXCUT_TOOLS hexcut hexcut-info)  # installed with the package (bin/)
function(hexcut_add_example name)
  set(target ${name})
  if(name STREQUAL "hexcut")
    set(target hexcut-cli)
  endif()
  add_executable(${target} ${ARGN})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(${target} PRIVATE hexcut::cgal hexcut_exodus)
  if(name IN_LIST HEXCUT_TOOLS)
    install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} OPTIONAL)
  endif()
endfunction()
file(GLOB _examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(src ${_examples})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "_" "-" name ${name})
  hexcut_add_example(${name} ${src})
endforeach()

# Every example also runs in CI (ctest, from the source root so their default data paths resolve).
if(HEXCUT_BUILD_TESTS)
  add_test(NAME example_readme COMMAND readme-example examples/data/plate.vtk examples/data/cylinder.stl
           ${CMAKE_CURRENT_BINARY_DIR}/readme WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME example_custom_policies COMMAND custom-policies WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_custom_policies PROPERTIES ENVIRONMENT OUT_DIR=${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME example_hexcut_demo COMMAND hexcut-cli examples/data/plate.vtk examples/data/cylinder.stl
           -o ${CMAKE_CURRENT_BINARY_DIR}/demo.vtk --report ${CMAKE_CURRENT_BINARY_DIR}/demo.json
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The solver check (issue 13): CalculiX on the cut plate. Reference peak nodal sigma_xx on the
  # hole wall from converged quadratic 3-D models: 3.434 (d = 0.3) and 4.393 (d = 0.5). The
  # tolerance is 3 %: C3D8's own error at W/24 (extrapolated, averaged nodal stress) measured
  # +0.3 % and +1.5 %, while a stair-stepped hole is 6-10 % off, so 3 % tells the two apart.
  find_program(HEXCUT_CCX ccx)
  if(HEXCUT_CCX)
    foreach(d 0.3 0.5)
      if(d STREQUAL "0.3")
        set(ref 3.434)
      else()
        set(ref 4.393)
      endif()
      add_test(NAME example_plate_with_hole_d${d} COMMAND plate-with-hole --d ${d} --n 24 --ccx ${HEXCUT_CCX}
               --out ${CMAKE_CURRENT_BINARY_DIR}/plate_with_hole_d${d} --expect ${ref} --tol 0.03)
    endforeach()
  else()
    message(STATUS "hexcut: ccx (calculix-ccx) not found; the plate-with-hole solver test is skipped")
  endif()
  add_test(NAME example_hexcut_info COMMAND hexcut-info examples/data/plate.vtk examples/data/cylinder.stl --json
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
