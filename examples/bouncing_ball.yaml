# A ball dropped from 10 m onto a floor, restitution 0.8 (Simulink's
# bouncing ball): the velocity integrator is reset to -0.8 v when the
# position falls through 0, at the exact time of the impact (a located
# zero crossing, docs/semantics.md). The impacts come ever closer and
# accumulate at t = 12.85 s (a Zeno model): run it to t_end = 12.
#   blockflow run examples/bouncing_ball.yaml --events out/ball.events.csv
file_format: 1
name: bouncing_ball
t_end: 12
log_dt: 0.01
solver: {type: ode45, rtol: 1e-10, atol: 1e-12}
blocks:
  gravity: {type: constant, value: -9.81}
  vel: {type: integrator, initial: 0, reset: falling, initial_source: external}
  pos: {type: integrator, initial: 10}
  bounce: {type: gain, k: -0.8}
connections:
  - gravity.y -> vel.u
  - vel.y -> pos.u
  - pos.y -> vel.reset
  - vel.y -> bounce.u
  - bounce.y -> vel.x0
log:
  signals: [pos.y, vel.y]
  labels: {pos.y: [height], vel.y: [speed]}
