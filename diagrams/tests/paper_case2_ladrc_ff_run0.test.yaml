file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 2, LADRC (feedforward), Monte Carlo run 0 (the run the page plots): RMS tracking error, RMS torque and chatter per axis"
diagram: ../paper/case2_ladrc.yaml
params: [../paper/ladrc_feedforward.params.yaml, ../tuned/ladrc.params.yaml]
set: ["plant.inertia_scale=[1.1291094740685401, 1.0153063108515501, 1.2460267605067581]"]
expect:
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    min: 0.00514
    max: 0.005458
  - metric: "ctrl.u[0]"
    of: rms
    min: 0.08762
    max: 0.09304
  - metric: "ctrl.u[0]"
    of: chatter
    period: 0.02
    min: 0.00291
    max: 0.003216
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    min: 0.006907
    max: 0.007334
  - metric: "ctrl.u[1]"
    of: rms
    min: 0.1141
    max: 0.1211
  - metric: "ctrl.u[1]"
    of: chatter
    period: 0.02
    min: 0.004326
    max: 0.004782
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    min: 0.004018
    max: 0.004267
  - metric: "ctrl.u[2]"
    of: rms
    min: 0.05506
    max: 0.05847
  - metric: "ctrl.u[2]"
    of: chatter
    period: 0.02
    min: 0.001497
    max: 0.001654
