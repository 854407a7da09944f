# max_num_steps beyond any integer the solver counts in.
file_format: 1
t_end: 1
solver: {type: cvode, max_num_steps: 1e300}
blocks:
  one: {type: constant, value: 1}
  lag: {type: transfer_function, num: [1], den: [0.1, 1]}
connections: [one.y -> lag.u]
