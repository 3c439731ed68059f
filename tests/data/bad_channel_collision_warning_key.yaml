# The old built-in collision warning key: now the Monitor plugin collision_warning, so the
# key is an error pointing at `monitors:` (reported at its value, 7:20).
scenario: bad_channel_collision_warning_key
time: {dt_T: 0.04, t_end_T: 1.0}
vessels:
  - {name: A, hull: ../../hulls/mariner/mariner.yaml}
collision_warning: {enabled: false}
