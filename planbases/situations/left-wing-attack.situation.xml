<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation "left-wing-attack" for ssl-offense.planbase.xml.
  Left winger (own 5) on the ball at the left touchline in the opponent
  half; striker at the edge of the box.

  Ball carrier: own robot 5 (ball 80 mm from its centre), region 18.
  Expected: 5 possibly applicable plans, 4 applicable (planbase order):
    left-wing-cross            variant 1  A=5 B=6
    left-wing-overlap          variant 1  A=5 B=3 C=6
    left-underlap              variant 1  A=5 B=4
    left-wing-cut-inside-shot  variant 1  A=5

  Not applicable although possibly applicable: overload-left-then-switch
  (only 2 own robots in regions 7 8 16-18, it needs at least 3, and no
  opponent is there, it needs at least 2).

  Own robots:
    0: keeper, region 41
    1: centre-back, region 32
    2: centre-back, region 42
    3: left back, region 16
    4: midfielder, region 27
    5: left winger, ball carrier, region 18
    6: striker, region 39
    7: right winger, region 68
  Opponents:
    0: goalkeeper, region 40
    1: centre-back, region 29
    2: centre-back, region 49
    3: right back, region 9
    4: midfielder, region 47
    5: midfielder, region 66
    6: forward, region 25

  Oracle with the profiles in ../opponents/ (true success probability
  of the best applicable plan, the product of its actions' probabilities):
    high-press     left-wing-overlap  0.3825
    tight-marking  left-wing-cut-inside-shot  0.4400
    weak-keeper    left-underlap  0.5200
-->
<situation>
  <ball x="2380" y="1850"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-2800" y="400"/>
    <robot id="2" x="-2800" y="-600"/>
    <robot id="3" x="450" y="2000"/>
    <robot id="4" x="1300" y="1100"/>
    <robot id="5" x="2300" y="1850"/>
    <robot id="6" x="3100" y="300"/>
    <robot id="7" x="2000" y="-1900"/>
  </own>
  <opponent>
    <robot id="0" x="4300" y="100"/>
    <robot id="1" x="3500" y="900"/>
    <robot id="2" x="3400" y="-500"/>
    <robot id="3" x="2900" y="2600"/>
    <robot id="4" x="1200" y="-300"/>
    <robot id="5" x="500" y="-1500"/>
    <robot id="6" x="-500" y="800"/>
  </opponent>
</situation>
