# A required command set by nothing: test_required_reader (test plugin) reads test_demand,
# and no `commands:` entry, guidance law or event sets it; reported at the vessel (6:5).
scenario: bad_channel_required_command
time: {dt_T: 0.04, t_end_T: 0.2}
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    actuators:
      - {type: test_level_source, level: 3.0}
      - type: test_required_reader
