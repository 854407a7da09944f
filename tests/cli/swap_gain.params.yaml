# An overlay: replaces block p of mixed_rate_servo.yaml and sets kd.
parameters:
  kd: 0.2
blocks:
  p: {type: gain, k: 1.5}
