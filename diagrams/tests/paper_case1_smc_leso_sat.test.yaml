file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 1, SMC-LESO (sat): the page's figures per axis"
diagram: ../paper/case1_smc_leso.yaml
params: [../paper/smc_leso_sat.params.yaml, ../tuned/smc_leso_sat.params.yaml]
expect:
  # roll
  - metric: "plant.angles[0]"
    of: itae
    minus: "ref.y[0]"
    min: 0.03815
    max: 0.04051
  - settling_time: "plant.angles[0]"
    target: "57 deg"
    max: 0.5521
  - overshoot: "plant.angles[0]"
    target: "57 deg"
    max_percent: 1.878
  - metric: "plant.angles[0]"
    of: ame
    minus: "ref.y[0]"
    from: 5
    to: 10
    max: 4.849e-06
  - metric: "observer.z[2]"
    of: rms
    minus: "lumped.y[0]"
    from: 1
    to: 10
    min: 0.0252
    max: 0.02785
  # pitch
  - metric: "plant.angles[1]"
    of: itae
    minus: "ref.y[1]"
    min: 0.1624
    max: 0.1724
  - settling_time: "plant.angles[1]"
    target: "-86 deg"
    max: 0.8017
  - overshoot: "plant.angles[1]"
    target: "-86 deg"
    max_percent: 0.06419
  - metric: "plant.angles[1]"
    of: ame
    minus: "ref.y[1]"
    from: 5
    to: 10
    max: 3.404e-06
  - metric: "observer.z[5]"
    of: rms
    minus: "lumped.y[1]"
    from: 1
    to: 10
    min: 0.02516
    max: 0.02781
  # yaw
  - metric: "plant.angles[2]"
    of: itae
    minus: "ref.y[2]"
    min: 0.1607
    max: 0.1706
  - settling_time: "plant.angles[2]"
    target: "115 deg"
    max: 0.7088
  - overshoot: "plant.angles[2]"
    target: "115 deg"
    max_percent: 0.05847
  - metric: "plant.angles[2]"
    of: ame
    minus: "ref.y[2]"
    from: 5
    to: 10
    max: 9.416e-06
  - metric: "observer.z[8]"
    of: rms
    minus: "lumped.y[2]"
    from: 1
    to: 10
    min: 0.02394
    max: 0.02646
  - metric: "ctrl.u[0]"
    of: chatter
    period: 0.02
    min: 0.02423
    max: 0.02678
  - metric: "ctrl.u[1]"
    of: chatter
    period: 0.02
    min: 0.02205
    max: 0.02437
  - metric: "ctrl.u[2]"
    of: chatter
    period: 0.02
    min: 0.02434
    max: 0.0269
