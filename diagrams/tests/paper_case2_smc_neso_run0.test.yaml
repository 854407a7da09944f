file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 2, SMC-NESO, Monte Carlo run 0 (the run the page plots): RMS tracking error, RMS torque and chatter per axis"
diagram: ../paper/case2_smc_neso.yaml
params: [../tuned/smc_neso.params.yaml]
set: ["plant.inertia_scale=[1.1291094740685401, 1.0153063108515501, 1.2460267605067581]"]
expect:
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    min: 0.005126
    max: 0.005443
  - metric: "ctrl.u[0]"
    of: rms
    min: 0.08809
    max: 0.09354
  - metric: "ctrl.u[0]"
    of: chatter
    period: 0.02
    min: 0.003544
    max: 0.003917
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    min: 0.006801
    max: 0.007222
  - metric: "ctrl.u[1]"
    of: rms
    min: 0.1137
    max: 0.1207
  - metric: "ctrl.u[1]"
    of: chatter
    period: 0.02
    min: 0.004615
    max: 0.0051
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    min: 0.003977
    max: 0.004223
  - metric: "ctrl.u[2]"
    of: rms
    min: 0.05564
    max: 0.05908
  - metric: "ctrl.u[2]"
    of: chatter
    period: 0.02
    min: 0.001811
    max: 0.002002
