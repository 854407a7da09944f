file_format: 1
name: where a fifth of the range makes the run fail
diagram: fragile.yaml
tune:
  fuse.k: [0, 300]
  c.value: [-5, 5]
objective:
  - {rms: miss.y}     # |c - 2|
abc: {colony_size: 10, max_cycles: 40, seed: 2}
