# Consumer that gets ephyra with FetchContent. The test points SOURCE_DIR at the
# local source tree (no network); a real project would give a URL or GIT_REPOSITORY.
cmake_minimum_required(VERSION 3.20)
project(ephyra_consumer_fetch_content LANGUAGES CXX)

include(FetchContent)
FetchContent_Declare(ephyra SOURCE_DIR ${EPHYRA_SOURCE_DIR})
FetchContent_MakeAvailable(ephyra)

foreach(option IN ITEMS EPHYRA_BUILD_TESTS EPHYRA_BUILD_EXAMPLES EPHYRA_INSTALL)
  if(${option})
    message(FATAL_ERROR "${option} is ON in a consumer build; it must default to OFF")
  endif()
endforeach()
get_property(ephyra_subdirs DIRECTORY ${ephyra_SOURCE_DIR} PROPERTY SUBDIRECTORIES)
if(ephyra_subdirs OR TARGET ephyra_project_options)
  message(FATAL_ERROR "ephyra added its own tests/examples to a consumer: ${ephyra_subdirs}")
endif()

add_executable(ephyra_consumer ${CMAKE_CURRENT_SOURCE_DIR}/../main.cpp)
target_compile_options(ephyra_consumer PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(ephyra_consumer PRIVATE ephyra::ephyra)
