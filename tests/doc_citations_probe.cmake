cmake_minimum_required(VERSION 3.22)
# Copies docs/ and one source file to WORK, plants a citation of a heading
# docs/bed.md does not have and of a file that does not exist, and requires
# cmake/check_doc_citations.cmake to fail naming both.
file(REMOVE_RECURSE ${WORK})
file(COPY ${ROOT}/docs/ DESTINATION ${WORK}/docs)
file(MAKE_DIRECTORY ${WORK}/src/engine)
file(WRITE ${WORK}/src/engine/probe.hpp
  "// (docs/bed.md, \"The step\") holds; (docs/bed.md, \"No such heading\") does not;\n"
  "// tests/unit_no_such_test.cpp does not exist.\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK} -P ${ROOT}/cmake/check_doc_citations.cmake
  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "check_doc_citations passed a tree citing a heading that does not exist")
endif()
foreach(expected "src/engine/probe.hpp: docs/bed.md has no heading \"No such heading\""
                 "src/engine/probe.hpp: tests/unit_no_such_test.cpp does not exist")
  string(FIND "${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "check_doc_citations did not name: ${expected}\n${err}")
  endif()
endforeach()
string(FIND "${err}" "The step" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "check_doc_citations refused a heading that exists:\n${err}")
endif()
file(REMOVE_RECURSE ${WORK})
