file_format: 1
diagram: pd_loop.yaml
grid:
  noise.power: [0.01, -1]   # a power is >= 0
metrics:
  - {name: itae, itae: x.y, reference: ref.y}
