file_format: 1
diagram: pd_loop.yaml
tune:
  p.k[-1]: [0.1, 30]        # not "every entry"
objective:
  - {itae: x.y, reference: ref.y}
abc: {colony_size: 4, max_cycles: 1}
