file_format: 1
name: exp1_ladrc
description: >
  Experiment analogue 1 (Table 2): a 60 deg roll step at t = 0 in a steady 2.75 m/s wind on the roll axis (through the drag model) and the wind gust of eq. 2, pitch and yaw held at 0, over 20 s. Controller: LADRC.
  Gains: the starting values of docs/paper_blocks.md#starting-gains; the paper's runs use the
  tuned ones: blockflow run diagrams/paper/exp1_ladrc.yaml --params diagrams/tuned/ladrc.params.yaml
t_end: 20
solver: {type: ode45, rtol: 1e-6, atol: 1e-8}

parameters:
  m: 1.923
  g: 9.8
  Ixx: 0.094
  Iyy: 0.094
  Izz: 0.086
  Ts: 0.02
  b: "= [1/Ixx, 1/Iyy, 1/Izz]"
  # Wind through a drag model (docs/RESULTS.md, the experiments; our choice):
  # the drag F = rho_air CdA v^2 / 2 acts at h_cp above the centre of mass,
  # so a wind v gives the angular acceleration F h_cp / I on the axis it tilts.
  rho_air: 1.225   # kg/m^3
  CdA: 0.1         # m^2, the frame's drag area
  h_cp: 0.05       # m, centre of pressure above the centre of mass
  drag: "= rho_air * CdA * h_cp / 2"
  v_wind: 2.75     # m/s, the paper's Table 2 wind, on roll

blocks:
  ref:      {type: step, width: 3, time: 0, initial: 0, final: ["60 deg", 0, 0]}
  ctrl:     {type: ladrc, width: 3, sample_time: "= Ts", omega_c: 6, b: "= b"}
  observer: {type: leso, width: 3, omega_o: 40, b: "= b"}
  thrust:   {type: constant, value: "= m * g"}
  mux:      {type: mux, widths: [1, 3]}
  mixer:    {type: mixer, l: 0.2, kT: 2.5e-5, kM: 1.2e-6, omega_max: "1000 rad/s"}
  rotors:   {type: rotors, l: 0.2, kT: 2.5e-5, kM: 1.2e-6}
  plant:    {type: quadrotor_attitude, Ixx: "= Ixx", Iyy: "= Iyy", Izz: "= Izz"}
  noise:    {type: band_limited_noise, width: 3, sample_time: 0.02, power: 1, seed: 1}
  wind:     {type: shaping_filter, width: 3, tau_s: 3.2, rho: 0.5}
  steady:   {type: constant, value: ["= drag * v_wind^2 / Ixx", 0, 0]}
  disturbance: {type: sum, width: 3, signs: "++"}
  # The true lumped disturbance the observer's z3 estimates:
  # f = accel - b * tau (tau the torque applied), per axis.
  b_tau:    {type: gain, width: 3, k: "= b"}
  lumped:   {type: sum, width: 3, signs: "+-"}

connections:
  - ref.y      -> ctrl.r
  - ref.ydot   -> ctrl.rdot
  - ref.yddot  -> ctrl.rddot
  - observer.z -> ctrl.z
  - thrust.y   -> mux.u0
  - ctrl.u     -> mux.u1
  - mux.y      -> mixer.U
  - mixer.omega -> rotors.omega
  - rotors.tau -> plant.tau
  - rotors.tau -> observer.u
  - plant.angles -> observer.y
  - noise.y    -> wind.q
  - wind.d     -> disturbance.u0
  - steady.y   -> disturbance.u1
  - disturbance.y -> plant.d
  - plant.accel -> lumped.u0
  - rotors.tau -> b_tau.u
  - b_tau.y    -> lumped.u1

log: [plant.angles, ref.y, ctrl.u, rotors.tau, observer.z, lumped.y, disturbance.y, mixer.omega]
