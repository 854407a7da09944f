# A first-order lag x' = k (1 - x), with a test-only block (test_interrupt,
# registered by tests/engine/study_test.cc) that asks the program to stop, as
# Ctrl-C does, at the start of one run.
file_format: 1
t_end: 1
solver: {type: ode4, h: 0.01}
blocks:
  one:  {type: constant, value: 1}
  err:  {type: sum, signs: "+-"}
  k:    {type: gain, k: 2}
  x:    {type: integrator}
  stop: {type: test_interrupt, sample_time: 0.1}
connections: [one.y -> err.u0, x.y -> err.u1, err.y -> k.u, k.y -> x.u]
log: [x.y]
