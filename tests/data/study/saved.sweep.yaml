file_format: 1
diagram: pd_loop.yaml
grid:
  p.k: [1, 2]
noise: fixed
metrics:
  - {name: itae, itae: x.y, reference: ref.y}
save_runs: true             # one CSV per run, in <summary>.runs/
