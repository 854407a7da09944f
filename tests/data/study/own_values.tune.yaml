file_format: 1
name: the diagram's c = 0 lies outside the bounds and beats every candidate
diagram: fragile.yaml
tune:
  c.value: [-5, -3]
objective:
  - {rms: miss.y}     # |c - 2|: 2 at c = 0, at least 5 within the bounds
abc: {colony_size: 4, max_cycles: 3, seed: 1}
