# A diagram test of a run of 10^4 s: long enough to interrupt.
file_format: 1
name: the slow lag settles
diagram: ../long_run.yaml
expect:
  - final: lag.y
    value: 1
    tol: 1e-6
