file_format: 1
name: case2_smc_neso
description: >
  Case 2: sine references on all three axes, no wind; the plant's true inertia is I * inertia_scale (the Monte Carlo of case2_*.sweep.yaml draws 1 + U[0, 0.25] per axis) while the laws keep the nominal b. Controller: SMC-NESO.
  Gains: the starting values of docs/paper_blocks.md#starting-gains; the paper's runs use the
  tuned ones: blockflow run diagrams/paper/case2_smc_neso.yaml --params diagrams/tuned/smc_neso.params.yaml
t_end: 10
solver: {type: ode45, rtol: 1e-6, atol: 1e-8}

parameters:
  m: 1.923
  g: 9.8
  Ixx: 0.094
  Iyy: 0.094
  Izz: 0.086
  Ts: 0.02
  b: "= [1/Ixx, 1/Iyy, 1/Izz]"

blocks:
  ref:      {type: sine, width: 3, amplitude: ["30 deg", "30 deg", "45 deg"], frequency: [0.2, 0.25, 0.1]}
  ctrl:     {type: smc_neso, width: 3, sample_time: "= Ts", c: 3, kk: 3, b: "= b"}
  observer: {type: neso, width: 3, beta1: 120, beta2: 480, beta3: 2025, alpha1: 0.5, alpha2: 0.25, delta: 0.01, b0: "= b"}
  thrust:   {type: constant, value: "= m * g"}
  mux:      {type: mux, widths: [1, 3]}
  mixer:    {type: mixer, l: 0.2, kT: 2.5e-5, kM: 1.2e-6, omega_max: "1000 rad/s"}
  rotors:   {type: rotors, l: 0.2, kT: 2.5e-5, kM: 1.2e-6}
  plant:    {type: quadrotor_attitude, Ixx: "= Ixx", Iyy: "= Iyy", Izz: "= Izz"}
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

  - plant.accel -> lumped.u0
  - rotors.tau -> b_tau.u
  - b_tau.y    -> lumped.u1

log: [plant.angles, ref.y, ctrl.u, rotors.tau, observer.z, lumped.y, mixer.omega]
