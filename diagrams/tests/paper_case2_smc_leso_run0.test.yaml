file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 2, SMC-LESO, Monte Carlo run 0 (the run the page plots): RMS tracking error, RMS torque and chatter per axis"
diagram: ../paper/case2_smc_leso.yaml
params: [../tuned/smc_leso.params.yaml]
set: ["plant.inertia_scale=[1.1291094740685401, 1.0153063108515501, 1.2460267605067581]"]
expect:
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    min: 0.003324
    max: 0.00353
  - metric: "ctrl.u[0]"
    of: rms
    min: 0.7814
    max: 0.8297
  - metric: "ctrl.u[0]"
    of: chatter
    period: 0.02
    min: 1.02
    max: 1.127
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    min: 0.008947
    max: 0.009501
  - metric: "ctrl.u[1]"
    of: rms
    min: 0.8005
    max: 0.8501
  - metric: "ctrl.u[1]"
    of: chatter
    period: 0.02
    min: 0.8988
    max: 0.9934
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    min: 0.00896
    max: 0.009514
  - metric: "ctrl.u[2]"
    of: rms
    min: 0.7963
    max: 0.8456
  - metric: "ctrl.u[2]"
    of: chatter
    period: 0.02
    min: 1.532
    max: 1.694
