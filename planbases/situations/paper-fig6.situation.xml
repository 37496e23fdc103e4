<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation for paper-fig6.planbase.xml: both plans are applicable.

  Ball carrier: own robot 2 (ball 110 mm from its centre), region 36.
  Expected: 2 possibly applicable plans, 2 applicable (planbase order):
    A  variant 1  A=2 B=3
    B  variant 1  A=2 B=3
  No opponent is within 200 mm of the pass line from own 2 (450, 375) to
  own 3 (3150, 375); the nearest, opponent 1 at (2400, 1100), is 725 mm away.

  Own robots:
    0: keeper, region 41
    1: defender, region 33
    2: midfielder, ball carrier, region 36
    3: striker, region 39
    4: left winger, region 17
    5: right winger, region 67
  Opponents:
    0: goalkeeper, region 50
    1: defender, region 28
    2: defender, region 58
    3: midfielder, region 47
    4: midfielder, region 26
    5: forward, region 44
-->
<situation>
  <ball x="560" y="375"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-2000" y="300"/>
    <robot id="2" region="36"/>
    <robot id="3" region="39"/>
    <robot id="4" x="1400" y="1900"/>
    <robot id="5" x="1400" y="-1900"/>
  </own>
  <opponent>
    <robot id="0" x="4300" y="0"/>
    <robot id="1" x="2400" y="1100"/>
    <robot id="2" x="2400" y="-1100"/>
    <robot id="3" x="1300" y="-500"/>
    <robot id="4" x="600" y="1300"/>
    <robot id="5" x="-1200" y="-200"/>
  </opponent>
</situation>
