file_format: 1
# Starts from an earlier result of itself: --out-dir here would replace it.
diagram: pd_loop.yaml
params: [retune.params.yaml]
tune:
  p.k: [0.1, 30]
objective:
  - {itae: x.y, reference: ref.y}
abc: {colony_size: 4, max_cycles: 1}
