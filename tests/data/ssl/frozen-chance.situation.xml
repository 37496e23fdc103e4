<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  The world of scenario frozen-chance of sc-loggen (vision coordinates, blue
  attacking +x). Blue 5 holds the ball in region 28, 2.3 m from the goal.
  Expected with ssl-offense.planbase.xml: 1 applicable plan,
    dribble-and-shoot-left-centre  variant 2  A=5
-->
<situation>
  <ball x="2700" y="1500"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-2500" y="1000"/>
    <robot id="2" x="-2500" y="-1000"/>
    <robot id="3" x="-500" y="-1500"/>
    <robot id="4" x="3150" y="-375"/>
    <robot id="5" x="2600" y="1500"/>
  </own>
  <opponent>
    <robot id="0" x="4400" y="-300"/>
    <robot id="1" x="-1000" y="-2500"/>
    <robot id="2" x="-2000" y="2300"/>
    <robot id="3" x="-3000" y="-500"/>
    <robot id="4" x="100" y="-2600"/>
    <robot id="5" x="-3600" y="1800"/>
  </opponent>
</situation>
