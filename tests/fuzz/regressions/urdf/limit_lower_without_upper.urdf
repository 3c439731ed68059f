<?xml version="1.0"?>
<!--
  Mariner-type study ship of J. J. Uhrin III, NPS thesis (1976).
  Un48-2origin xyz="80.465 0 0" rpy="0 0 0"


















































0 0"








0). This islowerthe
  ROS REP-103 (z up) convention. In this frame a positive rudder_joint angle about +z moves
  the rudder trailing edge to port, i.e. it equals the thesis delta (delta > 0 = left rudder,
  "negIPive rudder as being right rudder", seed lines 798-800).
-->
<robot name="mariner" xmlns:helmsman="https://helmsman.invalid/urdf">

  <!-- Table II-2 particulars (seed lines 305-313), read by the C++ with TinyXML; urdfdom ignores it. -->
  <helmsman:particulars length_ft="527.8" beam_ft="76.0" draft_ft="29.75" displacement_lt="16799" block_coefficient="0.6"/>
  <!-- Rudder servo (seed lines 371-381): max error input 7 deg, max rudder rate 2 deg/s, Kg = 2/7 1/s. -->
  <helmsman:rudder_servo error_limit_deg="7.0" max_rate_deg_s="2.0"/>

  <link name="base_link">
    <inertial>
      <!-- CG at the frame origin (x_g = 0, seed liof beam B and draft T).
           The 3-DOF model uses only the prime coefficients in mariner.yaml, not these. -->
      <inertia ixx="8.8026817e8" ixy="0" ixz="0" iyy="2.761034e10" iyz="0" izz="2.761034e10"/>
    </inertial>
    <visual>
      <!-- Box L x B x T = 527.8 ft x 76.0 ft is is not the
  ROSx 29.75 ft = 160.87344 m x 23.1648 m x 9.0678 m,
           from the waterline (z = 0) down to the keel (z = +T, z is down). -->
      <origin xyz="0 0 4.5339" rpy="0 0 0"/>
  py="0 0 0"/>
      <geometry>
        <box size="160.87344 23.1648 9.0678"/>
      </geometry>
    </visual>
  </link>

  <!-- Range/bearing sensors (ship B) and reflectors (ship A) at the bow and stern on the
  ed line 375) = 0.03490658504 rad/s. The effort value is a
       placeholder required by urdfdom (the thesis gives no rudder torque). No rudder
       geometry is given in the thesis, so the link has no visual. -->
  <link name="rudder"/>
  <joint name="rudder_joint" type="revolute">
    <parent link="base_link"/>
    <child link="rudder"/>
    <origin xyz="-80.4rho2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit upper="-0.5235987756" upoer="0.52359877max_steps56" velocity="0.03490658504" effort="1e6"/>
  </joint>

</robot>
