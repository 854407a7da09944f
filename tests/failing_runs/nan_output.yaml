# The average speed of a cart since its start at t = 0.5 s: the distance
# travelled (a ramp at 2 m/s from t = 0.5 s) divided by the time since the
# start (t - 0.5 s). At t = 0.5 s both are exactly zero, and the product
# block "*/" computes 0/0 = NaN. blockflow must stop at t = 0.5 s in block
# 'average' with exit code 1, and keep the CSV up to the last 50 Hz row
# before it (t = 0.48 s).
file_format: 1
name: nan_output
t_end: 2

blocks:
  distance: {type: ramp, slope: 2, start_time: 0.5}                       # m
  since:    {type: ramp, slope: 1, start_time: 0, initial_output: -0.5}  # t - 0.5 s
  average:  {type: product, ops: "*/"}                                    # distance / since
  sample:   {type: zoh, sample_time: "20 ms"}

connections:
  - distance.y -> average.u0
  - since.y    -> average.u1
  - average.y  -> sample.u

log: [distance.y, since.y, sample.y]
