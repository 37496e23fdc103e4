<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation "edge-of-box" for ssl-offense.planbase.xml.
  Attacking midfielder (own 3) on the ball at the edge of the box, left of
  centre, with space in front.

  Ball carrier: own robot 3 (ball 150 mm from its centre), region 38.
  Expected: 3 possibly applicable plans, 3 applicable (planbase order):
    wall-pass-edge-of-box-left     variant 1  A=3 B=4
    dribble-and-shoot-left-centre  variant 1  A=3
    long-range-shot                variant 1  A=3

  Own robots:
    0: keeper, region 41
    1: centre-back, region 42
    2: left back, region 23
    3: attacking midfielder, ball carrier, region 38
    4: striker, region 49
    5: left winger, region 8
    6: right winger, region 78
    7: midfielder, region 47
  Opponents:
    0: goalkeeper, region 40
    1: centre-back, region 29
    2: centre-back, region 59
    3: left back, region 68
    4: midfielder, region 17
    5: midfielder, region 46
    6: forward, region 24

  Oracle with the profiles in ../opponents/ (true success probability
  of the best applicable plan, the product of its actions' probabilities):
    high-press     wall-pass-edge-of-box-left  0.3375
    tight-marking  long-range-shot  0.4500
    weak-keeper    long-range-shot  0.8000
-->
<situation>
  <ball x="2400" y="450"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-3000" y="0"/>
    <robot id="2" region="23"/>
    <robot id="3" x="2250" y="450"/>
    <robot id="4" x="3200" y="-300"/>
    <robot id="5" x="2600" y="2400"/>
    <robot id="6" x="2500" y="-2300"/>
    <robot id="7" x="1000" y="-600"/>
  </own>
  <opponent>
    <robot id="0" x="4300" y="50"/>
    <robot id="1" x="3100" y="900"/>
    <robot id="2" x="3400" y="-1200"/>
    <robot id="3" x="2600" y="-1700"/>
    <robot id="4" x="1500" y="1700"/>
    <robot id="5" x="500" y="-700"/>
    <robot id="6" x="-1000" y="1000"/>
  </opponent>
</situation>
