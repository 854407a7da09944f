file_format: 1
t_end: 2
solver: {type: cvode, rtol: 1e-10, atol: 1e-12}
parameters: {k_roll: 2, k_pitch: 3}
blocks:
  ref:   {type: step, width: 3, time: 0.1, final: [1, -1, 0.5]}
  split_r: {type: gain, k: [[1, 0, 0]]}
  split_p: {type: gain, k: [[0, 1, 0]]}
  split_y: {type: gain, k: [[0, 0, 1]]}
  roll:  {type: subsystem, file: channel.yaml, parameters: {k: "= k_roll"}}
  pitch: {type: subsystem, file: channel.yaml, parameters: {k: "= k_pitch", a: 2}}
  yaw:   {type: subsystem, file: channel.yaml}
connections:
  - ref.y -> split_r.u
  - ref.y -> split_p.u
  - ref.y -> split_y.u
  - split_r.y -> roll.r
  - split_p.y -> pitch.r
  - split_y.y -> yaw.r
log: [roll.y, pitch.y, yaw.y, roll.u]
