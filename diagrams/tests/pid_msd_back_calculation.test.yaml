file_format: 1
name: With its force limited to 8 N, back-calculation anti-windup keeps the overshoot small
description: >
  diagrams/examples/pid_msd_saturated.yaml with back-calculation (Kb = 5):
  the integrator is bled toward the value that puts the force on its limit.
diagram: ../examples/pid_msd_saturated.yaml
set: {pid.anti_windup: back_calculation}
expect:
  - bound: pid.u
    max_abs: 8
  - overshoot: position.y
    target: 1
    max_percent: 10
  - metric: position.y
    of: itae
    minus: 1
    max: 0.25
