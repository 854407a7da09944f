# w^2 / (s^2 + 2 zeta w s + w^2), zeta = 0.3, w = 4, a step of 2 at t = 0.
file_format: 1
t_end: 6
solver: {rtol: 1e-10, atol: 1e-12}
blocks:
  u:   {type: step, time: 0, final: 2}
  sys: {type: transfer_function, num: [16], den: [1, 2.4, 16]}
connections: [u.y -> sys.u]
log: {signals: [sys.y], log_dt: 0.0005}
