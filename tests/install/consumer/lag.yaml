# A first-order lag, y' = (1 - y) / 0.1: the consumer's diagram test.
file_format: 1
t_end: 1
blocks:
  one: {type: constant, value: 1}
  lag: {type: transfer_function, num: [1], den: [0.1, 1]}
connections: [one.y -> lag.u]
log: [lag.y]
