# Malformed diagrams: each must be refused as bad input (exit code 2, no
# crash) with the error kind and the file:line:col that expected.txt gives.
# One test per diagram, bad_diagram.<name>; see expected.txt for the format.
set(EXPECT ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
set(RUN_KEEPS_CSV ${CMAKE_CURRENT_SOURCE_DIR}/run_keeps_csv.sh)
set(CLI $<TARGET_FILE:blockflow>)
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(OUT ${CMAKE_CURRENT_BINARY_DIR})

# A regular expression matching `text` literally.
function(bad_diagram_literal_regex text out)
  string(REGEX REPLACE "([][.*+?^$(){}|\\\\])" "\\\\\\1" escaped "${text}")
  set(${out} "${escaped}" PARENT_SCOPE)
endfunction()

# Registers bad_diagram.<name>: `blockflow check <file>`, run in <dir>, must
# exit with code 2 and print a line starting "<place>: error[<kind>]" (and
# match every regular expression of PATTERNS); with RUN,
# bad_diagram.<name>.run does the same with `blockflow run`.
function(bad_diagram_test name dir file kind place)
  cmake_parse_arguments(ARG "RUN" "" "DEPENDS;PATTERNS" ${ARGN})
  bad_diagram_literal_regex("${place}: error[${kind}]" pattern)
  add_test(NAME bad_diagram.${name}
           COMMAND ${EXPECT} 2 "^${pattern}" ${ARG_PATTERNS} -- ${CLI} check ${file}
           WORKING_DIRECTORY ${dir})
  set_tests_properties(bad_diagram.${name} PROPERTIES TIMEOUT 60 LABELS bad_diagram)
  if(ARG_DEPENDS)
    set_tests_properties(bad_diagram.${name} PROPERTIES FIXTURES_REQUIRED "${ARG_DEPENDS}")
  endif()
  if(ARG_RUN)
    add_test(NAME bad_diagram.${name}.run
             COMMAND ${RUN_KEEPS_CSV} ${EXPECT} ${OUT}/${name}.csv
                     2 "^${pattern}" ${ARG_PATTERNS} -- ${CLI} run ${file} --out ${OUT}/${name}.csv
             WORKING_DIRECTORY ${dir})
    set_tests_properties(bad_diagram.${name}.run PROPERTIES TIMEOUT 60 LABELS bad_diagram)
    if(ARG_DEPENDS)
      set_tests_properties(bad_diagram.${name}.run PROPERTIES FIXTURES_REQUIRED "${ARG_DEPENDS}")
    endif()
  endif()
endfunction()

# The committed diagrams, from expected.txt.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HERE}/expected.txt)
file(STRINGS ${HERE}/expected.txt lines)
foreach(line IN LISTS lines)
  if(line MATCHES "^[ \t]*(#|$)")
    continue()
  endif()
  if(NOT line MATCHES "^([^ \t]+)\\.yaml[ \t]+([a-z-]+)[ \t]+([^ \t]+)[ \t]*(run)?[ \t]*$")
    message(FATAL_ERROR "tests/bad_diagrams/expected.txt: cannot read the line '${line}'")
  endif()
  set(name ${CMAKE_MATCH_1})
  set(kind ${CMAKE_MATCH_2})
  set(place ${CMAKE_MATCH_3})
  set(run ${CMAKE_MATCH_4})
  if(NOT place MATCHES "\\.yaml:")
    set(place "${name}.yaml:${place}")
  endif()
  if(run)
    bad_diagram_test(${name} ${HERE} ${name}.yaml ${kind} ${place} RUN)
  else()
    bad_diagram_test(${name} ${HERE} ${name}.yaml ${kind} ${place})
  endif()
endforeach()

# Every diagram has its expectation and every expectation its diagram, and
# there are at least 30 of them.
add_test(NAME bad_diagram.expectations
         COMMAND ${CMAKE_COMMAND} -DDIR=${HERE} -DMIN_COUNT=30 -P ${HERE}/check_expectations.cmake)
set_tests_properties(bad_diagram.expectations PROPERTIES LABELS bad_diagram)

# Diagrams too big to commit, generated into the build tree when the tests run.
add_test(NAME bad_diagram.generate_large
         COMMAND ${CMAKE_COMMAND} -DOUT_DIR=${OUT} -P ${HERE}/make_large_diagrams.cmake)
add_test(NAME bad_diagram.remove_large
         COMMAND ${CMAKE_COMMAND} -E rm -f ${OUT}/too_large_50mb.yaml ${OUT}/many_errors.yaml)
set_tests_properties(bad_diagram.generate_large PROPERTIES FIXTURES_SETUP bad_diagram_large
                     TIMEOUT 300 LABELS bad_diagram)
set_tests_properties(bad_diagram.remove_large PROPERTIES FIXTURES_CLEANUP bad_diagram_large
                     LABELS bad_diagram)
# 50 MB: refused before it is read, cited at its first line.
bad_diagram_test(too_large_50mb ${OUT} too_large_50mb.yaml file-too-large too_large_50mb.yaml:1:1
                 RUN DEPENDS bad_diagram_large)
# 50,000 misspelt parameters: every one is reported, and the report takes
# time linear in their number (it reads the file once, not once per error).
bad_diagram_test(many_errors ${OUT} many_errors.yaml unknown-parameter many_errors.yaml:3:20
                 PATTERNS "^many_errors\\.yaml:50002:24: error\\[unknown-parameter\\]" "^50000 errors$"
                 DEPENDS bad_diagram_large)
# Under AddressSanitizer the check runs several times slower (about 25 s on
# two busy cores, against 5 s); the limit still tells linear from quadratic.
if(BLOCKFLOW_SANITIZE)
  set_tests_properties(bad_diagram.many_errors PROPERTIES TIMEOUT 180)
endif()
