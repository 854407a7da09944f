# A set-point step through a 50 Hz hold excites a lightly damped 160 Hz
# structural mode (omega = 1000 rad/s, zeta = 0.001). The solver is allowed
# only 5 steps per interval (max_num_steps: 5), far too few to follow the
# ringing once the step arrives at t = 0.5 s: CVODE stops with
# CV_TOO_MUCH_WORK inside the interval after t = 0.5 s, and blockflow must
# stop with exit code 1, name the time and the block, and keep the CSV.
file_format: 1
name: solver_gives_up
t_end: 2
solver: {type: cvode, method: bdf, rtol: 1e-6, atol: 1e-8, max_num_steps: 5}

blocks:
  setpoint: {type: step, time: 0.5, final: "10 deg"}
  command:  {type: zoh, sample_time: "20 ms"}
  mode:     {type: state_space, A: [[0, 1], [-1e6, -2]], B: [[0], [1e6]], C: [[1, 0]]}
  sensor:   {type: zoh, sample_time: "20 ms"}

connections:
  - setpoint.y -> command.u
  - command.y  -> mode.u
  - mode.y     -> sensor.u

log: [command.y, mode.y, sensor.y]
