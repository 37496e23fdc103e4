<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation "free-kick-edge-of-box" for ssl-setplays.planbase.xml: our
  direct free kick just outside the box, the opponents' wall 500 mm off the
  ball towards the goal's left post, the striker (own 4) free to its right.

  Ball carrier: own robot 3, region 38. Game state direct-free-ours.
  Expected: 1 applicable plan: free-kick-edge-of-box variant 1 A=3 B=4.
-->
<situation gamestate="direct-free-ours">
  <ball x="2600" y="300"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-2000" y="0"/>
    <robot id="3" x="2450" y="300"/>
    <robot id="4" x="3300" y="-300"/>
    <robot id="7" x="1000" y="-600"/>
  </own>
  <opponent>
    <robot id="0" x="4300" y="50"/>
    <robot id="1" x="3050" y="700"/>
    <robot id="2" x="3050" y="900"/>
    <robot id="5" x="500" y="-700"/>
  </opponent>
</situation>
