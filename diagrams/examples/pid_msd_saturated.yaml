file_format: 1
name: pid_msd_saturated
description: >
  pid_msd.yaml with the force limited to 8 N (the step asks for 20 N at
  first) and clamping anti-windup: the integrator stops while the force is
  at its limit and the error pushes it further (back_calculation: Kb = 5
  bleeds it instead). With anti_windup: none
  (--set pid.anti_windup=none) the integrator winds up during the rise and
  the position overshoots far more (tests/diagrams/pid_msd_test.cc).
t_end: 5
log_dt: 0.01
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}

parameters:
  m: 1           # kg
  c_damping: 2   # N*s/m
  k: 5           # N/m

blocks:
  ref:      {type: constant, value: 1}   # the unit step, from t = 0
  pid:      {type: pid, P: 20, I: 30, D: 5, N: 50, b: 1, c: 0,
             lower: -8, upper: 8, anti_windup: clamping, Kb: 5}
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
