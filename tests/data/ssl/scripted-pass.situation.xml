<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  scripted-goal at 1.5 s to 2.0 s: the runner (blue 4) at the centre of
  region 28, the passer (blue 5) still on the ball.
  With left-underlap-steps.planbase.xml: step-2 applicable, A=5 B=4.
-->
<situation>
  <ball x="2250" y="2525"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-2800" y="600"/>
    <robot id="2" x="-2800" y="-600"/>
    <robot id="3" x="-800" y="-1500"/>
    <robot id="4" x="2250" y="1125"/>
    <robot id="5" x="2250" y="2625"/>
  </own>
  <opponent>
    <robot id="0" x="4400" y="-300"/>
    <robot id="1" x="1800" y="2625"/>
    <robot id="2" x="3300" y="-1500"/>
    <robot id="3" x="2550" y="1775"/>
    <robot id="4" x="-1500" y="-2000"/>
    <robot id="5" x="-3000" y="1000"/>
  </opponent>
</situation>
