file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "SMC-LESO (sat) on case 1 with b eta Ts / phi = 0.5 on roll: its chatter"
diagram: ../paper/case1_smc_leso.yaml
params: [../paper/smc_leso_sat.params.yaml, ../tuned/smc_leso_sat.params.yaml]
set: ["ctrl.phi=1.7974889648063335"]
expect:
  - metric: "ctrl.u[0]"
    of: chatter
    from: 5
    to: 10
    period: 0.02
    min: 0.005298
    max: 0.006476
  - metric: "ctrl.u[1]"
    of: chatter
    from: 5
    to: 10
    period: 0.02
    min: 0.005299
    max: 0.006476
  - metric: "ctrl.u[2]"
    of: chatter
    from: 5
    to: 10
    period: 0.02
    min: 0.004928
    max: 0.006023
