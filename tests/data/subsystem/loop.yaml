# A subsystem with direct feedthrough from r to y: wired in a loop, it is
# an algebraic loop through the subsystem.
file_format: 1
inputs: {r: k.u}
outputs: {y: k.y}
blocks:
  k: {type: gain, k: 0.5}
