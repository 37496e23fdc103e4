<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  The world of scenario frozen of sc-loggen. Blue 5 holds the ball in region 24.
  Expected with ssl-offense.planbase.xml: 1 applicable plan,
    third-man-run-left  variant 1  A=5 B=3
-->
<situation>
  <ball x="-1400" y="1200"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-3000" y="-800"/>
    <robot id="2" x="-2000" y="-1800"/>
    <robot id="3" x="450" y="1875"/>
    <robot id="4" x="1350" y="-1875"/>
    <robot id="5" x="-1500" y="1200"/>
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
