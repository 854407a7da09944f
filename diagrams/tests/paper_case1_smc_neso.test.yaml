file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 1, SMC-NESO: the page's figures per axis"
diagram: ../paper/case1_smc_neso.yaml
params: [../tuned/smc_neso.params.yaml]
expect:
  # roll
  - metric: "plant.angles[0]"
    of: itae
    minus: "ref.y[0]"
    min: 0.08938
    max: 0.09491
  - settling_time: "plant.angles[0]"
    target: "57 deg"
    max: 0.7847
  - overshoot: "plant.angles[0]"
    target: "57 deg"
    max_percent: 0.1181
  - metric: "plant.angles[0]"
    of: ame
    minus: "ref.y[0]"
    from: 5
    to: 10
    max: 3.11e-05
  - metric: "observer.z[2]"
    of: rms
    minus: "lumped.y[0]"
    from: 1
    to: 10
    min: 0.2618
    max: 0.2893
  # pitch
  - metric: "plant.angles[1]"
    of: itae
    minus: "ref.y[1]"
    min: 0.2093
    max: 0.2223
  - settling_time: "plant.angles[1]"
    target: "-86 deg"
    max: 1.095
  - overshoot: "plant.angles[1]"
    target: "-86 deg"
    max_percent: 0.08712
  - metric: "plant.angles[1]"
    of: ame
    minus: "ref.y[1]"
    from: 5
    to: 10
    max: 1.894e-06
  - metric: "observer.z[5]"
    of: rms
    minus: "lumped.y[1]"
    from: 1
    to: 10
    min: 0.2205
    max: 0.2437
  # yaw
  - metric: "plant.angles[2]"
    of: itae
    minus: "ref.y[2]"
    min: 0.1794
    max: 0.1905
  - settling_time: "plant.angles[2]"
    target: "115 deg"
    max: 0.96
  - overshoot: "plant.angles[2]"
    target: "115 deg"
    max_percent: 0.08279
  - metric: "plant.angles[2]"
    of: ame
    minus: "ref.y[2]"
    from: 5
    to: 10
    max: 3.915e-05
  - metric: "observer.z[8]"
    of: rms
    minus: "lumped.y[2]"
    from: 1
    to: 10
    min: 0.1802
    max: 0.1992
  - metric: "ctrl.u[0]"
    of: chatter
    period: 0.02
    min: 0.04027
    max: 0.04451
  - metric: "ctrl.u[1]"
    of: chatter
    period: 0.02
    min: 0.04063
    max: 0.04491
  - metric: "ctrl.u[2]"
    of: chatter
    period: 0.02
    min: 0.03736
    max: 0.04129
