# Consumer tests (after nlohmann/json's tests/cmake_*): three tiny projects get ephyra
#   consumer_add_subdirectory  through add_subdirectory of the source tree,
#   consumer_find_package      through find_package(ephyra 0.1 CONFIG REQUIRED) from a
#                              prefix that the fixture consumer_install fills,
#   consumer_fetch_content     through FetchContent from the local source tree (no network),
# and each one configures, builds and runs tests/cmake/main.cpp. Two more check that a
# missing Eigen stops the configure with the install hint, from the source tree and from
# the installed package. All are labelled `consumer`.

set(EPHYRA_CONSUMER_OPTIONS
  -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DEPHYRA_SOURCE_DIR=${ephyra_SOURCE_DIR})
if(CMAKE_BUILD_TYPE)
  list(APPEND EPHYRA_CONSUMER_OPTIONS -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE})
endif()
if(Eigen3_DIR)
  list(APPEND EPHYRA_CONSUMER_OPTIONS -DEigen3_DIR=${Eigen3_DIR})
endif()

# ephyra_add_consumer_test(<project> [<configure option>...]): configures, builds and runs
# the consumer project tests/cmake/<project> in <build>/tests/cmake/<project>.
function(ephyra_add_consumer_test project)
  add_test(NAME consumer_${project}
           COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
                   ${CMAKE_CURRENT_SOURCE_DIR}/${project} ${CMAKE_CURRENT_BINARY_DIR}/${project}
                   --build-generator ${CMAKE_GENERATOR}
                   --build-makeprogram ${CMAKE_MAKE_PROGRAM}
                   --build-options ${EPHYRA_CONSUMER_OPTIONS} ${ARGN}
                   --test-command ephyra_consumer)
  set_tests_properties(consumer_${project} PROPERTIES LABELS consumer TIMEOUT 300)
endfunction()

ephyra_add_consumer_test(add_subdirectory)
ephyra_add_consumer_test(fetch_content)

# Without Eigen the configure must stop with the message that says how to install it.
string(REPLACE ";" "|" eigen_missing_args
       "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER};-DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON")
add_test(NAME consumer_eigen_missing
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${ephyra_SOURCE_DIR}
                 -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/eigen_missing
                 -DGENERATOR=${CMAKE_GENERATOR} "-DARGS=${eigen_missing_args}"
                 "-DEXPECT=apt-get install libeigen3-dev"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_configure_failure.cmake)
set_tests_properties(consumer_eigen_missing PROPERTIES LABELS consumer TIMEOUT 120)

if(EPHYRA_INSTALL)
  set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
  add_test(NAME consumer_install
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${ephyra_BINARY_DIR} -DPREFIX=${prefix}
                   -DCONFIG=$<CONFIG> -P ${CMAKE_CURRENT_SOURCE_DIR}/install_to_prefix.cmake)
  set_tests_properties(consumer_install PROPERTIES
                       LABELS consumer TIMEOUT 120 FIXTURES_SETUP ephyra_installed)

  set(find_options -DCMAKE_PREFIX_PATH=${prefix} -DEPHYRA_PREFIX=${prefix}
                   -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
  ephyra_add_consumer_test(find_package ${find_options})
  set_tests_properties(consumer_find_package PROPERTIES FIXTURES_REQUIRED ephyra_installed)

  # The installed package, too, names the Eigen package when Eigen is missing.
  string(REPLACE ";" "|" installed_eigen_missing_args
         "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER};${find_options};-DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON")
  add_test(NAME consumer_find_package_eigen_missing
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/find_package
                   -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package_eigen_missing
                   -DGENERATOR=${CMAKE_GENERATOR} "-DARGS=${installed_eigen_missing_args}"
                   "-DEXPECT=apt-get install libeigen3-dev"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_configure_failure.cmake)
  set_tests_properties(consumer_find_package_eigen_missing PROPERTIES
                       LABELS consumer TIMEOUT 120 FIXTURES_REQUIRED ephyra_installed)
endif()
