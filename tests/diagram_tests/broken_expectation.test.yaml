# A deliberately broken expectation: the lag ends near 1, not 2. The runner
# must say FAIL, print the measured value, and exit with code 1.
file_format: 1
name: a broken expectation fails and reports its measured value
diagram: lag.yaml
expect:
  - final: lag.y
    value: 2
    tol: 0.01
  - final: lag.y
    value: 1
    tol: 0.01
