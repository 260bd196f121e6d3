# Consumer that vendors ephyra's source tree with add_subdirectory.
# Configured by tests/cmake/CMakeLists.txt with -DEPHYRA_SOURCE_DIR=<ephyra source>.
cmake_minimum_required(VERSION 3.20)
project(ephyra_consumer_add_subdirectory LANGUAGES CXX)

add_subdirectory(${EPHYRA_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ephyra)

# Pulled into another project, ephyra must not add its tests, examples or install rules.
foreach(option IN ITEMS EPHYRA_BUILD_TESTS EPHYRA_BUILD_EXAMPLES EPHYRA_INSTALL)
  if(${option})
    message(FATAL_ERROR "${option} is ON in a consumer build; it must default to OFF")
  endif()
endforeach()
get_property(ephyra_subdirs DIRECTORY ${EPHYRA_SOURCE_DIR} PROPERTY SUBDIRECTORIES)
if(ephyra_subdirs OR TARGET ephyra_project_options)
  message(FATAL_ERROR "ephyra added its own tests/examples to a consumer: ${ephyra_subdirs}")
endif()

add_executable(ephyra_consumer ${CMAKE_CURRENT_SOURCE_DIR}/../main.cpp)
target_compile_options(ephyra_consumer PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(ephyra_consumer PRIVATE ephyra::ephyra)
