# Simulations that fail. Each must stop with exit code 1 and a message that
# names the simulated time and the block, and keep its CSV: every row logged
# before the failure, then a final "# stopped: ..." line that says why.
# check_failed_run.sh checks all of it; the logging period of these
# diagrams is 20 ms (their only rate is 50 Hz).
set(CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check_failed_run.sh)

# failing_run(<diagram> <block> <t_min> <t_max> <reason>): the run of
# <diagram>.yaml fails in <block> at a time in [t_min, t_max], for a reason
# that matches the regular expression <reason>.
function(failing_run name block t_min t_max reason)
  add_test(NAME failing_run.${name}
           COMMAND ${CHECK} $<TARGET_FILE:blockflow> ${CMAKE_CURRENT_SOURCE_DIR}/${name}.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/${name}.csv ${block} 0.02 ${t_min} ${t_max}
                   ${reason})
  set_tests_properties(failing_run.${name} PROPERTIES TIMEOUT 120 LABELS failing_run)
endfunction()

# An unstable loop: the torque overflows to infinity after about 5.4 s.
failing_run(diverging_servo inertia 4 8 "output 'y\\[0\\]' is infinite")
# CVODE gives up (5 steps allowed) in the interval after the step at 0.5 s.
failing_run(solver_gives_up mode 0.5 0.52 "CVode failed \\(CV_TOO_MUCH_WORK\\)")
# 0/0 in a product block at exactly t = 0.5 s.
failing_run(nan_output average 0.5 0.5 "output 'y\\[0\\]' is NaN")
