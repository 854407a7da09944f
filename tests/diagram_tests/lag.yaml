# y' = (u - y) / tau with tau = 0.5, a unit step at t = 0: y = 1 - exp(-t / tau).
file_format: 1
t_end: 5
solver: {rtol: 1e-10, atol: 1e-12}
blocks:
  u:   {type: step, time: 0, final: 1}
  lag: {type: transfer_function, num: [1], den: [0.5, 1]}
connections: [u.y -> lag.u]
log: {signals: [lag.y, u.y], log_dt: 0.001}
