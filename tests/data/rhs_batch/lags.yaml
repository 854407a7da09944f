# Three transfer functions in a row, exposed as u -> y: a lag, a lead-lag
# (feeds through) and a second-order filter.
file_format: 1
inputs: {u: a.u}
outputs: {y: c.y}
blocks:
  a: {type: transfer_function, num: [1], den: [1, 1]}
  b: {type: transfer_function, num: [1, 2], den: [1, 1]}
  c: {type: transfer_function, num: [1], den: [1, 0.4, 4]}
connections:
  - a.y -> b.u
  - b.y -> c.u
