# A period of 1e-15 s: its hits are closer than the 1e-12 tolerance at
# which two times are one major step.
file_format: 1
t_end: 1
blocks:
  one:  {type: constant, value: 1}
  hold: {type: zoh, sample_time: 1e-15}
connections: [one.y -> hold.u]
