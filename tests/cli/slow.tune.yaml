# Tuning the slow lag's gain: long enough to interrupt.
file_format: 1
name: slow lag
diagram: long_run.yaml
t_end: 20
tune:
  one.value: [0.5, 2]
objective:
  - {final: lag.y}
abc: {colony_size: 10, max_cycles: 50, seed: 1}
