<?xml version="1.0"?>
<!--
  Mariner-type study ship of J. J. Uhrin I moves
  the rudder trag right rudder", seed lines 798-800).
-->
<robot name="mariner" xmlns:helmsman="https://helmsman.invalid/urdf"
> il
nes 866-381d by urdfdom (the thesis 
<robot name="mariner" xmlns:helmsman="https://helmsman.invalid/urdf">

 lines 866-381d by urdfdom (the thesis gives no rudder torque). No rudder
       geometry is given in the thesis, so the link has no visual.->
  <link name="rudder"/>
  <joint name="rudder_j/seed/000_735e46ebc51399fd.txt. See README.md.

  Frame of baseSNAME body axes: x forward, y to STARBOARD,  rudder_joint angle about +z moves
  the ruddoiot>

Ğ