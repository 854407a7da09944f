# A subsystem that includes the diagram itself.
file_format: 1
name: servo_with_law
t_end: 3

parameters:
  J: 0.01
  c: 0.1

blocks:
  setpoint:   {type: step, time: 0.5, final: "30 deg"}
  ref_hold:   {type: zoh, sample_time: 0.05}
  angle_hold: {type: zoh, sample_time: "20 ms"}
  rate_hold:  {type: zoh, sample_time: "20 ms"}
  error:      {type: sum, signs: "+-"}
  pd:         {type: subsystem, file: 28_include_self.yaml, parameters: {kp: 0.8, kd: 0.12}}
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
  - error.y      -> pd.e
  - rate_hold.y  -> pd.w
  - pd.u         -> net_torque.u0
  - rate.y       -> friction.u
  - friction.y   -> net_torque.u1
  - net_torque.y -> inertia.u
  - inertia.y    -> rate.u
  - rate.y       -> angle.u

log: [angle.y, pd.u]
