file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 1, LADRC: the page's figures per axis"
diagram: ../paper/case1_ladrc.yaml
params: [../tuned/ladrc.params.yaml]
expect:
  # roll
  - metric: "plant.angles[0]"
    of: itae
    minus: "ref.y[0]"
    min: 0.08919
    max: 0.09471
  - settling_time: "plant.angles[0]"
    target: "57 deg"
    max: 0.7883
  - overshoot: "plant.angles[0]"
    target: "57 deg"
    max_percent: 0.1054
  - metric: "plant.angles[0]"
    of: ame
    minus: "ref.y[0]"
    from: 5
    to: 10
    max: 3.132e-05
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
    min: 0.2091
    max: 0.222
  - settling_time: "plant.angles[1]"
    target: "-86 deg"
    max: 1.096
  - overshoot: "plant.angles[1]"
    target: "-86 deg"
    max_percent: 0.08359
  - metric: "plant.angles[1]"
    of: ame
    minus: "ref.y[1]"
    from: 5
    to: 10
    max: 1.118e-06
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
    min: 0.1793
    max: 0.1904
  - settling_time: "plant.angles[2]"
    target: "115 deg"
    max: 0.9609
  - overshoot: "plant.angles[2]"
    target: "115 deg"
    max_percent: 0.0768
  - metric: "plant.angles[2]"
    of: ame
    minus: "ref.y[2]"
    from: 5
    to: 10
    max: 3.748e-05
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
    min: 0.01554
    max: 0.01718
  - metric: "ctrl.u[1]"
    of: chatter
    period: 0.02
    min: 0.0196
    max: 0.02167
  - metric: "ctrl.u[2]"
    of: chatter
    period: 0.02
    min: 0.02209
    max: 0.02441
