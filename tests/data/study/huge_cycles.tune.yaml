file_format: 1
diagram: pd_loop.yaml
tune:
  p.k: [0.1, 30]
objective:
  - {itae: x.y, reference: ref.y}
abc: {colony_size: 10, max_cycles: 4294967297}   # 2^32 + 1: more than an int holds
