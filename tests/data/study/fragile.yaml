# A "fuse" x' = a x + 1 from x(0) = 0 overflows before t_end = 3 when
# a > 236 and the run fails; the cost itself only depends on the constant c.
file_format: 1
t_end: 3
solver: {type: ode4, h: 0.01}
blocks:
  one:  {type: constant}
  fuse: {type: gain, k: 0.5}
  sum:  {type: sum}
  x:    {type: integrator}
  c:    {type: constant, value: 0}
  want: {type: constant, value: 2}
  miss: {type: sum, signs: "+-"}
connections: [x.y -> fuse.u, fuse.y -> sum.u0, one.y -> sum.u1, sum.y -> x.u,
              c.y -> miss.u0, want.y -> miss.u1]
log: {signals: [x.y, miss.y], log_dt: 0.1}
