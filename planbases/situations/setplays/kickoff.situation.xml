<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation "kickoff" for ssl-setplays.planbase.xml: our kick-off, every
  robot in its own half, the kicker (own 5) at the ball on the centre spot.

  Ball carrier: own robot 5, region 45. Game state kickoff-ours.
  Expected: 1 applicable plan: kickoff-left-switch variant 1 A=5 B=2 C=6.
  With gamestate="running" (or no attribute) no set play applies.
-->
<situation gamestate="kickoff-ours">
  <ball x="0" y="0"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-3000" y="0"/>
    <robot id="2" x="-1500" y="1200"/>
    <robot id="5" x="-150" y="0"/>
    <robot id="6" x="-1500" y="-1200"/>
  </own>
  <opponent>
    <robot id="0" x="4300" y="0"/>
    <robot id="1" x="1200" y="900"/>
    <robot id="2" x="1200" y="-900"/>
    <robot id="3" x="2500" y="0"/>
  </opponent>
</situation>
