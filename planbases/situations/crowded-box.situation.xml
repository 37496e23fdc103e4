<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation "crowded-box" for ssl-offense.planbase.xml.
  Midfielder (own 4) on the ball right of centre outside a packed box: four
  opponents in regions 39, 40, 49, 50.

  Ball carrier: own robot 4 (ball 128 mm from its centre), region 48.
  Expected: 3 possibly applicable plans, 2 applicable (planbase order):
    wall-pass-edge-of-box-right  variant 1  A=4 B=5
    long-range-shot              variant 2  A=4

  Not applicable although possibly applicable: dribble-and-shoot-right-
  centre (3 opponents in regions 39 49, max 1).

  Own robots:
    0: keeper, region 41
    1: centre-back, region 32
    2: centre-back, region 52
    3: midfielder, region 26
    4: midfielder, ball carrier, region 48
    5: striker, region 49
    6: left winger, region 18
    7: right winger, region 68
    8: midfielder, region 36
  Opponents:
    0: goalkeeper, region 50
    1: centre-back, region 39
    2: defender, region 39
    3: centre-back, region 49
    4: defender, region 59
    5: defender, region 29
    6: midfielder, region 37
    7: midfielder, region 67
    8: forward, region 45

  Oracle with the profiles in ../opponents/ (true success probability
  of the best applicable plan, the product of its actions' probabilities):
    high-press     wall-pass-edge-of-box-right  0.3375
    tight-marking  long-range-shot  0.4500
    weak-keeper    long-range-shot  0.8000
-->
<situation>
  <ball x="2350" y="-320"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-2800" y="300"/>
    <robot id="2" x="-2800" y="-800"/>
    <robot id="3" region="26"/>
    <robot id="4" x="2250" y="-400"/>
    <robot id="5" x="3100" y="-600"/>
    <robot id="6" x="2300" y="1900"/>
    <robot id="7" x="2400" y="-2000"/>
    <robot id="8" region="36"/>
  </own>
  <opponent>
    <robot id="0" x="4300" y="-50"/>
    <robot id="1" x="3350" y="500"/>
    <robot id="2" x="2800" y="200"/>
    <robot id="3" x="3350" y="-250"/>
    <robot id="4" x="3400" y="-1000"/>
    <robot id="5" x="3450" y="1100"/>
    <robot id="6" x="1500" y="600"/>
    <robot id="7" x="1300" y="-1500"/>
    <robot id="8" x="-500" y="0"/>
  </opponent>
</situation>
