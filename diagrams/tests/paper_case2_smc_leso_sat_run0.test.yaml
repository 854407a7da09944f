file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 2, SMC-LESO (sat), Monte Carlo run 0 (the run the page plots): RMS tracking error, RMS torque and chatter per axis"
diagram: ../paper/case2_smc_leso.yaml
params: [../paper/smc_leso_sat.params.yaml, ../tuned/smc_leso_sat.params.yaml]
set: ["plant.inertia_scale=[1.1291094740685401, 1.0153063108515501, 1.2460267605067581]"]
expect:
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    min: 0.001118
    max: 0.001187
  - metric: "ctrl.u[0]"
    of: rms
    min: 0.1235
    max: 0.1311
  - metric: "ctrl.u[0]"
    of: chatter
    period: 0.02
    min: 0.005414
    max: 0.005984
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    min: 0.003799
    max: 0.004034
  - metric: "ctrl.u[1]"
    of: rms
    min: 0.2188
    max: 0.2323
  - metric: "ctrl.u[1]"
    of: chatter
    period: 0.02
    min: 0.007614
    max: 0.008416
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    min: 0.001346
    max: 0.00143
  - metric: "ctrl.u[2]"
    of: rms
    min: 0.1002
    max: 0.1064
  - metric: "ctrl.u[2]"
    of: chatter
    period: 0.02
    min: 0.003497
    max: 0.003865
