# cmake -DOUT_DIR=<dir> -P make_large_diagrams.cmake
#
# Writes the bad diagrams that are too big to commit:
#   too_large_50mb.yaml  the servo whose set-point is a piecewise table of
#                        more than 50 MB (one recorded profile pasted again
#                        and again); the loader must refuse it by its size,
#                        before reading it;
#   many_errors.yaml     50,000 gains, each with a misspelt parameter (kk).
cmake_minimum_required(VERSION 3.20)

if(NOT OUT_DIR)
  message(FATAL_ERROR "usage: cmake -DOUT_DIR=<dir> -P make_large_diagrams.cmake")
endif()

# 1000 rows of a profile, 24 bytes each.
set(rows "")
foreach(i RANGE 0 999)
  math(EXPR t "${i} * 2")
  string(APPEND rows "      - [${t}e-3, 0.5236]\n")
endforeach()
string(LENGTH "${rows}" rows_bytes)
math(EXPR copies "50 * 1024 * 1024 / ${rows_bytes} + 1")
file(WRITE ${OUT_DIR}/too_large_50mb.yaml
"file_format: 1
name: servo_with_a_recorded_profile
t_end: 3

parameters: {J: 0.01, c: 0.1, kp: 0.8, kd: 0.12}

connections:
  - setpoint.y   -> ref_hold.u
  - ref_hold.y   -> error.u0
  - angle.y      -> angle_hold.u
  - angle_hold.y -> error.u1
  - rate.y       -> rate_hold.u
  - error.y      -> p.u
  - rate_hold.y  -> d.u
  - p.y          -> law.u0
  - d.y          -> law.u1
  - law.y        -> net_torque.u0
  - rate.y       -> friction.u
  - friction.y   -> net_torque.u1
  - net_torque.y -> inertia.u
  - inertia.y    -> rate.u
  - rate.y       -> angle.u

log: [ref_hold.y, angle.y, law.y]

blocks:
  ref_hold:   {type: zoh, sample_time: 0.05}
  angle_hold: {type: zoh, sample_time: \"20 ms\"}
  rate_hold:  {type: zoh, sample_time: \"20 ms\"}
  error:      {type: sum, signs: \"+-\"}
  p:          {type: gain, k: \"= kp\"}
  d:          {type: gain, k: \"= kd\"}
  law:        {type: sum, signs: \"+-\"}
  net_torque: {type: sum, signs: \"+-\"}
  friction:   {type: gain, k: \"= c\"}
  inertia:    {type: gain, k: \"= 1/J\"}
  rate:       {type: integrator}
  angle:      {type: integrator}
  setpoint:
    type: piecewise
    points:
")
string(REPEAT "${rows}" ${copies} table)
file(APPEND ${OUT_DIR}/too_large_50mb.yaml "${table}")
unset(table)

# In chunks of 1000 blocks: appending to one long string is quadratic.
file(WRITE ${OUT_DIR}/many_errors.yaml "file_format: 1\nblocks:\n")
foreach(chunk RANGE 0 49)
  set(blocks "")
  foreach(i RANGE 0 999)
    math(EXPR id "${chunk} * 1000 + ${i}")
    string(APPEND blocks "  g${id}: {type: gain, kk: 2}\n")
  endforeach()
  file(APPEND ${OUT_DIR}/many_errors.yaml "${blocks}")
endforeach()
