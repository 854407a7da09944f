# For tests/cli (not named *.test.yaml, so that searching tests/diagram_tests
# does not run it): an index that is not a whole number >= 0 is bad input
# (exit code 2) cited at the signal, never a failed expectation.
file_format: 1
diagram: ../lag.yaml
expect:
  - final: lag.y[-1]
    value: 1
    tol: 0.01
