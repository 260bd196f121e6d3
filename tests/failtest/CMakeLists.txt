# Compile-fail tests (after Eigen's failtest/): each failtest/<name>.cpp must NOT
# compile, because a concept rejects a component that lacks a required member.
# The target is excluded from the build; the CTest test builds it and expects
# failure (WILL_FAIL). Each file also compiles cleanly with -DEPHYRA_FAILTEST_OK,
# which a second test checks, so the failure is the concept's and not a typo's.

function(ephyra_add_failtest source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(failtest_${name} ${source})
  target_link_libraries(failtest_${name} PRIVATE ephyra::ephyra)
  set_target_properties(failtest_${name} PROPERTIES EXCLUDE_FROM_ALL ON EXCLUDE_FROM_DEFAULT_BUILD ON)
  add_executable(failtest_${name}_ok ${source})
  target_link_libraries(failtest_${name}_ok PRIVATE ephyra::ephyra)
  target_compile_definitions(failtest_${name}_ok PRIVATE EPHYRA_FAILTEST_OK)
  set_target_properties(failtest_${name}_ok PROPERTIES EXCLUDE_FROM_ALL ON EXCLUDE_FROM_DEFAULT_BUILD ON)

  add_test(NAME failtest_${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target failtest_${name} --config $<CONFIG>)
  set_tests_properties(failtest_${name} PROPERTIES WILL_FAIL TRUE LABELS failtest)
  add_test(NAME failtest_${name}_ok
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target failtest_${name}_ok --config $<CONFIG>)
  set_tests_properties(failtest_${name}_ok PROPERTIES LABELS failtest)
endfunction()

file(GLOB EPHYRA_FAILTEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS EPHYRA_FAILTEST_SOURCES)
  ephyra_add_failtest(${source})
endforeach()
