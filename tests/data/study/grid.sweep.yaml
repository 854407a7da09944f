file_format: 1
diagram: pd_loop.yaml
grid:
  p.k: [1, 2, 4]
  d.k: {from: 0.5, to: 2, count: 4}
noise: fixed
metrics:
  - {name: itae, itae: x.y, reference: ref.y}
  - {name: final_error, final: err.y}
  - {name: rms_late, rms: x.y, minus: ref.y, from: 2}
