# SMC-LESO (sat): the smc law with the boundary layer, sat(s / phi) in place
# of the paper's sign(s) (docs/paper_blocks.md#smc). Not the paper's: the
# variant a practitioner tries first (docs/RESULTS.md). Apply it before the
# tuned gains:
#   blockflow run diagrams/paper/case1_smc_leso.yaml \
#     --params diagrams/paper/smc_leso_sat.params.yaml --params diagrams/tuned/smc_leso_sat.params.yaml
blocks:
  ctrl: {switching: sat}
