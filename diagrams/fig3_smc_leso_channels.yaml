file_format: 1
name: fig3_smc_leso_channels
description: >
  The Figure 3 loop with SMC-LESO written once per axis: channel.yaml is
  used three times, for roll, pitch and yaw.
t_end: 10
solver: {type: cvode, method: bdf, rtol: 1e-6, atol: 1e-8}

parameters:
  m: 1.923
  g: 9.8
  Ixx: 0.094
  Iyy: 0.094
  Izz: 0.086

blocks:
  ref:      {type: step, width: 3, time: 0, initial: 0, final: ["57 deg", "-86 deg", "115 deg"]}
  refs:     {type: demux, widths: [1, 1, 1]}
  angles:   {type: demux, widths: [1, 1, 1]}
  torques:  {type: demux, widths: [1, 1, 1]}
  roll:     {type: subsystem, file: channel.yaml, parameters: {b: "= 1/Ixx", k: 3}}
  pitch:    {type: subsystem, file: channel.yaml, parameters: {b: "= 1/Iyy", k: 3}}
  yaw:      {type: subsystem, file: channel.yaml, parameters: {b: "= 1/Izz", k: 3}}
  thrust:   {type: constant, value: "= m * g"}
  mux:      {type: mux, widths: [1, 1, 1, 1]}
  mixer:    {type: mixer, l: 0.2, kT: 2.5e-5, kM: 1.2e-6, omega_max: "1000 rad/s"}
  rotors:   {type: rotors, l: 0.2, kT: 2.5e-5, kM: 1.2e-6}
  plant:    {type: quadrotor_attitude, Ixx: "= Ixx", Iyy: "= Iyy", Izz: "= Izz"}
  noise:    {type: band_limited_noise, width: 3, sample_time: 0.02, power: 1, seed: 1}
  wind:     {type: shaping_filter, width: 3, tau_s: 3.2, rho: 0.5}

connections:
  - ref.y        -> refs.u
  - refs.y0      -> roll.r
  - refs.y1      -> pitch.r
  - refs.y2      -> yaw.r
  - plant.angles -> angles.u
  - angles.y0    -> roll.y
  - angles.y1    -> pitch.y
  - angles.y2    -> yaw.y
  - rotors.tau   -> torques.u
  - torques.y0   -> roll.u_applied
  - torques.y1   -> pitch.u_applied
  - torques.y2   -> yaw.u_applied
  - thrust.y     -> mux.u0
  - roll.u       -> mux.u1
  - pitch.u      -> mux.u2
  - yaw.u        -> mux.u3
  - mux.y        -> mixer.U
  - mixer.omega  -> rotors.omega
  - rotors.tau   -> plant.tau
  - noise.y      -> wind.q
  - wind.d       -> plant.d

log: [plant.angles, roll.u, pitch.u, yaw.u]
