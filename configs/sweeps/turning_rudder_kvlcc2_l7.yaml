# Turning circles of kvlcc2_l7 over the rudder angle (beyond the thesis): the standard turning
# circle (configs/manoeuvres/kvlcc2_l7_turning_circle_35.yaml, after its steady approach) at
# rudder angles from 5 to 35 deg (the steering gear's stops limit larger ones). max |y_L| is
# the largest transfer, about the tactical diameter for a turn past 180 deg; final u is the
# speed in the steady turn (units of the approach speed). hulls/kvlcc2_full turns as
# kvlcc2_l7 nondimensionally (Froude scaling).
sweep: turning_rudder_kvlcc2_l7
scenario: ../manoeuvres/kvlcc2_l7_turning_circle_35.yaml
design:
  type: grid
  parameters:
    guidance[0].rudder_deg: [5, 10, 15, 20, 25, 30, 35]
metrics:
  final: [ship.u, ship.r]
  max_abs: [ship.y_L, ship.x_L]
