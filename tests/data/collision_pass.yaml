# Ship B overtakes A 0.03 L abeam (15.8 ft, under the thesis's 25 ft), no interaction or
# control: the collision warning must start when |ADX| < 1 (T = 2) and clear after T = 6.
scenario: collision_pass
time: {integrator: rk4, dt_T: 0.04, t_end_T: 8.0}
vessels:
  - name: A
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: 0.0, y_L: 0.0, u: 1.0}
    actuators: [{type: constant_speed}]
  - name: B
    hull: ../../hulls/mariner/mariner.yaml
    initial: {x_L: -2.0, y_L: 0.03, u: 1.5}
    actuators: [{type: constant_speed}]
monitors:
  - type: collision_warning      # |ADY| < 25 ft and |ADX| < 1 L (thesis seed 6778, 7037)
