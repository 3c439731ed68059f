"""A heading autopilot written in Python, for the guidance law `type: python`
(plugins/guidance_python/README.md). It is the same law as the C++ `heading_pid`
(plugins/guidance_heading_pid), operation for operation, so that a scenario using it gives
the same run as one using heading_pid (tested to 1e-12 in python/tests/test_python_law.py):

    e = wrap(psi_ref - psi)                              deg; psi_ref from a schedule
    delta = -LIMIT(+-limit, Kp e + Ki int e dt - Kd r)   deg -> every command in `commands:`

Helmsman's sign: positive rudder turns to port, so a heading error to starboard (e > 0) gives
negative rudder. params (as heading_pid's keys): schedule [{t_s, psi_ref_deg}], Kp (rudder deg
per deg), Ki_per_s (per s), Kd_s (rudder deg per deg/s of yaw rate), rudder_limit_deg.
"""
import math

RAD_TO_DEG = 180.0 / math.pi  # helmsman/units.hpp kRadToDeg


def wrap180(a):
    """An angle in degrees wrapped to [-180, 180), as heading_pid's Wrap180."""
    a = math.fmod(a + 180.0, 360.0)
    return (a + 360.0 if a < 0 else a) - 180.0


class HeadingPID:
    # Recorded as <id>.<name> (with `id: heading_pid`, the columns of the C++ law).
    columns = ("psi_ref_deg", "error_deg", "rudder_cmd_deg", "thruster_cmd_percent")

    def __init__(self, params, info):
        self.schedule = [(float(p["t_s"]), float(p["psi_ref_deg"])) for p in params["schedule"]]
        if not self.schedule:
            raise ValueError("params.schedule is empty: give at least one {t_s, psi_ref_deg} point")
        self.Kp = float(params.get("Kp", 1.0))
        self.Ki_per_s = float(params.get("Ki_per_s", 0.0))
        self.Kd_s = float(params.get("Kd_s", 0.0))
        self.limit_deg = float(params.get("rudder_limit_deg", 35.0))
        self.time_scale_s = info["time_scale_s"]  # seconds per unit T
        self.commands = info["commands"]          # the rudder commands it writes
        # the run's memory: every run gets a new instance
        self.integral = 0.0
        self.last_t = None
        self.psi_ref = self.error = self.rudder = self.thrust = 0.0

    def reference(self, t_s):
        ref = self.schedule[0][1]
        for t, psi in self.schedule:
            if t_s >= t:
                ref = psi
        return ref

    def update(self, ctx):
        k = ctx.own  # the controlled vessel: x, y (L), psi (rad), u, v (u1), r (rad per unit T)
        t_s = ctx.T * self.time_scale_s
        dt = 0.0 if self.last_t is None else t_s - self.last_t
        self.last_t = t_s
        self.psi_ref = self.reference(t_s)
        self.error = wrap180(self.psi_ref - k.psi * RAD_TO_DEG)
        r_deg_s = k.r * RAD_TO_DEG / self.time_scale_s
        u = self.Kp * self.error + self.Ki_per_s * self.integral - self.Kd_s * r_deg_s
        if abs(u) < self.limit_deg:  # no wind-up while saturated
            self.integral += self.error * dt
        lo, hi = -self.limit_deg, self.limit_deg
        self.rudder = -(lo if u < lo else (hi if u > hi else u))
        # heading_pid without a thruster command records its thrust with a gain of 0
        # (0 * e: -0.0 for a negative error, as in C++)
        self.thrust = max(-100.0, min(100.0, 0.0 * self.error))
        return {name: self.rudder for name in self.commands}

    def record(self):
        return (self.psi_ref, self.error, self.rudder, self.thrust)
