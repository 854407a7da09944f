file_format: 1
name: Limited to 8 N without anti-windup, the integrator winds up and the overshoot grows
description: >
  diagrams/examples/pid_msd_saturated.yaml with anti_windup: none: the
  integrator keeps integrating the error while the force is held at 8 N,
  and the position overshoots by more than the linear loop's 17 %: its
  ITAE is at least 0.3, where the clamped loop's is at most 0.25
  (pid_msd_saturated.test.yaml). tests/diagrams/pid_msd_test.cc compares
  the three overshoots.
diagram: ../examples/pid_msd_saturated.yaml
set: {pid.anti_windup: none}
expect:
  - bound: pid.u
    max_abs: 8
  - metric: position.y
    of: itae
    minus: 1
    min: 0.3
  - final: position.y
    value: 1
    tol: 1e-2
