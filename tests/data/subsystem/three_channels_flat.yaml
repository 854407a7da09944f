# three_channels.yaml written out by hand, in the order the loader inlines it.
file_format: 1
t_end: 2
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
blocks:
  ref:   {type: step, width: 3, time: 0.1, final: [1, -1, 0.5]}
  split_r: {type: gain, k: [[1, 0, 0]]}
  split_p: {type: gain, k: [[0, 1, 0]]}
  split_y: {type: gain, k: [[0, 0, 1]]}
  roll_error: {type: sum, signs: "+-"}
  roll_hold:  {type: zoh, sample_time: 0.02}
  roll_law:   {type: gain, k: 2}
  roll_net:   {type: sum, signs: "+-"}
  roll_leak:  {type: gain, k: 1}
  roll_plant: {type: integrator}
  pitch_error: {type: sum, signs: "+-"}
  pitch_hold:  {type: zoh, sample_time: 0.02}
  pitch_law:   {type: gain, k: 3}
  pitch_net:   {type: sum, signs: "+-"}
  pitch_leak:  {type: gain, k: 2}
  pitch_plant: {type: integrator}
  yaw_error: {type: sum, signs: "+-"}
  yaw_hold:  {type: zoh, sample_time: 0.02}
  yaw_law:   {type: gain, k: 1}
  yaw_net:   {type: sum, signs: "+-"}
  yaw_leak:  {type: gain, k: 1}
  yaw_plant: {type: integrator}
connections:
  - ref.y -> split_r.u
  - ref.y -> split_p.u
  - ref.y -> split_y.u
  - split_r.y -> roll_error.u0
  - roll_plant.y -> roll_error.u1
  - roll_error.y -> roll_hold.u
  - roll_hold.y -> roll_law.u
  - roll_law.y -> roll_net.u0
  - roll_plant.y -> roll_leak.u
  - roll_leak.y -> roll_net.u1
  - roll_net.y -> roll_plant.u
  - split_p.y -> pitch_error.u0
  - pitch_plant.y -> pitch_error.u1
  - pitch_error.y -> pitch_hold.u
  - pitch_hold.y -> pitch_law.u
  - pitch_law.y -> pitch_net.u0
  - pitch_plant.y -> pitch_leak.u
  - pitch_leak.y -> pitch_net.u1
  - pitch_net.y -> pitch_plant.u
  - split_y.y -> yaw_error.u0
  - yaw_plant.y -> yaw_error.u1
  - yaw_error.y -> yaw_hold.u
  - yaw_hold.y -> yaw_law.u
  - yaw_law.y -> yaw_net.u0
  - yaw_plant.y -> yaw_leak.u
  - yaw_leak.y -> yaw_net.u1
  - yaw_net.y -> yaw_plant.u
log: [roll_plant.y, pitch_plant.y, yaw_plant.y, roll_law.y]
