# Swap the controller of diagrams/fig3_smc_leso.yaml for LADRC without
# editing it:
#   blockflow run diagrams/fig3_smc_leso.yaml --params examples/ladrc_ctrl.params.yaml
# A block given with a `type` replaces the block of that id; the
# connections stay as they are.
blocks:
  ctrl: {type: ladrc, width: 3, sample_time: "= Ts", omega_c: 6, b: "= b"}
