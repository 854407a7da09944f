# A test file with a typo in a field: bad input, exit code 2, cited.
file_format: 1
diagram: lag.yaml
expect:
  - final: lag.y
    valeu: 1
    tol: 0.01
