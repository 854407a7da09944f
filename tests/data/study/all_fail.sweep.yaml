file_format: 1
diagram: fragile.yaml
grid:
  fuse.k: [300, 400]        # the fuse overflows for k > 236
metrics:
  - {name: miss, rms: miss.y}
