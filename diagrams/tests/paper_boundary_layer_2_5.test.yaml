file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "SMC-LESO (sat) on case 1 with b eta Ts / phi = 2.5 on roll: its chatter"
diagram: ../paper/case1_smc_leso.yaml
params: [../paper/smc_leso_sat.params.yaml, ../tuned/smc_leso_sat.params.yaml]
set: ["ctrl.phi=0.35949779296126672"]
expect:
  - metric: "ctrl.u[0]"
    of: chatter
    from: 5
    to: 10
    period: 0.02
    min: 4.199
    max: 5.132
  - metric: "ctrl.u[1]"
    of: chatter
    from: 5
    to: 10
    period: 0.02
    min: 4.33
    max: 5.292
  - metric: "ctrl.u[2]"
    of: chatter
    from: 5
    to: 10
    period: 0.02
    min: 1.474
    max: 1.801
