# Adds the tracking error and the paper's ITAE (eq. 29 with w1 = 1, w2 = 0)
# to any of the Figure 3 diagrams, and logs them:
#   blockflow run diagrams/fig3_smc_leso.yaml --params examples/itae.params.yaml
# New blocks (with a type) are added; connections are appended; log
# replaces the diagram's.
blocks:
  error: {type: sum, width: 3, signs: "+-"}
  cost:  {type: itae, width: 3}
connections:
  - plant.angles -> error.u0
  - ref.y        -> error.u1
  - error.y      -> cost.e
log: [plant.angles, ctrl.u, observer.z, wind.d, error.y, cost.per_channel]
