# A log_dt of 1e-300 s: far below the tolerance at which hits merge, and
# 1e300 rows. Bad input, not a simulation failure blamed on a block.
file_format: 1
t_end: 1
blocks:
  one: {type: constant, value: 1}
  lag: {type: transfer_function, num: [1], den: [0.1, 1]}
connections: [one.y -> lag.u]
log: {signals: [lag.y], log_dt: 1e-300}
