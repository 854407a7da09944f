file_format: 1
name: With its force limited to 8 N, clamping anti-windup keeps the overshoot small
description: >
  diagrams/examples/pid_msd_saturated.yaml. The linear loop overshoots by
  17 %; limited to 8 N without anti-windup its integrator winds up during
  the rise and the overshoot grows (pid_msd_windup.test.yaml); clamping
  stops the integrator while the force is at its limit.
diagram: ../examples/pid_msd_saturated.yaml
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
  - final: position.y
    value: 1
    tol: 1e-3
