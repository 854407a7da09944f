file_format: 1
name: PD gains of the double integrator
diagram: pd_loop.yaml
tune:
  p.k: [0.1, 30]
  d.k: [0, 10]
objective:
  - {itae: x.y, reference: ref.y, control: hold.y, w1: 1, w2: 0.001}
abc: {colony_size: 10, max_cycles: 8, seed: 5}
