file_format: 1
name: exp2_smc_leso
description: >
  Experiment analogue 2: the three stages of the flight test. Roll works in [35, 55] s, yaw in [80, 88] s, pitch in [300, 340] s (a 20 deg command on that axis); step gusts of wind of 1.25 m/s on roll at 46 s, 2.75 m/s on yaw at 82 s and 3.5 m/s on pitch at 307 s (the paper's three wind speeds, mapped through the drag model), over the wind gust of eq. 2. Controller: SMC-LESO.
  Gains: the starting values of docs/paper_blocks.md#starting-gains; the paper's runs use the
  tuned ones: blockflow run diagrams/paper/exp2_smc_leso.yaml --params diagrams/tuned/smc_leso.params.yaml
t_end: 340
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
  v_roll: 1.25     # m/s, the gusts: the paper's three wind speeds, one a stage
  v_yaw: 2.75
  v_pitch: 3.5
  deg: "= pi / 180"

blocks:
  ref:      {type: piecewise, points: [[0, 0, 0, 0], [35, "= 20 * deg", 0, 0], [55, 0, 0, 0],
                                       [80, 0, 0, "= 20 * deg"], [88, 0, 0, 0],
                                       [300, 0, "= 20 * deg", 0]]}
  ctrl:     {type: smc, width: 3, sample_time: "= Ts", k: 3, eta: 0.5, b: "= b"}
  observer: {type: leso, width: 3, omega_o: 40, b: "= b"}
  thrust:   {type: constant, value: "= m * g"}
  mux:      {type: mux, widths: [1, 3]}
  mixer:    {type: mixer, l: 0.2, kT: 2.5e-5, kM: 1.2e-6, omega_max: "1000 rad/s"}
  rotors:   {type: rotors, l: 0.2, kT: 2.5e-5, kM: 1.2e-6}
  plant:    {type: quadrotor_attitude, Ixx: "= Ixx", Iyy: "= Iyy", Izz: "= Izz"}
  noise:    {type: band_limited_noise, width: 3, sample_time: 0.02, power: 1, seed: 1}
  wind:     {type: shaping_filter, width: 3, tau_s: 3.2, rho: 0.5}
  gusts:    {type: step, width: 3, time: [46, 307, 82], initial: 0, final: "= [drag * v_roll^2 / Ixx, drag * v_pitch^2 / Iyy, drag * v_yaw^2 / Izz]"}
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
  - gusts.y    -> disturbance.u1
  - disturbance.y -> plant.d
  - plant.accel -> lumped.u0
  - rotors.tau -> b_tau.u
  - b_tau.y    -> lumped.u1

log: [plant.angles, ref.y, ctrl.u, rotors.tau, observer.z, lumped.y, disturbance.y, mixer.omega]
