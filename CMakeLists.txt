cmake_minimum_required(VERSION 3.20)

project(ephyra
  VERSION 0.1.0
  DESCRIPTION "Header-only C++20 library for magnetically actuated soft swimmers (beams, Taylor-Hood Navier-Stokes, fictitious-domain coupling)"
  HOMEPAGE_URL "https://example.invalid/ephyra"
  LANGUAGES CXX)

# Tests, examples and install rules are on by default only when ephyra is the
# project being built, not when it is pulled into another one.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(EPHYRA_IS_TOP_LEVEL ON)
else()
  set(EPHYRA_IS_TOP_LEVEL OFF)
endif()

option(EPHYRA_BUILD_TESTS "Build the ephyra unit tests" ${EPHYRA_IS_TOP_LEVEL})
option(EPHYRA_BUILD_EXAMPLES "Build the ephyra examples and benchmarks" ${EPHYRA_IS_TOP_LEVEL})
option(EPHYRA_INSTALL "Generate the install target for ephyra" ${EPHYRA_IS_TOP_LEVEL})

if(EPHYRA_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # The numerics are unusable unoptimised (Eigen expression templates).
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 QUIET NO_MODULE)
  if(NOT Eigen3_FOUND)
    message(FATAL_ERROR
      "ephyra needs Eigen 3.4 (its only dependency), which was not found.\n"
      "Install it, then configure again:\n"
      "  Debian/Ubuntu:  apt-get install libeigen3-dev\n"
      "  Fedora:         dnf install eigen3-devel\n"
      "  macOS:          brew install eigen\n"
      "or point CMake at an existing install with -DEigen3_DIR=<prefix>/share/eigen3/cmake.")
  endif()
endif()

# Before the target: its INSTALL_INTERFACE include directory is CMAKE_INSTALL_INCLUDEDIR.
include(GNUInstallDirs)

add_library(ephyra INTERFACE)
add_library(ephyra::ephyra ALIAS ephyra)
target_compile_features(ephyra INTERFACE cxx_std_20)
target_include_directories(ephyra INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ephyra INTERFACE Eigen3::Eigen)

if(EPHYRA_INSTALL)
  include(CMakePackageConfigHelpers)
  set(EPHYRA_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/ephyra/cmake)

  install(TARGETS ephyra EXPORT ephyraTargets)
  install(DIRECTORY include/ephyra DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT ephyraTargets NAMESPACE ephyra:: DESTINATION ${EPHYRA_CMAKE_DIR})

  configure_package_config_file(cmake/ephyraConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/ephyraConfig.cmake
    INSTALL_DESTINATION ${EPHYRA_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ephyraConfigVersion.cmake
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES
    ${CMAKE_CURRENT_BINARY_DIR}/ephyraConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/ephyraConfigVersion.cmake
    DESTINATION ${EPHYRA_CMAKE_DIR})
  install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/ephyra)
endif()

if(EPHYRA_BUILD_TESTS OR EPHYRA_BUILD_EXAMPLES)
  include(cmake/ephyraWarnings.cmake)
endif()

if(EPHYRA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(EPHYRA_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
