cmake_minimum_required(VERSION 3.22)
# Copies src/ to WORK, plants `#include "scene/scene.hpp"`
# in an engine file, and requires cmake/check_layers.cmake to fail naming it.
file(REMOVE_RECURSE ${WORK})
file(COPY ${SRC}/ DESTINATION ${WORK}/src)
file(READ ${WORK}/src/engine/bed_state.hpp text)
file(WRITE ${WORK}/src/engine/bed_state.hpp "#include \"scene/scene.hpp\"\n${text}")
execute_process(COMMAND ${CMAKE_COMMAND} -DSRC=${WORK}/src -P ${SRC}/../cmake/check_layers.cmake
  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "check_layers passed a tree where engine/ includes scene/")
endif()
if(NOT err MATCHES "engine/bed_state.hpp: #include \"scene/scene.hpp\"")
  message(FATAL_ERROR "check_layers failed but did not name the planted include:\n${err}")
endif()
file(REMOVE_RECURSE ${WORK})
