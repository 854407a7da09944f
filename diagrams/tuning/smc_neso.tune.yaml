file_format: 1
name: SMC-NESO on the paper's case 1 (steps of 57, -86 and 115 deg, wind gust)
diagram: ../paper/case1_smc_neso.yaml
t_end: 10
tune:
  ctrl.c: [0.5, 20]             # sliding surface slope, 1/s
  ctrl.kk: [0.5, 20]            # reaching gain, 1/s
  observer.beta1: [30, 960]     # NESO gains, around the paper's 120, 480, 2025
  observer.beta2: [120, 7680]
  observer.beta3: [500, 32400]
objective:
  - {itae: plant.angles, reference: ref.y, control: ctrl.u, w1: 1, w2: 0.01}
abc: {colony_size: 20, max_cycles: 30, seed: 1}
