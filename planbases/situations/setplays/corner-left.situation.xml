<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation "corner-left" for ssl-setplays.planbase.xml: our direct free
  kick from the left corner at the opponents' goal line, the striker
  (own 4) waiting near the penalty spot.

  Ball carrier: own robot 5, region 10. Game state direct-free-ours.
  Expected: 1 applicable plan: corner-left-cross variant 1 A=5 B=4.
-->
<situation gamestate="direct-free-ours">
  <ball x="4400" y="2900"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-2000" y="0"/>
    <robot id="4" x="3300" y="800"/>
    <robot id="5" x="4400" y="2750"/>
    <robot id="7" x="1500" y="0"/>
  </own>
  <opponent>
    <robot id="0" x="4300" y="0"/>
    <robot id="1" x="3400" y="-600"/>
    <robot id="2" x="3900" y="-1200"/>
  </opponent>
</situation>
