file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 1, SMC-LESO: the page's figures per axis"
diagram: ../paper/case1_smc_leso.yaml
params: [../tuned/smc_leso.params.yaml]
expect:
  # roll
  - metric: "plant.angles[0]"
    of: itae
    minus: "ref.y[0]"
    min: 0.2843
    max: 0.3019
  - settling_time: "plant.angles[0]"
    target: "57 deg"
    max: 1.292
  - overshoot: "plant.angles[0]"
    target: "57 deg"
    max_percent: 0.9061
  - metric: "plant.angles[0]"
    of: ame
    minus: "ref.y[0]"
    from: 5
    to: 10
    max: 7.306e-05
  - metric: "observer.z[2]"
    of: rms
    minus: "lumped.y[0]"
    from: 1
    to: 10
    min: 0.06798
    max: 0.07514
  # pitch
  - metric: "plant.angles[1]"
    of: itae
    minus: "ref.y[1]"
    min: 0.4538
    max: 0.4819
  - settling_time: "plant.angles[1]"
    target: "-86 deg"
    max: 1.465
  - overshoot: "plant.angles[1]"
    target: "-86 deg"
    max_percent: 0.6326
  - metric: "plant.angles[1]"
    of: ame
    minus: "ref.y[1]"
    from: 5
    to: 10
    max: 0.001092
  - metric: "observer.z[5]"
    of: rms
    minus: "lumped.y[1]"
    from: 1
    to: 10
    min: 0.06894
    max: 0.0762
  # yaw
  - metric: "plant.angles[2]"
    of: itae
    minus: "ref.y[2]"
    min: 0.8106
    max: 0.8607
  - settling_time: "plant.angles[2]"
    target: "115 deg"
    max: 1.611
  - overshoot: "plant.angles[2]"
    target: "115 deg"
    max_percent: 0.9705
  - metric: "plant.angles[2]"
    of: ame
    minus: "ref.y[2]"
    from: 5
    to: 10
    max: 0.003661
  - metric: "observer.z[8]"
    of: rms
    minus: "lumped.y[2]"
    from: 1
    to: 10
    min: 0.06688
    max: 0.07392
  - metric: "ctrl.u[0]"
    of: chatter
    period: 0.02
    min: 0.867
    max: 0.9583
  - metric: "ctrl.u[1]"
    of: chatter
    period: 0.02
    min: 0.9019
    max: 0.9968
  - metric: "ctrl.u[2]"
    of: chatter
    period: 0.02
    min: 1.377
    max: 1.522
