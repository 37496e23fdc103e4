<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation "central-buildup" for ssl-offense.planbase.xml.
  Centre-back (own 1) on the ball left of the halfway line against a set
  defence.

  Ball carrier: own robot 1 (ball 100 mm from its centre), region 44.
  Expected: 5 possibly applicable plans, 2 applicable (planbase order):
    central-buildup-through-pivot  variant 1  A=1 B=3 C=4 D=5
    counter-attack-central         variant 1  A=1 B=4

  Not applicable although possibly applicable: long-ball-over-the-top (no
  own robot in 48 49; 2 opponents in 48 49 58 59, max 1), counter-attack-
  left (no own robot in 17 18 27 28; 2 opponents in 27-29 37-39, max 1),
  counter-attack-right (2 opponents in 47-49 57-59, max 1).

  Own robots:
    0: keeper, region 41
    1: centre-back, ball carrier, region 44
    2: centre-back, region 24
    3: pivot, region 35
    4: advanced midfielder, region 47
    5: striker, region 39
    6: left winger, region 7
    7: right midfielder, region 57
    8: right back, region 65
  Opponents:
    0: goalkeeper, region 50
    1: centre-back, region 39
    2: centre-back, region 49
    3: right back, region 19
    4: left back, region 69
    5: midfielder, region 28
    6: midfielder, region 58
    7: forward, region 25

  Oracle with the profiles in ../opponents/ (true success probability
  of the best applicable plan, the product of its actions' probabilities):
    high-press     counter-attack-central  0.0945
    tight-marking  counter-attack-central  0.2860
    weak-keeper    central-buildup-through-pivot  0.1922
-->
<situation>
  <ball x="-1250" y="-400"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-1350" y="-400"/>
    <robot id="2" x="-1400" y="1500"/>
    <robot id="3" x="-450" y="300"/>
    <robot id="4" x="1300" y="-300"/>
    <robot id="5" x="2900" y="300"/>
    <robot id="6" x="1400" y="2400"/>
    <robot id="7" x="1400" y="-1100"/>
    <robot id="8" x="-500" y="-2000"/>
  </own>
  <opponent>
    <robot id="0" x="4300" y="0"/>
    <robot id="1" x="3300" y="700"/>
    <robot id="2" x="3300" y="-700"/>
    <robot id="3" x="2900" y="1800"/>
    <robot id="4" x="2900" y="-1800"/>
    <robot id="5" x="1800" y="800"/>
    <robot id="6" x="1900" y="-900"/>
    <robot id="7" x="-200" y="1200"/>
  </opponent>
</situation>
