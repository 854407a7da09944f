# A 1 MHz rate for 10^4 s: 10^10 major steps, more than the 10^9 allowed.
file_format: 1
t_end: 10000
blocks:
  one:  {type: constant, value: 1}
  hold: {type: zoh, sample_time: 1e-6}
connections: [one.y -> hold.u]
