file_format: 1
name: pid_msd
description: >
  A mass-spring-damper m x'' + c_damping x' + k x = u under a continuous PID
  (parallel form, filtered derivative on the measurement only: c_d = 0),
  following a unit step of the position reference. Linear: the closed loop
  is the transfer function of the PID and the plant (tests/diagrams/pid_msd_test.cc
  compares it with the closed form). pid_msd_saturated.yaml limits the force.
t_end: 5
log_dt: 0.01
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}

parameters:
  m: 1           # kg
  c_damping: 2   # N*s/m
  k: 5           # N/m

blocks:
  ref:      {type: constant, value: 1}   # the unit step, from t = 0
  pid:      {type: pid, P: 20, I: 30, D: 5, N: 50, b: 1, c: 0}
  force:    {type: sum, signs: "+--"}
  damping:  {type: gain, k: "= c_damping"}
  spring:   {type: gain, k: "= k"}
  mass:     {type: gain, k: "= 1/m"}
  velocity: {type: integrator}
  position: {type: integrator}

connections:
  - ref.y      -> pid.r
  - position.y -> pid.y
  - pid.u      -> force.u0
  - damping.y  -> force.u1
  - spring.y   -> force.u2
  - force.y    -> mass.u
  - mass.y     -> velocity.u
  - velocity.y -> position.u
  - velocity.y -> damping.u
  - position.y -> spring.u

log: [ref.y, position.y, pid.u]
