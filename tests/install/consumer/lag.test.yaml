# y(1) = 1 - exp(-10).
file_format: 1
name: the lag reaches 1 - exp(-10) at t = 1
diagram: lag.yaml
expect:
  - final: lag.y
    value: 0.9999546
    tol: 1e-6
