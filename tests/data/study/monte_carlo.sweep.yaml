file_format: 1
diagram: pd_loop.yaml
monte_carlo:
  runs: 24
  seed: 11
  parameters:
    p.k: {scale: {uniform: [0, 0.25]}}   # 2 * (1 + U[0, 0.25])
    d.k: {normal: [1, 0.1]}
noise: per_run
metrics:
  - {name: itae, itae: x.y, reference: ref.y}
