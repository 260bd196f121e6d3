# Consumer of an installed ephyra: find_package(ephyra 0.1 CONFIG REQUIRED).
# Configured by tests/cmake/CMakeLists.txt with -DCMAKE_PREFIX_PATH=<install prefix>
# and -DEPHYRA_PREFIX=<the same prefix>, after the install fixture ran.
cmake_minimum_required(VERSION 3.20)
project(ephyra_consumer_find_package LANGUAGES CXX)

# The version file says SameMajorVersion: a newer minor or another major is refused.
# (Asked first, so that a refused request leaves nothing cached for the real one.)
foreach(incompatible IN ITEMS 0.2 1.0)
  find_package(ephyra ${incompatible} CONFIG QUIET)
  if(ephyra_FOUND)
    message(FATAL_ERROR "find_package(ephyra ${incompatible}) accepted version ${ephyra_VERSION}")
  endif()
endforeach()
unset(ephyra_DIR CACHE)

find_package(ephyra 0.1 CONFIG REQUIRED)
message(STATUS "ephyra ${ephyra_VERSION} from ${ephyra_DIR}")
if(NOT ephyra_VERSION VERSION_GREATER_EQUAL 0.1 OR NOT ephyra_VERSION VERSION_LESS 1.0)
  message(FATAL_ERROR "unexpected ephyra_VERSION ${ephyra_VERSION}")
endif()

# The package must be the freshly installed one, with headers from the prefix and not
# from the source tree.
file(REAL_PATH "${EPHYRA_PREFIX}" prefix)
file(REAL_PATH "${ephyra_DIR}" config_dir)
get_target_property(includes ephyra::ephyra INTERFACE_INCLUDE_DIRECTORIES)
foreach(path IN LISTS config_dir includes)
  file(REAL_PATH "${path}" real_path)
  string(FIND "${real_path}" "${prefix}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "ephyra path ${path} is outside the install prefix ${prefix}")
  endif()
endforeach()
if(NOT EXISTS "${prefix}/include/ephyra/ephyra.hpp")
  message(FATAL_ERROR "the install prefix has no include/ephyra/ephyra.hpp")
endif()

add_executable(ephyra_consumer ${CMAKE_CURRENT_SOURCE_DIR}/../main.cpp)
target_compile_options(ephyra_consumer PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(ephyra_consumer PRIVATE ephyra::ephyra)
