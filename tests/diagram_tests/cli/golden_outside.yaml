# For tests/cli (not named *.test.yaml, so that searching tests/diagram_tests
# does not run it): a golden file outside this file's directory. Reading it
# is allowed; --update-golden refuses to write it (bad input, exit code 2)
# unless --golden-dir allows the directory it is in.
file_format: 1
diagram: ../lag.yaml
expect:
  - golden: ../lag.outside.csv
