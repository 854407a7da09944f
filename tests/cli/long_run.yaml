# A run long enough to interrupt: a lag integrated by ode4 at 10 us, logged
# at every 1 ms step, for 10^4 s (about 10^9 derivative evaluations).
file_format: 1
name: long_run
t_end: 10000
solver: {type: ode4, h: 1e-5}
blocks:
  one:  {type: constant, value: 1}
  lag:  {type: transfer_function, num: [1], den: [0.1, 1]}
  hold: {type: zoh, sample_time: 1e-3}
connections:
  - one.y -> lag.u
  - lag.y -> hold.u
log: [lag.y, hold.y]
