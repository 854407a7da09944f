# Command-line tests: exit codes and messages of build/bin/blockflow.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(CLI $<TARGET_FILE:blockflow>)
set(DIAGRAMS ${CMAKE_SOURCE_DIR}/diagrams)
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(OUT ${CMAKE_CURRENT_BINARY_DIR})

function(cli_test name)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${ARGN})
endfunction()

cli_test(run_writes_csv 0 "-> ${OUT}/servo.csv"
         -- ${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --out ${OUT}/servo.csv)
cli_test(run_to_stdout_prints_header 0 "^t,ref_hold\\.y\\[0\\],angle\\.y\\[0\\],law\\.y\\[0\\]$"
         "^3,0\\.5235987755982988[0-9]*,"
         -- ${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --out - --quiet)
cli_test(run_t_end_overrides 0 "^1,0\\.52359877559829882"
         -- ${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --out - --quiet --t-end 1)
cli_test(run_set_and_params 0 "^t,"
         -- ${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --out - --quiet --set kp=1 --set angle.initial=0.1
            --params ${HERE}/swap_gain.params.yaml)
cli_test(check_reports_three_mistakes 2 "three_mistakes.yaml:3:16: error\\[unknown-block-type\\]"
         "three_mistakes.yaml:4:22: error\\[unknown-parameter\\]" "three_mistakes.yaml:8:5: error\\[unknown-port\\]"
         "3 errors" -- ${CLI} check ${HERE}/three_mistakes.yaml)
cli_test(check_ok 0 "ok, 13 blocks, 2 continuous states" -- ${CLI} check ${DIAGRAMS}/mixed_rate_servo.yaml)
cli_test(check_ok_sources_example 0 "ok, 14 blocks, 5 continuous states" -- ${CLI} check ${DIAGRAMS}/examples/sources.yaml)
cli_test(check_refuses_a_bad_csv_of_from_csv 2 "from_csv_bad_file.yaml:5:32: error\\[bad-value\\]"
         "bad_number.csv:3:3: 'abc' is not a number"
         -- ${CLI} check ${HERE}/from_csv_bad_file.yaml)
# Its 20 Hz set-point meets its 50 Hz measurement in one sum: a direct
# rate crossing, a warning by default (docs/semantics.md#rate-transitions).
cli_test(check_warns_of_a_rate_crossing 0
         "mixed_rate_servo.yaml:[0-9]+:[0-9]+: warning\\[rate-transition\\]: ref_hold\\.y \\(discrete 0\\.05\\) drives error\\.u0"
         "ok, 13 blocks"
         -- ${CLI} check ${DIAGRAMS}/mixed_rate_servo.yaml)
cli_test(bad_set_is_bad_input 2 "no block 'nope'" -- ${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --set nope.k=1)
cli_test(missing_file_is_bad_input 2 "no such file" -- ${CLI} run ${HERE}/absent.yaml)
cli_test(diverging_run_fails_with_time_and_block 1 "simulation failed at t = [0-9.e+-]+ s in block '(x|grow)'"
         -- ${CLI} run ${HERE}/diverges.yaml --out ${OUT}/diverges.csv)
cli_test(blocks_lists_types 0 "^gain +Multiply" "^integrator " -- ${CLI} blocks)
cli_test(blocks_describes_a_type 0 "^gain: " "sample_time|k +matrix" -- ${CLI} blocks gain)
cli_test(blocks_unknown_type 2 "did you mean 'gain'" -- ${CLI} blocks gian)
cli_test(no_subcommand_is_bad_input 2 "" -- ${CLI})
# Window [1, 3] of a.y[0] holds 2, 4, -1: AME 5/3, STD sqrt(38/9), RMS sqrt(7).
cli_test(stats_over_a_window 0 "a\\.y\\[0\\] +3 +1\\.66667 +2\\.0548 +2\\.64575"
         -- ${CLI} stats ${HERE}/stats_fixture.csv --signal a.y[0] --from 1 --to 3)
cli_test(stats_minus_a_column 0 "a\\.y\\[0\\] +3 +0\\.666667"
         -- ${CLI} stats ${HERE}/stats_fixture.csv --signal a.y[0] --from 1 --to 3 --minus a.y[1])
cli_test(stats_unknown_signal 2 "did you mean 'a\\.y\\[0\\]'" -- ${CLI} stats ${HERE}/stats_fixture.csv --signal a.y[9])
# blockflow test: the shipped diagrams pass; a broken expectation fails with
# its measured value (exit 1); a malformed test file is bad input (exit 2).
cli_test(test_shipped_diagrams_pass 0 "^[0-9]+ test files, [0-9]+ expectations, 0 failed$"
         -- ${CLI} test ${DIAGRAMS} --junit ${OUT}/diagrams.junit.xml)
cli_test(test_broken_expectation_fails 1 "FAIL  final lag\\.y  measured 0\\.999955, expected 2 ± 0\\.01"
         "PASS  final lag\\.y" "1 failed" -- ${CLI} test ${CMAKE_SOURCE_DIR}/tests/diagram_tests/broken_expectation.test.yaml)
cli_test(test_bad_field_is_bad_input 2 "bad_field\\.test\\.yaml:6:5: error\\[unknown-key\\]"
         -- ${CLI} test ${CMAKE_SOURCE_DIR}/tests/diagram_tests/bad_field.test.yaml)
cli_test(test_missing_path_is_bad_input 2 "no such file" -- ${CLI} test ${HERE}/nowhere)
# blockflow test: what cannot be checked is bad input (exit 2), cited at the
# field, never a pass; a JUnit report that cannot be written is an error
# (exit 1) and never said to be written; neither the report nor a golden
# file goes over an input or, for goldens, outside the test file's
# directory without --golden-dir.
set(DIAGRAM_TESTS ${CMAKE_SOURCE_DIR}/tests/diagram_tests)
set(LACKS ${CMAKE_CURRENT_SOURCE_DIR}/lacks.sh)
cli_test(test_junit_to_a_full_disk_fails 1 "^error: could not write /dev/full: No space left on device$"
         -- ${LACKS} "wrote" -- ${CLI} test ${DIAGRAM_TESTS}/lag.test.yaml --junit /dev/full)
cli_test(test_junit_written_says_where 0 "^wrote ${OUT}/lag\\.junit\\.xml$"
         -- ${CLI} test ${DIAGRAM_TESTS}/lag.test.yaml --junit ${OUT}/lag.junit.xml)
cli_test(test_junit_over_the_test_file_is_refused 2
         "^error: could not write ${DIAGRAM_TESTS}/lag\\.test\\.yaml: it is one of the inputs"
         -- ${LACKS} "PASS" -- ${CLI} test ${DIAGRAM_TESTS}/lag.test.yaml --junit ${DIAGRAM_TESTS}/lag.test.yaml)
cli_test(test_junit_over_the_diagram_is_refused 2 "it is one of the inputs \\('${DIAGRAM_TESTS}/lag\\.yaml'\\)"
         -- ${CLI} test ${DIAGRAM_TESTS}/lag.test.yaml --junit ${DIAGRAM_TESTS}/lag.yaml)
cli_test(test_update_golden_outside_its_directory_is_refused 2
         "golden_outside\\.yaml:8:13: error\\[out-of-range\\]: golden: --update-golden writes only under"
         "pass --golden-dir DIR to allow writing golden files under DIR"
         -- ${CLI} test ${DIAGRAM_TESTS}/cli/golden_outside.yaml --update-golden)
cli_test(test_golden_dir_elsewhere_does_not_allow_it 2 "or under --golden-dir ${OUT}/goldens,"
         -- ${CLI} test ${DIAGRAM_TESTS}/cli/golden_outside.yaml --update-golden --golden-dir ${OUT}/goldens)
cli_test(test_golden_dir_needs_update_golden 2 "--golden-dir requires --update-golden"
         -- ${CLI} test ${DIAGRAM_TESTS}/cli/golden_outside.yaml --golden-dir ${OUT}/goldens)
cli_test(test_window_without_a_sample_is_bad_input 2
         "BAD   bound lag\\.y  .*/empty_window\\.yaml:9:11: no logged sample in \\[0\\.0002, 0\\.0008\\] s"
         "1 expectations, 0 failed, 1 bad input"
         -- ${CLI} test ${DIAGRAM_TESTS}/cli/empty_window.yaml)
cli_test(test_impossible_expectations_are_bad_input 2
         "impossible\\.yaml:10:10: error\\[out-of-range\\]: final tol: expected a number >= 0, got '-0\\.01'"
         "impossible\\.yaml:14:17: error\\[out-of-range\\]: rise_time to_percent: expected more than from_percent \\(60 %\\), got '50'"
         "impossible\\.yaml:17:11: error\\[out-of-range\\]: bound from: expected a time before the end of the run \\(the run ends at t_end = 5 s\\), got '6'"
         "^3 errors$" -- ${CLI} test ${DIAGRAM_TESTS}/cli/impossible.yaml)
cli_test(test_bad_index_is_bad_input 2
         "bad_index\\.yaml:7:12: error\\[bad-value\\]: final: expected a signal such as plant\\.angles\\[0\\]; 'lag\\.y\\[-1\\]': the index must be a whole number >= 0, got '-1'"
         -- ${CLI} test ${DIAGRAM_TESTS}/cli/bad_index.yaml)
cli_test(test_prints_values_in_their_units 0 "PASS  final lag\\.y  measured 57\\.2932 deg, expected 57 deg ± 2 deg"
         -- ${CLI} test ${DIAGRAM_TESTS}/cli/units.yaml)
# blockflow tune and sweep on small studies.
set(STUDY ${CMAKE_SOURCE_DIR}/tests/data/study)
cli_test(tune_writes_overlay_history 0 "objective [0-9.e+-]+ at the diagram's values, [0-9.e+-]+ tuned; [0-9]+ evaluations"
         "wrote ${OUT}/tune/pd\\.params\\.yaml" "wrote ${OUT}/tune/pd\\.history\\.csv"
         -- ${CLI} tune ${STUDY}/pd.tune.yaml --out-dir ${OUT}/tune --threads 2 -q)
cli_test(sweep_prints_aggregate 0 "^12 runs, 0 failed" "^itae +[0-9.e+-]+ " "wrote ${OUT}/grid\\.csv"
         -- ${CLI} sweep ${STUDY}/grid.sweep.yaml --out ${OUT}/grid.csv -q)
cli_test(sweep_range 0 "^3 runs, 0 failed" -- ${CLI} sweep ${STUDY}/monte_carlo.sweep.yaml --runs 4:7 --out ${OUT}/mc.csv -q)
cli_test(sweep_bad_range 2 "the sweep has runs 0 to 23" -- ${CLI} sweep ${STUDY}/monte_carlo.sweep.yaml --runs 20:30 -q)
cli_test(tune_bad_file 2 "error\\[unknown-key\\]" -- ${CLI} tune ${STUDY}/grid.sweep.yaml -q)
# Studies that refuse, fail or cannot write: values and integers checked
# before the first run (exit 2, citing the entry), every failure and failed
# write reported (exit 1, and no "wrote" for what was not written), no input
# overwritten, and nothing from a spec run by gnuplot.
cli_test(sweep_value_refused_before_the_runs 2
         "bad_value\\.sweep\\.yaml:4:3: error\\[out-of-range\\]: grid noise\\.power: must be >= 0, got -1"
         -- ${CLI} sweep ${STUDY}/bad_value.sweep.yaml --out ${OUT}/bad_value.csv -q)
cli_test(tune_max_cycles_beyond_an_int 2
         "huge_cycles\\.tune\\.yaml:7:[0-9]+: error\\[out-of-range\\]: abc max_cycles must be a whole number in \\[0, 1000000000\\], got 4294967297"
         -- ${CLI} tune ${STUDY}/huge_cycles.tune.yaml --out-dir ${OUT}/huge_cycles -q)
cli_test(tune_negative_index 2
         "negative_index\\.tune\\.yaml:4:3: error\\[unknown-parameter\\]: cannot tune 'p\\.k\\[-1\\]': .*the index must be a whole number >= 0, got '-1'"
         -- ${CLI} tune ${STUDY}/negative_index.tune.yaml --out-dir ${OUT}/negative_index -q)
cli_test(sweep_runs_in_exponent_form 2 "error\\[bad-value\\]: expected A:B, run indices with 0 <= A < B <= 24 \\(A: from A to the end\\), got '1e3:2e3'"
         -- ${CLI} sweep ${STUDY}/monte_carlo.sweep.yaml --runs 1e3:2e3 --out ${OUT}/runs_bad.csv -q)
cli_test(sweep_runs_with_junk 2 "error\\[bad-value\\]: expected A:B.*got '2x:5junk'"
         -- ${CLI} sweep ${STUDY}/monte_carlo.sweep.yaml --runs 2x:5junk --out ${OUT}/runs_bad.csv -q)
cli_test(sweep_runs_negative 2 "error\\[bad-value\\]: expected A:B.*got '-1:3'"
         -- ${CLI} sweep ${STUDY}/monte_carlo.sweep.yaml --runs=-1:3 --out ${OUT}/runs_bad.csv -q)
cli_test(sweep_runs_to_the_end 0 "^19 runs, 0 failed"
         -- ${CLI} sweep ${STUDY}/monte_carlo.sweep.yaml --runs 5: --out ${OUT}/runs_end.csv -q)
cli_test(sweep_every_run_failed 1 "^2 runs, 2 failed" "^wrote ${OUT}/all_fail\\.csv$"
         "^error: every run of the sweep failed \\(run 0: simulation failed"
         -- ${CLI} sweep ${STUDY}/all_fail.sweep.yaml --out ${OUT}/all_fail.csv -q)
cli_test(tune_every_evaluation_failed 1 "^error: every run overflows, the diagram's own values too: every evaluation failed"
         -- ${LACKS} "wrote" -- ${CLI} tune ${STUDY}/all_fail.tune.yaml --out-dir ${OUT}/all_fail -q)
cli_test(tune_keeps_the_diagrams_own_values 0
         "^warning: .*own_values\\.tune\\.yaml:5:3: c\\.value is 0 in the diagram, outside its bounds \\[-5, -3\\]"
         "objective 2 at the diagram's values, 2 tuned"
         "no candidate did better than the diagram's own values \\(the best: 5\\): the overlay keeps them"
         "^wrote ${OUT}/own_values/own_values\\.params\\.yaml$"
         -- ${CLI} tune ${STUDY}/own_values.tune.yaml --out-dir ${OUT}/own_values -q)
cli_test(sweep_out_dev_full 1 "^error: could not write /dev/full: No space left on device$"
         -- ${LACKS} "^wrote" -- ${CLI} sweep ${STUDY}/grid.sweep.yaml --runs 0:2 --out /dev/full -q)
cli_test(sweep_save_runs_dev_full 1 "^error: could not write ${OUT}/full_runs/run_0\\.csv: No space left on device"
         -- sh -c "rm -rf ${OUT}/full_runs && mkdir -p ${OUT}/full_runs && ln -s /dev/full ${OUT}/full_runs/run_0.csv && exec ${CLI} sweep ${STUDY}/grid.sweep.yaml --runs 0:2 --out ${OUT}/full_runs.csv --save-runs ${OUT}/full_runs -q")
cli_test(tune_out_dir_dev_full 1 "^error: could not write ${OUT}/tune_full/pd\\.params\\.yaml: No space left on device$"
         -- ${LACKS} "wrote" -- sh -c "rm -rf ${OUT}/tune_full && mkdir -p ${OUT}/tune_full && ln -s /dev/full ${OUT}/tune_full/pd.params.yaml && exec ${CLI} tune ${STUDY}/pd.tune.yaml --out-dir ${OUT}/tune_full --threads 2 -q")
cli_test(sweep_refuses_to_overwrite_its_diagram 0 "could not write ${OUT}/refuse/pd_loop\\.yaml: it is one of the inputs" "^exit 1$" "^same$"
         -- sh -c "rm -rf ${OUT}/refuse && mkdir -p ${OUT}/refuse && cp ${STUDY}/grid.sweep.yaml ${STUDY}/pd_loop.yaml ${OUT}/refuse/ && (${CLI} sweep ${OUT}/refuse/grid.sweep.yaml --out ${OUT}/refuse/pd_loop.yaml -q || echo exit $?) && cmp -s ${STUDY}/pd_loop.yaml ${OUT}/refuse/pd_loop.yaml && echo same")
cli_test(tune_refuses_to_overwrite_its_overlay 0 "could not write ${OUT}/retune/retune\\.params\\.yaml: it is one of the inputs" "^exit 1$" "^same$"
         -- sh -c "rm -rf ${OUT}/retune && mkdir -p ${OUT}/retune && cp ${STUDY}/retune.tune.yaml ${STUDY}/retune.params.yaml ${STUDY}/pd_loop.yaml ${OUT}/retune/ && (${CLI} tune ${OUT}/retune/retune.tune.yaml --out-dir ${OUT}/retune -q || echo exit $?) && cmp -s ${STUDY}/retune.params.yaml ${OUT}/retune/retune.params.yaml && echo same")
cli_test(sweep_save_runs_in_the_file 0 "^wrote ${OUT}/saved\\.csv$" "^saved$"
         -- sh -c "rm -rf ${OUT}/saved.runs && ${CLI} sweep ${STUDY}/saved.sweep.yaml --out ${OUT}/saved.csv -q && test -f ${OUT}/saved.runs/run_1.csv && echo saved")
find_program(GNUPLOT gnuplot)
if(GNUPLOT)
  set(RAN /tmp/blockflow-study-ran)
  cli_test(tune_name_runs_nothing_in_gnuplot 0 "^wrote ${OUT}/shell_name/shell_name\\.history\\.png$" "^ran nothing$"
           -- sh -c "rm -f ${RAN}-1 ${RAN}-2 ${RAN}-3 && ${CLI} tune ${STUDY}/shell_name.tune.yaml --out-dir ${OUT}/shell_name -q && test ! -e ${RAN}-1 && test ! -e ${RAN}-2 && test ! -e ${RAN}-3 && echo ran nothing")
endif()
# blockflow plot through gnuplot (when it is installed).
find_program(GNUPLOT gnuplot)
if(GNUPLOT)
  cli_test(plot_writes_png 0 "wrote ${OUT}/stats\\.png"
           -- ${CLI} plot ${HERE}/stats_fixture.csv --signal a.y --out ${OUT}/stats.png --title "a test")
  cli_test(plot_writes_svg 0 "wrote ${OUT}/stats\\.svg"
           -- ${CLI} plot ${HERE}/stats_fixture.csv --signal a.y[0] --vs ${HERE}/stats_fixture.csv --out ${OUT}/stats.svg)
endif()
# Stacked panels, a dashed reference, names in the key, steps and log axes
# from the command line.
if(GNUPLOT)
  cli_test(plot_panels_reference_legend_steps_and_log_axes 0 "^wrote ${OUT}/options\\.png$" "PNG"
           -- ${CMAKE_CURRENT_SOURCE_DIR}/run_and_show.sh ${OUT}/options.png ${CLI} plot ${HERE}/stats_fixture.csv --panel a.y[0] --panel a.y[1]
              --reference a.y[1] --legend first --legend second --steps a.y[0] --logy --logx --from 1
              --out ${OUT}/options.png)
endif()
cli_test(plot_an_empty_signal_in_a_panel 2 "--panel a\\.y\\[0\\],,a\\.y\\[1\\]: error\\[bad-value\\]: a panel is SIGNAL\\[,SIGNAL\\.\\.\\.\\], with no empty signal"
         -- ${CLI} plot ${HERE}/stats_fixture.csv --panel a.y[0],,a.y[1] --out ${OUT}/x.png)
cli_test(plot_a_legend_per_line 2 "--legend: error\\[bad-value\\]: give one --legend per line of the first run: the figure has 2 \\(a\\.y\\[0\\], a\\.y\\[1\\]\\), got 1"
         -- ${CLI} plot ${HERE}/stats_fixture.csv --signal a.y --legend roll --out ${OUT}/x.png)
cli_test(plot_unknown_column 2 "no column 'a\\.z'" -- ${CLI} plot ${HERE}/stats_fixture.csv --signal a.z --out ${OUT}/x.png)
cli_test(plot_bad_extension 2 "must be \\.png or \\.svg" -- ${CLI} plot ${HERE}/stats_fixture.csv --signal a.y --out ${OUT}/x.pdf)
# blockflow graph: DOT written here, laid out by Graphviz's dot (when it is
# installed); without dot an .svg is bad input, a .dot still works.
set(SHOW ${CMAKE_CURRENT_SOURCE_DIR}/run_and_show.sh)
cli_test(graph_writes_dot 0 "^wrote ${OUT}/fig3\\.dot$" "^digraph \"fig3_smc_leso: " "rankdir=LR"
         "\"ctrl\":\"out_u\":e -> \"mux\":\"in_u1\":w .headlabel=\"3\""
         -- ${SHOW} ${OUT}/fig3.dot ${CLI} graph ${DIAGRAMS}/fig3_smc_leso.yaml --out ${OUT}/fig3.dot)
find_program(DOT dot)
if(DOT)
  cli_test(graph_writes_svg 0 "^wrote ${OUT}/fig3\\.svg$" "^<svg " "class=\"node discrete\"" ">observer</text>"
           -- ${SHOW} ${OUT}/fig3.svg ${CLI} graph ${DIAGRAMS}/fig3_smc_leso.yaml --out ${OUT}/fig3.svg)
  cli_test(graph_writes_png_of_subsystems 0 "^wrote ${OUT}/channels\\.png$" "PNG"
           -- ${SHOW} ${OUT}/channels.png ${CLI} graph ${DIAGRAMS}/fig3_smc_leso_channels.yaml --out ${OUT}/channels.png)
endif()
cli_test(graph_without_dot_is_bad_input 2 "^error: Graphviz's dot is not installed \\(Debian: apt-get install graphviz\\)"
         -- env PATH=/nonexistent ${CLI} graph ${DIAGRAMS}/fig3_smc_leso.yaml --out ${OUT}/nodot.svg)
cli_test(graph_bad_diagram 2 "three_mistakes\\.yaml:3:16: error\\[unknown-block-type\\]"
         -- ${CLI} graph ${HERE}/three_mistakes.yaml --out ${OUT}/bad.svg)
cli_test(graph_bad_extension 2 "the picture must be \\.svg, \\.png or \\.dot, got '${OUT}/fig3\\.pdf'"
         -- ${CLI} graph ${DIAGRAMS}/fig3_smc_leso.yaml --out ${OUT}/fig3.pdf)
# Untrusted files and outputs that must not lie (README, "Trust and safety").
set(NO_WRITE ${CMAKE_CURRENT_SOURCE_DIR}/no_write.sh)
cli_test(run_to_a_full_disk_fails 1 "^error: could not write /dev/full: No space left on device$"
         -- ${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --out /dev/full)
add_test(NAME cli.run_to_a_full_standard_output_fails COMMAND bash -c
         "out=$(${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --out - --quiet 2>&1 > /dev/full); status=$?; echo \"$out\"; [ $status = 1 ] && grep -q '^error: could not write standard output: No space left on device$' <<<\"$out\"")
add_test(NAME cli.check_to_a_full_standard_output_fails COMMAND ${NO_WRITE} ${CLI} check ${DIAGRAMS}/mixed_rate_servo.yaml)
add_test(NAME cli.blocks_to_a_full_standard_output_fails COMMAND ${NO_WRITE} ${CLI} blocks gain)
add_test(NAME cli.stats_to_a_full_standard_output_fails
         COMMAND ${NO_WRITE} ${CLI} stats ${HERE}/stats_fixture.csv --signal a.y[0])
# A picture or a plot whose file is a link to /dev/full: a full disk.
file(CREATE_LINK /dev/full ${OUT}/full.dot SYMBOLIC)
file(CREATE_LINK /dev/full ${OUT}/full.png SYMBOLIC)
cli_test(graph_to_a_full_disk_fails 1 "^error: could not write ${OUT}/full\\.dot: No space left on device$"
         -- ${CLI} graph ${DIAGRAMS}/fig3_smc_leso.yaml --out ${OUT}/full.dot)
if(GNUPLOT)
  cli_test(plot_to_a_full_disk_fails 1 "^error: could not write ${OUT}/full\\.png: No space left on device$"
           -- ${CLI} plot ${HERE}/stats_fixture.csv --signal a.y --out ${OUT}/full.png)
endif()
# --out naming the diagram (or another input) is refused; the diagram stays.
configure_file(${DIAGRAMS}/mixed_rate_servo.yaml ${OUT}/own_output.yaml COPYONLY)
add_test(NAME cli.run_refuses_to_overwrite_its_diagram COMMAND bash -c
         "before=$(md5sum < ${OUT}/own_output.yaml); ${EXPECT} 1 \"could not write ${OUT}/own_output.yaml: it is one of the inputs\" -- ${CLI} run ${OUT}/own_output.yaml --out ${OUT}/own_output.yaml || exit 1; [ \"$(md5sum < ${OUT}/own_output.yaml)\" = \"$before\" ] || { echo 'the diagram changed'; exit 1; }")
cli_test(plot_refuses_to_overwrite_its_csv 1 "it is one of the inputs"
         -- ${CLI} plot ${HERE}/stats_fixture.csv --signal a.y --vs ${HERE}/stats_fixture.csv --out ${HERE}/stats_fixture.csv)
# Ctrl-C and SIGTERM: the row in progress is finished, the log ends with a
# line that says so, one line on stderr, exit 128 + the signal.
add_test(NAME cli.run_interrupted_by_sigint_leaves_a_whole_csv
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh INT 130 ${OUT}/interrupted_int.csv
                 -- ${CLI} run ${HERE}/long_run.yaml --out ${OUT}/interrupted_int.csv --quiet)
add_test(NAME cli.run_interrupted_by_sigterm_leaves_a_whole_csv
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh TERM 143 ${OUT}/interrupted_term.csv
                 -- ${CLI} run ${HERE}/long_run.yaml --out ${OUT}/interrupted_term.csv --quiet)
# Two writers of one log: the second is refused while the first runs.
add_test(NAME cli.a_second_writer_of_one_log_is_refused COMMAND bash -c
         "rm -f ${OUT}/shared.csv; ${CLI} run ${HERE}/long_run.yaml --out ${OUT}/shared.csv --quiet & pid=$!; for i in $(seq 100); do [ -s ${OUT}/shared.csv ] && break; sleep 0.1; done; ${EXPECT} 1 'could not write ${OUT}/shared.csv: another process is writing it' -- ${CLI} run ${HERE}/long_run.yaml --out ${OUT}/shared.csv --quiet; status=$?; kill -TERM $pid; wait $pid; exit $status")
# stats says when a log ended early or was cut, reads CRLF, names a
# directory as one.
cli_test(stats_says_the_run_stopped 0 "^note: .*stopped\\.csv ends with '# stopped: interrupted by SIGINT at t = 1 s': the statistics cover the run up to there$"
         "a\\.y\\[0\\] +2 +2 +1 +2\\.23607"
         -- ${CLI} stats ${HERE}/stopped.csv --signal a.y[0])
cli_test(stats_reads_crlf 0 "a\\.y\\[0\\] +3 +2 +0\\.816497"
         -- ${CLI} stats ${HERE}/hostile_columns.csv --signal a.y[0])
cli_test(stats_of_a_directory_says_so 2 "is a directory, not a file" -- ${CLI} stats ${HERE} --signal a.y[0])
add_test(NAME cli.stats_of_a_cut_log_says_so COMMAND bash -c
         "printf 't,a.y[0]\\n0,1\\n1,2\\n2,3.1' > ${OUT}/cut.csv; ${EXPECT} 0 'note: the last line of .*cut\\.csv has no line end' 'a\\.y\\[0\\] +2 +1\\.5 ' -- ${CLI} stats ${OUT}/cut.csv --signal a.y[0]")
# Text from a file never reaches a shell or gnuplot unquoted.
if(GNUPLOT)
  add_test(NAME cli.plot_runs_nothing_a_csv_names
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_hostile.sh ${CLI} ${HERE}/hostile_columns.csv)
endif()
if(DOT)
  configure_file(${HERE}/hostile_name.yaml ${OUT}/hostile_name.yaml COPYONLY)
  add_test(NAME cli.graph_runs_nothing_a_diagram_names COMMAND bash -c
           "cd ${OUT} && rm -f MARK* && ${CLI} graph hostile_name.yaml --out hostile_name.svg && ! ls MARK* 2>/dev/null && grep -q 'quote' hostile_name.svg")
endif()
# The same for sweeps, tunes and diagram tests, with real signals.
set(SIGNAL_STUDY ${CMAKE_CURRENT_SOURCE_DIR}/signal_study.sh)
add_test(NAME cli.sweep_interrupted_keeps_the_finished_runs
         COMMAND ${SIGNAL_STUDY} INT 130 3 "^sweep interrupted by SIGINT after [1-9][0-9]* of 40 runs; the finished ones are in "
                 ${OUT}/slow.summary.csv "^# stopped: interrupted by SIGINT after [1-9][0-9]* of 40 runs$"
                 -- ${CLI} sweep ${HERE}/slow.sweep.yaml --threads 1 --out ${OUT}/slow.summary.csv -q)
add_test(NAME cli.tune_interrupted_keeps_the_best_so_far
         COMMAND ${SIGNAL_STUDY} TERM 143 3 "^tune interrupted by SIGTERM after [0-9]+ of 50 cycles; the best values so far are in "
                 ${OUT}/slow_tune/slow.params.yaml "^# Interrupted by SIGTERM after [0-9]+ of 50"
                 -- ${CLI} tune ${HERE}/slow.tune.yaml --threads 1 --out-dir ${OUT}/slow_tune -q)
add_test(NAME cli.test_interrupted_writes_what_ran
         COMMAND ${SIGNAL_STUDY} INT 130 2 "^interrupted by SIGINT"
                 ${OUT}/slow.junit.xml "<testsuites"
                 -- ${CLI} test ${HERE}/slow_test --junit ${OUT}/slow.junit.xml)
set_tests_properties(cli.sweep_interrupted_keeps_the_finished_runs cli.tune_interrupted_keeps_the_best_so_far
                     cli.test_interrupted_writes_what_ran PROPERTIES TIMEOUT 60)
# A disk that fills in the middle of a run (a file size limit, as ulimit -f
# sets): exit 1 with "could not write", and the log ends on a whole row.
add_test(NAME cli.run_on_a_small_disk_keeps_whole_rows COMMAND bash -c
         "trap '' XFSZ; ulimit -f 200; rm -f ${OUT}/small_disk.csv; ${EXPECT} 1 '^error: could not write ${OUT}/small_disk\\.csv: File too large$' -- ${CLI} run ${HERE}/long_run.yaml --t-end 100 --out ${OUT}/small_disk.csv --quiet || exit 1; [ \"$(tail -c 1 ${OUT}/small_disk.csv | od -An -c | tr -d ' ')\" = '\\n' ] || { echo 'the log ends inside a row'; tail -c 100 ${OUT}/small_disk.csv; exit 1; }; ! awk -F, 'NR > 1 && NF != 3' ${OUT}/small_disk.csv | grep -q .")
add_test(NAME cli.sweep_on_a_small_disk_fails COMMAND bash -c
         "trap '' XFSZ; ulimit -f 1; ${EXPECT} 1 'could not write ${OUT}/small_disk\\.summary\\.csv: File too large' -- ${CLI} sweep ${STUDY}/monte_carlo.sweep.yaml --out ${OUT}/small_disk.summary.csv -q")
# One source per fact: the block reference (docs/blocks.md) is generated
# from the descriptors and the solver options' table, and kept current.
add_test(NAME cli.blocks_markdown_is_current COMMAND bash -c
         "diff <(${CLI} blocks --markdown) ${CMAKE_SOURCE_DIR}/docs/blocks.md > /dev/null || { echo 'docs/blocks.md is stale: run build/bin/blockflow blocks --markdown > docs/blocks.md'; exit 1; }")
cli_test(solvers_lists_the_options 0 "^ +rtol +variable step +number +- +1e-06 +> 0 +relative tolerance$" "^ +h +fixed step +number +s +0\\.001 "
         -- ${CLI} solvers)
cli_test(set_a_solver_option 0 "^t,ref_hold" -- ${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --out - --quiet
         --set solver.type=ode4 --set solver.h=1e-3)
cli_test(set_an_unknown_solver_option 2 "unknown solver option 'rtoll' \\(did you mean 'rtol'\\?\\); options: type, method"
         -- ${CLI} check ${DIAGRAMS}/mixed_rate_servo.yaml --set solver.rtoll=1)
cli_test(set_a_solver_option_out_of_range 2 "solver rtol: must be > 0, got -1"
         -- ${CLI} check ${DIAGRAMS}/mixed_rate_servo.yaml --set solver.rtol=-1)
# run --log chooses what is logged.
cli_test(run_log_chooses_the_signals 0 "^t,angle\\.y\\[0\\],law\\.y\\[0\\]$"
         -- ${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --out - --quiet --log angle.y --log law.y)
cli_test(run_log_of_an_unknown_port 2 "--log angle\\.z: error\\[unknown-port\\]: cannot log 'angle\\.z': block 'angle' \\(integrator\\) has no output 'z' \\(did you mean 'y'\\?\\)"
         -- ${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --out - --log angle.z)
# log: labels: name the channels in the CSV's first line; --log drops the others'.
cli_test(run_writes_the_labels_first 0 "^# labels: attitude\\.y\\[0\\]=roll,attitude\\.y\\[1\\]=pitch,attitude\\.y\\[2\\]=yaw,demand\\.y\\[0\\]=demand$"
         "^t,attitude\\.y\\[0\\],attitude\\.y\\[1\\],attitude\\.y\\[2\\],demand\\.y\\[0\\]$"
         -- ${CLI} run ${HERE}/labelled.yaml --out - --quiet)
cli_test(run_log_keeps_the_labels_of_what_it_logs 0 "^# labels: demand\\.y\\[0\\]=demand$"
         -- ${CLI} run ${HERE}/labelled.yaml --out - --quiet --log demand.y)
# stats --unit: the heads of the statistics say their unit.
cli_test(stats_unit_in_the_header 0 "^signal +samples +AME \\(deg\\) +STD \\(deg\\) +RMS \\(deg\\)$" "a\\.y\\[0\\] +3 +95\\.493"
         -- ${CLI} stats ${HERE}/stats_fixture.csv --signal a.y[0] --from 1 --to 3 --unit deg)
cli_test(stats_unit_in_the_csv_header 0 "^signal,samples,AME \\(deg\\),STD \\(deg\\),RMS \\(deg\\)$"
         -- ${CLI} stats ${HERE}/stats_fixture.csv --signal a.y[0] --unit deg --csv)
# A column that does not exist: those that do are listed.
cli_test(stats_lists_the_columns 2 "no column 'a\\.z'; the columns are: a\\.y\\[0\\], a\\.y\\[1\\]"
         -- ${CLI} stats ${HERE}/stats_fixture.csv --signal a.z)

# Solvers, zero crossings and the run's statistics (docs/solvers.md).
cli_test(solvers_lists_the_solvers 0 "^ +ode45 +variable +explicit +Dormand-Prince 5\\(4\\) +ARKODE ERKStep$"
         "^ +ode4 +fixed +explicit +classical Runge-Kutta" "^ +ode15s +variable +implicit +BDF" -- ${CLI} solvers)
cli_test(run_help_says_where_the_solvers_are 0 "blockflow solvers; set one with --set solver\\.type=ode45"
         -- ${CLI} run --help)
cli_test(run_events_writes_the_impacts 0 "wrote 12 events to .*ball\\.events\\.csv"
         "ode45: [0-9]+ steps, [0-9]+ rhs evaluations, 0 Jacobians, 13 restarts, [0-9]+ failed steps, 12 zero crossings"
         -- ${CLI} run ${CMAKE_SOURCE_DIR}/examples/bouncing_ball.yaml --out ${OUT}/ball.csv
            --events ${OUT}/ball.events.csv)
# The first impact at sqrt(2 h / g) = 1.42784312292708..., to 1e-12.
add_test(NAME cli.run_events_csv_has_the_first_impact COMMAND bash -c
         "${CLI} run ${CMAKE_SOURCE_DIR}/examples/bouncing_ball.yaml --quiet --out ${OUT}/ball2.csv --events ${OUT}/ball2.events.csv && head -1 ${OUT}/ball2.events.csv | grep -qx 't,block,function,direction' && sed -n 2p ${OUT}/ball2.events.csv | grep -Eq '^1\\.427843122927[0-9]*,vel,0,-1$'")
cli_test(run_stats_json 0 "^\\{\"diagram\": \"bouncing_ball\", \"t_end\": 12, \"solver\": \"ode45\", \"major_steps\": 1201, .*\"zero_crossings\": 12, "
         -- ${CLI} run ${CMAKE_SOURCE_DIR}/examples/bouncing_ball.yaml --out ${OUT}/ball3.csv --stats json)
add_test(NAME cli.run_stats_json_escapes_the_name COMMAND ${HERE}/json_stats.sh ${CLI} ${HERE} ${OUT})
cli_test(run_stats_json_needs_the_log_in_a_file 2 "--stats json writes to standard output, which --out - takes"
         -- ${CLI} run ${CMAKE_SOURCE_DIR}/examples/bouncing_ball.yaml --out - --stats json)
cli_test(run_stats_unknown_kind 2 "--stats" -- ${CLI} run ${CMAKE_SOURCE_DIR}/examples/bouncing_ball.yaml --stats xml)
# Figure 3 at rtol 1e-5: the sliding-mode sign flips, and the check says so.
cli_test(check_tolerance_finds_a_loose_run 0 "tolerance check: ran again with rtol = 1e-06, atol = 1e-09: the largest difference is"
         "warning: the result depends on the solver's tolerance"
         -- ${CLI} run ${DIAGRAMS}/fig3_smc_leso.yaml --out ${OUT}/fig3_loose.csv --set solver.rtol=1e-5 --check-tolerance)
cli_test(check_tolerance_passes_a_tight_run 0 "the result does not depend on the tolerance"
         -- ${CLI} run ${DIAGRAMS}/fig3_smc_leso.yaml --out ${OUT}/fig3_tight.csv --set solver.type=ode45
            --set solver.rtol=1e-8 --check-tolerance)
cli_test(set_solver_type_checked 2 "solver type: expected one of auto, ode45, ode23"
         -- ${CLI} run ${DIAGRAMS}/fig3_smc_leso.yaml --set solver.type=ode99)
cli_test(zeno_run_stops_naming_the_block 1 "in block 'vel': more than max_consecutive_crossings = 5 zero crossings in a row"
         "wrote [0-9]+ events"
         -- ${CLI} run ${CMAKE_SOURCE_DIR}/examples/bouncing_ball.yaml --t-end 20 --out ${OUT}/zeno.csv
            --events ${OUT}/zeno.events.csv --set solver.max_consecutive_crossings=5)

# A build without libmatio or libhdf5 refuses those logs before the run,
# naming the Debian package (docs/outputs.md).
if(NOT BLOCKFLOW_HAVE_MATIO)
  cli_test(run_mat_without_matio 2 "no MAT support: install Debian's libmatio-dev"
           -- ${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --out ${OUT}/no_matio.mat)
endif()
if(NOT BLOCKFLOW_HAVE_HDF5)
  cli_test(run_h5_without_hdf5 2 "no HDF5 support: install Debian's libhdf5-dev"
           -- ${CLI} run ${DIAGRAMS}/mixed_rate_servo.yaml --out ${OUT}/no_hdf5.h5)
endif()

# Compiled diagrams against the interpreter, in a cache of its own.
# MPI sweeps, where the build has the MPI module and mpirun is installed.
find_program(MPIRUN mpirun)
if(BLOCKFLOW_HAVE_MPI AND MPIRUN)
  add_test(NAME cli.mpi_studies COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_studies.sh ${CLI} ${CMAKE_SOURCE_DIR} ${OUT}/mpi_studies)
  set_tests_properties(cli.mpi_studies PROPERTIES TIMEOUT 300)
  # OpenMPI's components, unloaded by MPI_Finalize, leave allocations that
  # LeakSanitizer can neither name nor suppress: under the sanitizers this
  # test keeps every check of AddressSanitizer and UBSan but the leak check.
  if(BLOCKFLOW_SANITIZE)
    set_tests_properties(cli.mpi_studies PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0")
  endif()
endif()
add_test(NAME cli.sweep_merge COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_merge.sh ${CLI} ${CMAKE_SOURCE_DIR} ${OUT}/sweep_merge)
add_test(NAME cli.compiled COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compiled.sh ${CLI} ${CMAKE_SOURCE_DIR} ${OUT}/compiled)
