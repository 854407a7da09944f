file_format: 1
name: SMC-LESO on the paper's case 1 (steps of 57, -86 and 115 deg, wind gust)
diagram: ../paper/case1_smc_leso.yaml
t_end: 10
tune:
  ctrl.k: [0.5, 20]             # sliding surface slope, 1/s
  ctrl.eta: [0.05, 10]          # switching gain, N*m
  observer.omega_o: [10, 400]   # LESO bandwidth, rad/s
objective:                      # the paper's eq. 29 on all three axes
  - {itae: plant.angles, reference: ref.y, control: ctrl.u, w1: 1, w2: 0.01}
abc: {colony_size: 20, max_cycles: 30, seed: 1}
