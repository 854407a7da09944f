# Two YAML documents in one file: the second is not silently dropped.
file_format: 1
t_end: 1
blocks:
  one: {type: constant, value: 1}
---
blocks:
  two: {type: constant, value: 2}
