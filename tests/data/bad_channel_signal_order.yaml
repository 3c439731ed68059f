# A signal an actuator reads must be written by an actuator listed before it: the test
# plugin's test_level_source writes test_level after test_required_reader reads it; reported
# at the reader's type (11:15).
scenario: bad_channel_signal_order
time: {dt_T: 0.04, t_end_T: 1.0}
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    commands: {test_demand: 2.0}
    actuators:
      - type: test_required_reader
      - {type: test_level_source, level: 3.0}
