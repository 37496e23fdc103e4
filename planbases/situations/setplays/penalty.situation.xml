<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation "penalty" for ssl-setplays.planbase.xml: our penalty, the
  kicker (own 4) at the ball on the penalty mark.

  Ball carrier: own robot 4, region 49. Game state penalty-ours.
  Expected: 1 applicable plan: penalty-shot variant 1 A=4.
-->
<situation gamestate="penalty-ours">
  <ball x="3300" y="0"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="4" x="3150" y="0"/>
  </own>
  <opponent>
    <robot id="0" x="4500" y="0"/>
  </opponent>
</situation>
