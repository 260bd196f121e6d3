# cmake -DBUILD_DIR=<ephyra build> -DPREFIX=<dir> [-DCONFIG=<cfg>] -P install_to_prefix.cmake
# Installs the ephyra build into an emptied PREFIX (setup of the find_package consumer
# test), then checks that the licence, headers and package files arrived.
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
                      share/doc/ephyra/LICENSE)
  if(NOT EXISTS "${PREFIX}/${file}")
    message(FATAL_ERROR "install did not produce ${PREFIX}/${file}")
  endif()
endforeach()
