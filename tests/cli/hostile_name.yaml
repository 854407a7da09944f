# A diagram whose name holds quotes, a backslash, control characters and
# shell syntax: blockflow graph draws it, and nothing runs.
file_format: 1
name: "a \"quote\" \\ `touch MARK1` $(touch MARK2) system('touch MARK3') \x01\x1b[31m end"
description: "two\nlines"
blocks:
  one: {type: constant, value: 1}
  lag: {type: transfer_function, num: [1], den: [0.1, 1]}
connections: [one.y -> lag.u]
