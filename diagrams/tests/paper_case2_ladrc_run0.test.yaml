file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 2, LADRC, Monte Carlo run 0 (the run the page plots): RMS tracking error, RMS torque and chatter per axis"
diagram: ../paper/case2_ladrc.yaml
params: [../tuned/ladrc.params.yaml]
set: ["plant.inertia_scale=[1.1291094740685401, 1.0153063108515501, 1.2460267605067581]"]
expect:
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    min: 0.1264
    max: 0.1342
  - metric: "ctrl.u[0]"
    of: rms
    min: 0.06289
    max: 0.06678
  - metric: "ctrl.u[0]"
    of: chatter
    period: 0.02
    min: 0.001921
    max: 0.002123
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    min: 0.1555
    max: 0.1651
  - metric: "ctrl.u[1]"
    of: rms
    min: 0.08446
    max: 0.08969
  - metric: "ctrl.u[1]"
    of: chatter
    period: 0.02
    min: 0.002886
    max: 0.003189
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    min: 0.09687
    max: 0.1029
  - metric: "ctrl.u[2]"
    of: rms
    min: 0.03176
    max: 0.03373
  - metric: "ctrl.u[2]"
    of: chatter
    period: 0.02
    min: 0.0007979
    max: 0.0008819
