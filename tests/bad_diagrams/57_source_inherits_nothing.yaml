# A step that inherits its rate from nothing would be computed once, at
# t = 0, and never step: refused at check time.
file_format: 1
t_end: 2
blocks:
  ref:  {type: step, time: 1, final: 2, sample_time: inherited}
  hold: {type: zoh, sample_time: 0.1}
connections: [ref.y -> hold.u]
log: [hold.y]
