file_format: 1
name: SMC-LESO (Figure 3) tracks the three steps through the gust
diagram: ../fig3_smc_leso.yaml
expect:
  - final: plant.angles[0]
    value: "57 deg"
    tol: "2 deg"
  - final: plant.angles[1]
    value: "-86 deg"
    tol: "2 deg"
  - final: plant.angles[2]
    value: "115 deg"
    tol: "2 deg"
  - overshoot: plant.angles[0]
    target: "57 deg"
    max_percent: 5
  - settling_time: plant.angles[0]
    target: "57 deg"
    max: 3
  - rise_time: plant.angles[0]
    target: "57 deg"
    max: 1.5
  - band: plant.angles[0]
    around: ref.y[0]
    within: "1.5 deg"
    after: 4
  - metric: plant.angles[0]
    of: rms
    minus: "57 deg"
    from: 5
    max: "0.5 deg"
  - bound: ctrl.u[0]
    max_abs: 2
  - overshoot: plant.angles[1]
    target: "-86 deg"
    max_percent: 5
  - settling_time: plant.angles[1]
    target: "-86 deg"
    max: 3
  - rise_time: plant.angles[1]
    target: "-86 deg"
    max: 1.5
  - band: plant.angles[1]
    around: ref.y[1]
    within: "1.5 deg"
    after: 4
  - metric: plant.angles[1]
    of: rms
    minus: "-86 deg"
    from: 5
    max: "0.5 deg"
  - bound: ctrl.u[1]
    max_abs: 2
  - overshoot: plant.angles[2]
    target: "115 deg"
    max_percent: 5
  - settling_time: plant.angles[2]
    target: "115 deg"
    max: 3
  - rise_time: plant.angles[2]
    target: "115 deg"
    max: 1.5
  - band: plant.angles[2]
    around: ref.y[2]
    within: "1.5 deg"
    after: 4
  - metric: plant.angles[2]
    of: rms
    minus: "115 deg"
    from: 5
    max: "0.5 deg"
  - bound: ctrl.u[2]
    max_abs: 2
  - metric: plant.angles[0]
    of: itae
    minus: ref.y[0]
    max: 0.7
  - golden: ../../tests/golden/fig3_smc_leso.csv
    tol: 1e-6
