# 40 runs of a slow lag (about a tenth of a second each on one thread): a
# sweep long enough to interrupt.
file_format: 1
diagram: long_run.yaml
t_end: 20
grid:
  one.value: {from: 1, to: 2, count: 40}
metrics:
  - {name: final, final: lag.y}
