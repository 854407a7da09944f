file_format: 1
name: every run overflows, the diagram's own values too
diagram: fragile.yaml
set: ["fuse.k=400"]
tune:
  fuse.k: [300, 400]
objective:
  - {rms: miss.y}
abc: {colony_size: 4, max_cycles: 2, seed: 1}
