file_format: 1
name: case3_smc_neso
description: >
  Case 3: piecewise references; on each axis a random disturbance of mean 0 and variance (dM / 3)^2
  (0.01 at dM = 0.3, the paper's covariance), band-limited to {corner} Hz and clipped to [-dM, dM]
  (dM = 0.3 here; the paper also runs dM = 3: --set dM=3). --set white=1 gives the other reading:
  uniform white noise in [-dM, dM] redrawn every 20 ms (variance dM^2 / 3). Controller: SMC-NESO.
  Gains: the starting values of docs/paper_blocks.md#starting-gains; the paper's runs use the
  tuned ones: blockflow run diagrams/paper/case3_smc_neso.yaml --params diagrams/tuned/smc_neso.params.yaml
t_end: 12
solver: {type: ode45, rtol: 1e-6, atol: 1e-8}

parameters:
  m: 1.923
  g: 9.8
  Ixx: 0.094
  Iyy: 0.094
  Izz: 0.086
  Ts: 0.02
  b: "= [1/Ixx, 1/Iyy, 1/Izz]"
  dM: 0.3          # rad/s^2, the disturbance's bound
  white: 0         # 0: band-limited (the paper's covariance), 1: uniform white at 50 Hz
  deg: "= pi / 180"
  # The band-limited reading (docs/RESULTS.md, case 3): Gaussian draws every
  # Tn through a first-order low-pass of time constant tau_d (unit gain), so
  # the stationary variance of its output, sampled and held, is
  # power / Tn * (1 - a) / (1 + a) with a = exp(-Tn / tau_d); power is chosen
  # to make that (dM / 3)^2.
  Tn: 0.02
  corner: 2        # Hz
  tau_d: "= 1 / (2 * pi * corner)"
  a_d: "= exp(-Tn / tau_d)"
  power_d: "= Tn * (dM / 3)^2 * (1 + a_d) / (1 - a_d)"

blocks:
  ref:      {type: piecewise, points: [[0, 0, 0, 0], [1, "= 20 * deg", "= -20 * deg", "= 30 * deg"],
                                       [5, "= -20 * deg", "= 20 * deg", "= -30 * deg"],
                                       [9, "= 10 * deg", "= 0", "= 0"]]}
  ctrl:     {type: smc_neso, width: 3, sample_time: "= Ts", c: 3, kk: 3, b: "= b"}
  observer: {type: neso, width: 3, beta1: 120, beta2: 480, beta3: 2025, alpha1: 0.5, alpha2: 0.25, delta: 0.01, b0: "= b"}
  thrust:   {type: constant, value: "= m * g"}
  mux:      {type: mux, widths: [1, 3]}
  mixer:    {type: mixer, l: 0.2, kT: 2.5e-5, kM: 1.2e-6, omega_max: "1000 rad/s"}
  rotors:   {type: rotors, l: 0.2, kT: 2.5e-5, kM: 1.2e-6}
  plant:    {type: quadrotor_attitude, Ixx: "= Ixx", Iyy: "= Iyy", Izz: "= Izz"}
  # band-limited: Gaussian draws -> low-pass (d' = (q - d) / tau_d) -> clip
  draws:    {type: band_limited_noise, width: 3, sample_time: "= Tn", power: "= power_d", seed: 1}
  lowpass:  {type: shaping_filter, width: 3, tau_s: "= tau_d", rho: "= 1 / tau_d"}
  clip:     {type: saturation, width: 3, lower: "= -dM", upper: "= dM"}
  # white: uniform in [-dM, dM], held at 50 Hz
  uniform:  {type: uniform_noise, width: 3, amplitude: "= dM", sample_time: 0.02, seed: 1}
  pick_band:  {type: gain, width: 3, k: "= 1 - white"}
  pick_white: {type: gain, width: 3, k: "= white"}
  noise:    {type: sum, width: 3, signs: "++"}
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
  - draws.y    -> lowpass.q
  - lowpass.d  -> clip.u
  - clip.y     -> pick_band.u
  - uniform.y  -> pick_white.u
  - pick_band.y  -> noise.u0
  - pick_white.y -> noise.u1
  - noise.y    -> plant.d
  - plant.accel -> lumped.u0
  - rotors.tau -> b_tau.u
  - b_tau.y    -> lumped.u1

log: [plant.angles, ref.y, ctrl.u, rotors.tau, observer.z, lumped.y, noise.y, mixer.omega]
