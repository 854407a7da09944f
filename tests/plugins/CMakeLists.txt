# Block plugins (engine/plugin.h): tiny plugins built as MODULE libraries,
# and the errors each bad one must give (exit code 2, never a crash).
foreach(name test_blocks duplicate_type no_entry_point wrong_abi registration_throws marker)
  add_library(blockflow_${name} MODULE ${name}.cc)
  target_link_libraries(blockflow_${name} PRIVATE blockflow_engine)
endforeach()

# Diagrams that name the plugins relative to themselves, generated next to
# the build's lib/ directory.
file(RELATIVE_PATH PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
set(TEST_BLOCKS ${CMAKE_SHARED_MODULE_PREFIX}blockflow_test_blocks${CMAKE_SHARED_MODULE_SUFFIX})
set(DUPLICATE_TYPE ${CMAKE_SHARED_MODULE_PREFIX}blockflow_duplicate_type${CMAKE_SHARED_MODULE_SUFFIX})
set(MARKER ${CMAKE_SHARED_MODULE_PREFIX}blockflow_marker${CMAKE_SHARED_MODULE_SUFFIX})
foreach(diagram offset_loop offset_integrator factory_throws duplicate_type marker)
  configure_file(${diagram}.yaml.in ${CMAKE_CURRENT_BINARY_DIR}/${diagram}.yaml @ONLY)
endforeach()

set(EXPECT ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
set(CLI $<TARGET_FILE:blockflow>)
set(FIG3 ${CMAKE_SOURCE_DIR}/diagrams/fig3_smc_leso.yaml)
set(OUT ${CMAKE_CURRENT_BINARY_DIR})
function(plugin_test name)
  add_test(NAME plugin.${name} COMMAND ${EXPECT} ${ARGN})
  set_tests_properties(plugin.${name} PROPERTIES LABELS plugin TIMEOUT 60)
endfunction()

plugin_test(blocks_lists_its_types 0 "^test_offset +y = u \\+ c" "^gain "
            -- ${CLI} blocks --plugin $<TARGET_FILE:blockflow_test_blocks>)
# x = 0.5 n at t = n: the plugin's block runs in the loop.
plugin_test(diagram_loads_its_plugins 0 "^loading plugin /.*libblockflow_test_blocks\\.so \\(named at .*offset_loop\\.yaml:6:11\\)$"
            "^t,delay\\.y\\[0\\]$" "^2,1$"
            -- ${CLI} run ${OUT}/offset_loop.yaml --out - --quiet --allow-plugins)
# Named twice (--plugin and plugins:), a library is loaded once.
plugin_test(named_twice_is_loaded_once 0 "ok, 2 blocks"
            -- ${CLI} check ${OUT}/offset_loop.yaml --plugin $<TARGET_FILE:blockflow_test_blocks>)
plugin_test(missing_library 2 "^--plugin /nonexistent/libnope\\.so: error\\[plugin\\]: plugin '/nonexistent/libnope\\.so': no such file"
            -- ${CLI} run ${FIG3} --plugin /nonexistent/libnope.so)
plugin_test(not_a_library 2 "error\\[plugin\\]: .*cannot load it: .*offset_loop\\.yaml\\.in"
            -- ${CLI} check ${FIG3} --plugin ${CMAKE_CURRENT_SOURCE_DIR}/offset_loop.yaml.in)
plugin_test(missing_entry_point 2 "error\\[plugin\\]: .*no entry point blockflow_plugin_abi_version\\(\\)"
            -- ${CLI} check ${FIG3} --plugin $<TARGET_FILE:blockflow_no_entry_point>)
plugin_test(abi_mismatch 2 "error\\[plugin\\]: .*built for plugin ABI [0-9]+, and this blockflow has ABI [0-9]+: rebuild it"
            -- ${CLI} run ${FIG3} --plugin $<TARGET_FILE:blockflow_wrong_abi>)
plugin_test(registration_throws 2 "error\\[plugin\\]: .*its registration failed: the test plugin cannot find its configuration"
            -- ${CLI} check ${FIG3} --plugin $<TARGET_FILE:blockflow_registration_throws>)
plugin_test(registers_an_existing_type 2
            "^duplicate_type\\.yaml:6:5: error\\[plugin\\]: .*already exist: 'gain' \\(built in\\)$"
            -- ${CLI} check duplicate_type.yaml --allow-plugins)
set_tests_properties(plugin.registers_an_existing_type PROPERTIES WORKING_DIRECTORY ${OUT})
plugin_test(factory_throws 2
            "^factory_throws\\.yaml:7:3: error\\[bad-value\\]: block 'boom' \\(test_throwing\\): its factory failed: the test plugin refuses to make 'boom'$"
            -- ${CLI} run factory_throws.yaml --out ${OUT}/factory_throws.csv --allow-plugins)
set_tests_properties(plugin.factory_throws PROPERTIES WORKING_DIRECTORY ${OUT})

# Loading a plugin runs its code, so a diagram's plugins load only with the
# user's consent: without it nothing is loaded (the marker plugin's
# constructor would leave a file), with it they are, each named first.
set(CONSENT ${CMAKE_CURRENT_SOURCE_DIR}/consent.sh)
foreach(command check graph run)
  set(extra "")
  if(command STREQUAL "graph")
    set(extra --out ${OUT}/marker.dot)
  elseif(command STREQUAL "run")
    set(extra --out ${OUT}/marker.csv)
  endif()
  add_test(NAME plugin.${command}_loads_nothing_without_consent
           COMMAND ${CONSENT} ${OUT}/marker.loaded.${command} 2
                   "marker\\.yaml:4:11: error\\[plugin\\]: this names a plugin, a shared library whose code would run in this program: '/.*libblockflow_marker\\.so'; it is loaded only with your consent: pass --allow-plugins"
                   -- ${CLI} ${command} ${OUT}/marker.yaml ${extra})
endforeach()
add_test(NAME plugin.allow_plugins_loads_them
         COMMAND ${CONSENT} ${OUT}/marker.loaded.allowed 0 "^loading plugin /.*libblockflow_marker\\.so \\(named at"
                 -- ${CLI} check ${OUT}/marker.yaml --allow-plugins)
add_test(NAME plugin.named_on_the_command_line_is_consent
         COMMAND ${CONSENT} ${OUT}/marker.loaded.named 0 "ok, 1 blocks"
                 -- ${CLI} check ${OUT}/marker.yaml --plugin $<TARGET_FILE:blockflow_marker>)
set_tests_properties(plugin.check_loads_nothing_without_consent plugin.graph_loads_nothing_without_consent
                     plugin.run_loads_nothing_without_consent plugin.allow_plugins_loads_them
                     plugin.named_on_the_command_line_is_consent PROPERTIES LABELS plugin TIMEOUT 60)

# Compiled, a plugin's block (which has no compiled form) is called through
# the interpreter from the compiled schedule: the same log, byte for byte.
add_test(NAME plugin.compiled_calls_the_plugins_block
         COMMAND sh -c "\"$1\" run \"$2\" --allow-plugins --out \"$3/interp.csv\" --quiet && \
                        \"$1\" run \"$2\" --allow-plugins --compiled --out \"$3/compiled.csv\" 2>&1 | \
                        grep -q '^compiled: 2 of 3 calls' && cmp \"$3/interp.csv\" \"$3/compiled.csv\""
                 sh ${CLI} ${OUT}/offset_integrator.yaml ${OUT})
set_tests_properties(plugin.compiled_calls_the_plugins_block PROPERTIES LABELS plugin TIMEOUT 60
                     ENVIRONMENT BLOCKFLOW_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache)
