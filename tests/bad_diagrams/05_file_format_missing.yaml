# No file_format line: the error cites the diagram (its first key).
name: servo
t_end: 3
solver: {type: cvode, method: bdf, rtol: 1e-6, atol: 1e-8}

parameters:
  J: 0.01        # kg*m^2
  c: 0.1         # N*m*s/rad
  kp: 0.8        # N*m/rad
  kd: 0.12       # N*m*s/rad

blocks:
  setpoint:   {type: step, time: 0.5, final: "30 deg"}
  ref_hold:   {type: zoh, sample_time: 0.05}          # 20 Hz
  angle_hold: {type: zoh, sample_time: "20 ms"}       # 50 Hz
  rate_hold:  {type: zoh, sample_time: "20 ms"}
  error:      {type: sum, signs: "+-"}
  p:          {type: gain, k: "= kp"}
  d:          {type: gain, k: "= kd"}
  law:        {type: sum, signs: "+-"}
  net_torque: {type: sum, signs: "+-"}
  friction:   {type: gain, k: "= c"}
  inertia:    {type: gain, k: "= 1/J"}
  rate:       {type: integrator}
  angle:      {type: integrator}

connections:
  - setpoint.y   -> ref_hold.u
  - ref_hold.y   -> error.u0
  - angle.y      -> angle_hold.u
  - angle_hold.y -> error.u1
  - rate.y       -> rate_hold.u
  - error.y      -> p.u
  - rate_hold.y  -> d.u
  - p.y          -> law.u0
  - d.y          -> law.u1
  - law.y        -> net_torque.u0
  - rate.y       -> friction.u
  - friction.y   -> net_torque.u1
  - net_torque.y -> inertia.u
  - inertia.y    -> rate.u
  - rate.y       -> angle.u

log: [ref_hold.y, angle.y, law.y]
