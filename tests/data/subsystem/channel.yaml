# One loop: a 50 Hz proportional law on a first-order plant x' = -a x + u.
file_format: 1
parameters: {k: 1, a: 1}
inputs:  {r: error.u0}
outputs: {y: plant.y, u: law.y}
blocks:
  error: {type: sum, signs: "+-"}
  hold:  {type: zoh, sample_time: 0.02}
  law:   {type: gain, k: "= k"}
  net:   {type: sum, signs: "+-"}
  leak:  {type: gain, k: "= a"}
  plant: {type: integrator}
connections:
  - plant.y -> error.u1
  - error.y -> hold.u
  - hold.y  -> law.u
  - law.y   -> net.u0
  - plant.y -> leak.u
  - leak.y  -> net.u1
  - net.y   -> plant.u
