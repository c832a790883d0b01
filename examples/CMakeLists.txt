# Every example is a target, built and run in CI. examples/foo_bar.cc becomes the program
# foo-bar in build/examples/. hexcut.cc gives the target hexcut-cli (the name hexcut belongs to
# the library target) whose program is still called hexcut.
set(HEXCUT_TOOLS hexcut hexcut-info)  # installed with the package (bin/)
function(hexcut_add_example name)
  set(target ${name})
  if(name STREQUAL "hexcut")
    set(target hexcut-cli)
  endif()
  add_executable(${target} ${ARGN})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(${target} PRIVATE hexcut::cgal)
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
  add_test(NAME example_hexcut_info COMMAND hexcut-info examples/data/plate.vtk examples/data/cylinder.stl --json
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
