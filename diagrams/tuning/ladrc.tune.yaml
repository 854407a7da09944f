file_format: 1
name: LADRC on the paper's case 1 (steps of 57, -86 and 115 deg, wind gust)
diagram: ../paper/case1_ladrc.yaml
t_end: 10
tune:
  ctrl.omega_c: [1, 20]         # controller bandwidth, rad/s
  observer.omega_o: [10, 400]   # LESO bandwidth, rad/s
objective:
  - {itae: plant.angles, reference: ref.y, control: ctrl.u, w1: 1, w2: 0.01}
abc: {colony_size: 20, max_cycles: 30, seed: 1}
