# cmake -DBUILD_DIR=<ephyra build> -DPREFIX=<dir> [-DCONFIG=<cfg>] -P install_to_prefix.cmake
# Installs the ephyra build into an emptied PREFIX (setup of the find_package consumer
# test), then checks that the licence, README, headers and package files arrived and
# that the version file answers requests as SameMajorVersion + ARCH_INDEPENDENT should.
cmake_minimum_required(VERSION 3.20)  # policies as in the project (CMP0012: if(TRUE))
file(REMOVE_RECURSE "${PREFIX}")
set(config_args)
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" ${config_args}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed (${rc})")
endif()
foreach(file IN ITEMS include/ephyra/ephyra.hpp share/ephyra/cmake/ephyraConfig.cmake
                      share/ephyra/cmake/ephyraConfigVersion.cmake share/ephyra/cmake/ephyraTargets.cmake
                      share/doc/ephyra/LICENSE share/doc/ephyra/README.md)
  if(NOT EXISTS "${PREFIX}/${file}")
    message(FATAL_ERROR "install did not produce ${PREFIX}/${file}")
  endif()
endforeach()
# The version file, evaluated as find_package() does, by a consumer with 4-byte pointers
# (header-only, so ARCH_INDEPENDENT): SameMajorVersion accepts 0.1 and refuses 0.2 and 1.0.
function(check_version_file request expected)
  set(PACKAGE_FIND_NAME ephyra)
  set(PACKAGE_FIND_VERSION ${request})
  string(REPLACE "." ";" parts ${request})
  list(LENGTH parts PACKAGE_FIND_VERSION_COUNT)
  list(GET parts 0 PACKAGE_FIND_VERSION_MAJOR)
  list(GET parts 1 PACKAGE_FIND_VERSION_MINOR)
  set(PACKAGE_FIND_VERSION_PATCH 0)
  set(CMAKE_SIZEOF_VOID_P 4)
  include("${PREFIX}/share/ephyra/cmake/ephyraConfigVersion.cmake")
  if(PACKAGE_VERSION_UNSUITABLE OR NOT PACKAGE_VERSION_COMPATIBLE STREQUAL expected)
    message(FATAL_ERROR "ephyra ${PACKAGE_VERSION} for a request of ${request} from a 32-bit "
                        "consumer: compatible = '${PACKAGE_VERSION_COMPATIBLE}', unsuitable = "
                        "'${PACKAGE_VERSION_UNSUITABLE}'; expected compatible = ${expected}")
  endif()
endfunction()
check_version_file(0.1 TRUE)
check_version_file(0.2 FALSE)
check_version_file(1.0 FALSE)
