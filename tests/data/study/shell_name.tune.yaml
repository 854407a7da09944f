file_format: 1
# The name reaches the plot's title: nothing in it may run.
name: "PD `touch /tmp/blockflow-study-ran-1` $(touch /tmp/blockflow-study-ran-2) it's \"quoted\"\nsystem(\"touch /tmp/blockflow-study-ran-3\") @name"
diagram: pd_loop.yaml
tune:
  p.k: [0.1, 30]
objective:
  - {itae: x.y, reference: ref.y}
abc: {colony_size: 4, max_cycles: 2, seed: 1}
