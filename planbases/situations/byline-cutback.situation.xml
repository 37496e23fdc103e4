<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation "byline-cutback" for ssl-offense.planbase.xml.
  Left winger (own 3) has reached the left corner of the field at the
  byline; forwards arriving in front of goal.

  Ball carrier: own robot 3 (given by <ballcarrier>), region 10.
  Expected: 2 possibly applicable plans, 2 applicable (planbase order):
    left-byline-cutback      variant 2  A=3 B=4
    left-byline-square-ball  variant 1  A=3 B=4

  Other consistent bindings exist: left-byline-cutback could also bind B=5
  (region 28), left-byline-square-ball B=6 (region 49); the bindings above
  are the first ones in document order of the robots.

  Own robots:
    0: keeper, region 41
    1: centre-back, region 33
    2: centre-back, region 53
    3: left winger, ball carrier, region 10
    4: striker, region 39
    5: midfielder, region 28
    6: right winger at the far post, region 49
    7: midfielder, region 46
  Opponents:
    0: goalkeeper, region 40
    1: defender, region 19
    2: defender, region 59
    3: midfielder, region 18
    4: midfielder, region 48
    5: midfielder, region 37
    6: forward, region 55

  Oracle with the profiles in ../opponents/ (true success probability
  of the best applicable plan, the product of its actions' probabilities):
    high-press     left-byline-square-ball  0.4500
    tight-marking  left-byline-square-ball  0.1925
    weak-keeper    left-byline-square-ball  0.4550
-->
<situation>
  <ball x="3950" y="2500"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-2500" y="600"/>
    <robot id="2" x="-2500" y="-900"/>
    <robot id="3" x="4000" y="2550"/>
    <robot id="4" x="3100" y="300"/>
    <robot id="5" x="2400" y="1000"/>
    <robot id="6" x="3200" y="-500"/>
    <robot id="7" region="46"/>
  </own>
  <opponent>
    <robot id="0" x="4250" y="450"/>
    <robot id="1" x="3300" y="2000"/>
    <robot id="2" x="3400" y="-1100"/>
    <robot id="3" x="2600" y="1900"/>
    <robot id="4" x="2000" y="-600"/>
    <robot id="5" x="1000" y="300"/>
    <robot id="6" x="-600" y="-1200"/>
  </opponent>
  <ballcarrier id="3"/>
</situation>
