# A grid sweep of the Figure 3 loop (README.md, "Tuning gains, and sweeps"):
# the sliding surface's slope against the observer's bandwidth, 3 x 4 runs.
file_format: 1
name: SMC-LESO, sliding slope against observer bandwidth
diagram: ../diagrams/fig3_smc_leso.yaml
grid:
  ctrl.k: [2, 3, 4]                           # a list of values
  observer.omega_o: {from: 20, to: 80, count: 4}   # or evenly spaced
noise: fixed                                  # the diagram's noise seeds in every run
metrics:                                      # measures, each a column of the summary
  - {name: itae, itae: plant.angles, reference: ref.y, control: ctrl.u, w1: 1, w2: 0.01}
  - {name: rms_roll_late, rms: "plant.angles[0]", minus: "ref.y[0]", from: 5}
