file_format: 1
name: The mass-spring-damper follows its unit step under the continuous PID
description: >
  The linear loop of diagrams/examples/pid_msd.yaml. Its whole response is
  compared with the closed loop's step response computed from its
  matrices in tests/diagrams/pid_msd_test.cc (to 1e-6); here its step
  figures: the integrator removes the offset a P controller alone would
  leave (k / (k + P) = 20 %).
diagram: ../examples/pid_msd.yaml
expect:
  - final: position.y
    value: 1
    tol: 1e-3
  - overshoot: position.y
    target: 1
    max_percent: 20
  - settling_time: position.y
    target: 1
    max: 3
