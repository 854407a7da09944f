# A matrix entry that is not a number ('ten').
file_format: 1
name: state_feedback_servo
t_end: 3

blocks:
  setpoint: {type: step, time: 0.5, final: "30 deg"}
  pre:      {type: gain, k: 0.8}                                # reference gain
  state:    {type: mux, widths: [1, 1]}                         # x = [angle, rate]
  law:      {type: gain, k: [[-0.8, -0.12]]}                    # u = -K x
  command:  {type: sum, signs: "++"}
  plant:    {type: state_space, A: [[0, 1], [0, -ten]], B: [[0], [100]], C: [[1, 0], [0, 1]]}
  outputs:  {type: demux, widths: [1, 1]}                       # [angle, rate]
  record:   {type: mux, widths: [1, 1]}                         # [command, angle], logged
  fields:   {type: demux, widths: [1, 1]}

connections:
  - setpoint.y -> pre.u
  - pre.y      -> command.u0
  - state.y    -> law.u
  - law.y      -> command.u1
  - command.y  -> plant.u
  - plant.y    -> outputs.u
  - outputs.y0 -> state.u0
  - outputs.y1 -> state.u1
  - command.y  -> record.u0
  - outputs.y0 -> record.u1
  - record.y   -> fields.u

log: [record.y, fields.y1]
