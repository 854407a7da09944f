file_format: 1
name: case3_smc_leso
description: >
  Case 3: piecewise references; on each axis a uniform random disturbance in [-dM, dM] rad/s^2, held at 50 Hz (dM = 0.3 here; the paper also runs dM = 3: --set dM=3). Controller: SMC-LESO.
  Gains: the starting values of docs/paper_blocks.md#starting-gains; the paper's runs use the
  tuned ones: blockflow run diagrams/paper/case3_smc_leso.yaml --params diagrams/tuned/smc_leso.params.yaml
t_end: 12
solver: {type: cvode, method: bdf, rtol: 1e-6, atol: 1e-8}

parameters:
  m: 1.923
  g: 9.8
  Ixx: 0.094
  Iyy: 0.094
  Izz: 0.086
  Ts: 0.02
  b: "= [1/Ixx, 1/Iyy, 1/Izz]"
  dM: 0.3          # rad/s^2
  deg: "= pi / 180"

blocks:
  ref:      {type: piecewise, points: [[0, 0, 0, 0], [1, "= 20 * deg", "= -20 * deg", "= 30 * deg"],
                                       [5, "= -20 * deg", "= 20 * deg", "= -30 * deg"],
                                       [9, "= 10 * deg", "= 0", "= 0"]]}
  ctrl:     {type: smc, width: 3, sample_time: "= Ts", k: 3, eta: 0.5, b: "= b"}
  observer: {type: leso, width: 3, omega_o: 40, b: "= b"}
  thrust:   {type: constant, value: "= m * g"}
  mux:      {type: mux, widths: [1, 3]}
  mixer:    {type: mixer, l: 0.2, kT: 2.5e-5, kM: 1.2e-6, omega_max: "1000 rad/s"}
  rotors:   {type: rotors, l: 0.2, kT: 2.5e-5, kM: 1.2e-6}
  plant:    {type: quadrotor_attitude, Ixx: "= Ixx", Iyy: "= Iyy", Izz: "= Izz"}
  noise:    {type: uniform_noise, width: 3, amplitude: "= dM", sample_time: 0.02, seed: 1}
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
  - noise.y    -> plant.d
  - plant.accel -> lumped.u0
  - rotors.tau -> b_tau.u
  - b_tau.y    -> lumped.u1

log: [plant.angles, ref.y, ctrl.u, rotors.tau, observer.z, lumped.y, noise.y]
