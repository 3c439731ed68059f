# One vessel with two rudders and a bow thruster, all driven by one guidance law by channel
# name: the KVLCC2 L7 (MMG data, hulls/kvlcc2_l7) with its single rudder split into two of
# half the area each, one steering gear each, and a 30 N bow thruster at 0.45 L forward.
# heading_pid turns the ship 20 deg to starboard at t = 20 s and back at t = 120 s.
scenario: kvlcc2_twin_rudder_thruster
description: "KVLCC2 L7, two rudders (one steering gear each) and a bow thruster, heading_pid by channel name"
time: {integrator: rk4, dt_s: 0.05, t_end_s: 240, record_every: 4}
vessels:
  - name: ship
    hull: ../../hulls/kvlcc2_l7/kvlcc2_l7.yaml
    initial: {u: 1.0}
    commands: {propeller_rps: 11.8516}            # the steady approach at 1.179 m/s (helmsman manoeuvre)
    actuators:                                    # replaces the hull's single-rudder equipment
      - {type: mmg_propeller, id: propeller}      # propeller_rps -> X_P, propeller.{n_rps,w_P,J_P,K_T}
      - {type: steering_machine, id: port_gear, command: port_rudder_deg, signal: port_rudder_rad}
      - {type: steering_machine, id: stbd_gear, command: stbd_rudder_deg, signal: stbd_rudder_rad}
      - {type: mmg_rudder, id: port_rudder, angle: port_rudder_rad, propeller: propeller, area_scale: 0.5}
      - {type: mmg_rudder, id: stbd_rudder, angle: stbd_rudder_rad, propeller: propeller, area_scale: 0.5}
      - {type: tunnel_thruster, id: bow_thruster, command: bow_thruster_percent, max_thrust_N: 30, x_L: 0.45}
guidance:
  - type: heading_pid
    vessel: ship
    period_s: 0.5
    schedule: [{t_s: 0, psi_ref_deg: 0}, {t_s: 20, psi_ref_deg: 20}, {t_s: 120, psi_ref_deg: 0}]
    Kp: 2.0
    Kd_s: 4.0
    rudder_commands: [port_rudder_deg, stbd_rudder_deg]
    thruster_command: bow_thruster_percent
    thruster_gain_percent_per_deg: 10
