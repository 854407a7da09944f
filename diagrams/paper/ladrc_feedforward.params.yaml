# LADRC (feedforward): the ladrc law with the reference's rate and
# acceleration fed forward, u0 = omega_c^2 (r - z1) + 2 omega_c (rdot - z2) + rddot
# (docs/paper_blocks.md#ladrc). Not the paper's law: it shows that LADRC's lag
# on a moving reference is structural to the paper's (docs/RESULTS.md, Case 2).
#   blockflow run diagrams/paper/case2_ladrc.yaml \
#     --params diagrams/paper/ladrc_feedforward.params.yaml --params diagrams/tuned/ladrc.params.yaml
blocks:
  ctrl: {feedforward: reference}
