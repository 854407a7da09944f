# A double integrator x'' = u + d under a 50 Hz PD law u = kp (r - x) - kd x',
# with band-limited noise as d: cheap enough to run hundreds of times.
file_format: 1
t_end: 3
solver: {type: ode4, h: 0.005}
blocks:
  ref:   {type: step, time: 0, final: 1}
  err:   {type: sum, signs: "+-"}
  p:     {type: gain, k: 2}
  d:     {type: gain, k: 1}
  law:   {type: sum, signs: "+-"}
  hold:  {type: zoh, sample_time: 0.02}
  noise: {type: band_limited_noise, seed: 4, power: 0.01}
  force: {type: sum}
  v:     {type: integrator}
  x:     {type: integrator}
connections:
  - ref.y -> err.u0
  - x.y -> err.u1
  - err.y -> p.u
  - v.y -> d.u
  - p.y -> law.u0
  - d.y -> law.u1
  - law.y -> hold.u
  - hold.y -> force.u0
  - noise.y -> force.u1
  - force.y -> v.u
  - v.y -> x.u
log: [x.y, hold.y, ref.y]
