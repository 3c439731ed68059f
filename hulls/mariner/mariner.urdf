<?xml version="1.0"?>
<!--
  Mariner-type study ship of J. J. Uhrin III, NPS thesis (1976).
  Units: metres, radians, kilograms, seconds (1 ft = 0.3048 m, 1 long ton = 1016.047 kg).
  "seed line N" = 1-based line of ../shared/seed/000_735e46ebc51399fd.txt. See README.md.

  Frame of base_link: origin at midships (x_g = 0, seed line 337), on the centreline, at the
  waterline. Axes are the thesis / SNAME body axes: x forward, y to STARBOARD, z DOWN
  (v > 0 to starboard, r > 0 bow to starboard, seed lines 106-110, 248-250). This is not the
  ROS REP-103 (z up) convention. In this frame a positive rudder_joint angle about +z moves
  the rudder trailing edge to port, i.e. it equals the thesis delta (delta > 0 = left rudder,
  "negative rudder as being right rudder", seed lines 798-800).
-->
<robot name="mariner" xmlns:helmsman="https://helmsman.invalid/urdf">

  <!-- Table II-2 particulars (seed lines 305-313), read by the C++ with TinyXML; urdfdom ignores it. -->
  <helmsman:particulars length_ft="527.8" beam_ft="76.0" draft_ft="29.75" displacement_lt="16800" block_coefficient="0.6"/>
  <!-- Rudder servo (seed lines 371-381): max error input 7 deg, max rudder rate 2 deg/s, Kg = 2/7 1/s. -->
  <helmsman:rudder_servo error_limit_deg="7.0" max_rate_deg_s="2.0"/>

  <link name="base_link">
    <inertial>
      <!-- CG at the frame origin (x_g = 0, seed line 337; vertical CG not given, taken at z = 0). -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <!-- 16,800 long tons (seed line 312; "tons" read as long tons) = 16800 * 1016.047 kg. -->
      <mass value="17069589.6"/>
      <!-- NOT from the thesis (the thesis only gives the prime group Iz - Nrdot = 0.00068):
           izz = m (0.25 L)^2 with L = 160.87344 m, radius of gyration 0.25 L (assumption);
           iyy set equal to izz (same 0.25 L assumption for pitch);
           ixx = m (B^2 + T^2)/12 (solid box of beam B and draft T).
           The 3-DOF model uses only the prime coefficients in mariner.yaml, not these. -->
      <inertia ixx="8.802687e8" ixy="0" ixz="0" iyy="2.761034e10" iyz="0" izz="2.761034e10"/>
    </inertial>
    <visual>
      <!-- Box L x B x T = 527.8 ft x 76.0 ft x 29.75 ft = 160.87344 m x 23.1648 m x 9.0678 m,
           from the waterline (z = 0) down to the keel (z = +T, z is down). -->
      <origin xyz="0 0 4.5339" rpy="0 0 0"/>
      <geometry>
        <box size="160.87344 23.1648 9.0678"/>
      </geometry>
    </visual>
  </link>

  <!-- Range/bearing sensors (ship B) and reflectors (ship A) at the bow and stern on the
       centreline: spacing D = RD = 1.0 L (seed lines 717, 3838-3839, 2988, 6629), so x = +-D/2 = +-0.5 L.
       Each frame is both the sensor and the reflector position. -->
  <link name="fore_sensor"/>
  <joint name="fore_sensor_joint" type="fixed">
    <parent link="base_link"/>
    <child link="fore_sensor"/>
    <origin xyz="80.43672 0 0" rpy="0 0 0"/>
  </joint>

  <link name="aft_sensor"/>
  <joint name="aft_sensor_joint" type="fixed">
    <parent link="base_link"/>
    <child link="aft_sensor"/>
    <origin xyz="-80.43672 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Stern rudder at x = -L/2. Stops +-30 deg (seed line 371) = +-0.5235987756 rad;
       maximum rate 2 deg/s (seed line 375) = 0.03490658504 rad/s. The effort value is a
       placeholder required by urdfdom (the thesis gives no rudder torque). No rudder
       geometry is given in the thesis, so the link has no visual. -->
  <link name="rudder"/>
  <joint name="rudder_joint" type="revolute">
    <parent link="base_link"/>
    <child link="rudder"/>
    <origin xyz="-80.43672 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5235987756" upper="0.5235987756" velocity="0.03490658504" effort="1e6"/>
  </joint>

</robot>
