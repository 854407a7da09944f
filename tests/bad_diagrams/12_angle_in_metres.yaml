# A length where an angle is expected: the initial roll angle is '3 m'.
file_format: 1
name: attitude
t_end: 5
solver: {type: cvode, method: bdf, rtol: 1e-6, atol: 1e-8}

parameters:
  Ixx: 0.094
  Iyy: 0.094
  Izz: 0.086
  Ts: 0.02
  b: "= [1/Ixx, 1/Iyy, 1/Izz]"

blocks:
  ref:      {type: step, width: 3, time: 0, final: ["10 deg", "-5 deg", "20 deg"]}
  ctrl:     {type: smc, width: 3, sample_time: "= Ts", k: 3, eta: 0.5, b: "= b"}
  plant:    {type: quadrotor_attitude, Ixx: "= Ixx", Iyy: "= Iyy", Izz: "= Izz",
            initial_angles: ["3 m", 0, 0]}
  observer: {type: leso, width: 3, omega_o: 40, b: "= b"}
  noise:    {type: band_limited_noise, width: 3, sample_time: 0.02, power: 1, seed: 1}
  wind:     {type: shaping_filter, width: 3, tau_s: 3.2, rho: 0.5}

connections:
  - ref.y        -> ctrl.r
  - ref.ydot     -> ctrl.rdot
  - ref.yddot    -> ctrl.rddot
  - observer.z   -> ctrl.z
  - ctrl.u       -> plant.tau
  - ctrl.u       -> observer.u
  - plant.angles -> observer.y
  - noise.y      -> wind.q
  - wind.d       -> plant.d

log: [plant.angles, ctrl.u]
