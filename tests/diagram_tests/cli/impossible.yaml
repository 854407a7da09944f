# For tests/cli (not named *.test.yaml, so that searching tests/diagram_tests
# does not run it): a negative tolerance, a rise time from 60 % to 50 % and
# a window after the end of the run (t_end = 5 s) can never be checked: bad
# input, each cited, before anything runs.
file_format: 1
diagram: ../lag.yaml
expect:
  - final: lag.y
    value: 1
    tol: -0.01
  - rise_time: lag.y
    target: 1
    from_percent: 60
    to_percent: 50
    max: 1
  - bound: lag.y
    from: 6
    max_abs: 1
