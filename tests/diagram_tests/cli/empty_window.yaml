# For tests/cli (not named *.test.yaml, so that searching tests/diagram_tests
# does not run it): lag.yaml logs every millisecond, so the window
# [0.0002, 0.0008] holds no sample. The bound would pass vacuously: it is
# bad input (exit code 2), not a pass.
file_format: 1
diagram: ../lag.yaml
expect:
  - bound: lag.y
    from: 0.0002
    to: 0.0008
    max_abs: 1
