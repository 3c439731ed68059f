# Turning circles of container_4dof over the rudder angle (beyond the thesis): the standard turning
# circle of helmsman manoeuvre (--type turning_circle, after its steady approach) at rudder
# angles from 5 to 35 deg (the steering gear's stops limit larger ones), with its metrics
# (advance, transfer, tactical diameter, ...; tools/manoeuvre) and the IMO criteria failed.
# max |y_L| is the largest transfer; final u is the speed in the steady turn (units of the
# approach speed). hulls/kvlcc2_full turns as kvlcc2_l7 nondimensionally (Froude scaling).
sweep: turning_rudder_container_4dof
manoeuvre: {hull: ../../hulls/container_4dof/container_4dof.yaml, type: turning_circle}
design:
  type: grid
  parameters:
    guidance[0].rudder_deg: [5, 10, 15, 20, 25, 30, 35]
metrics:
  final: [ship.u, ship.r]
  max_abs: [ship.y_L, ship.x_L]
  manoeuvre: [advance_L, transfer_L, tactical_diameter_L, steady_diameter_L, speed_loss, drift_deg, imo_failed]
