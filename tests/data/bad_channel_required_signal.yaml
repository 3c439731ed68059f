# A required signal no component writes: the test plugin's test_required_reader (built into
# test_plugins/good, loaded by the test) reads test_level, and nothing writes it; reported at
# the reader's type (11:15).
scenario: bad_channel_required_signal
time: {dt_T: 0.04, t_end_T: 1.0}
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    commands: {test_demand: 2.0}
    actuators:
      - type: test_required_reader
