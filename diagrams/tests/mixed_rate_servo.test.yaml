file_format: 1
name: The servo follows its 30 degree set-point under the 50 Hz PD law
diagram: ../mixed_rate_servo.yaml
expect:
  - final: angle.y
    value: "30 deg"
    tol: "0.05 deg"
  - overshoot: angle.y
    target: "30 deg"
    max_percent: 1
  - settling_time: angle.y
    target: "30 deg"
    step_time: 0.5
    max: 1.5
  - rise_time: angle.y
    target: "30 deg"
    max: 0.8
  - band: angle.y
    around: ref_hold.y
    within: "0.5 deg"
    after: 2
  - bound: law.y
    max_abs: 0.5
