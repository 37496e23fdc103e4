<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation "right-wing-attack" for ssl-offense.planbase.xml.
  Right winger (own 4, given explicitly) deep on the right touchline near
  the byline; robots placed by region.

  Ball carrier: own robot 4 (given by <ballcarrier>), region 69.
  Expected: 2 possibly applicable plans, 2 applicable (planbase order):
    right-wing-cut-inside-shot  variant 1  A=4
    right-byline-cutback        variant 1  A=4 B=5

  Own robots:
    0: keeper, region 41
    1: centre-back, region 32
    2: centre-back, region 52
    3: right midfielder, region 57
    4: right winger, ball carrier, region 69
    5: striker, region 49
    6: second forward, region 38
    7: right back, region 77
  Opponents:
    0: goalkeeper, region 50
    1: centre-back, region 39
    2: centre-back, region 59
    3: left back, at the byline, region 80
    4: midfielder, region 47
    5: midfielder, region 26
    6: forward, region 24

  Oracle with the profiles in ../opponents/ (true success probability
  of the best applicable plan, the product of its actions' probabilities):
    high-press     right-wing-cut-inside-shot  0.2100
    tight-marking  right-wing-cut-inside-shot  0.4400
    weak-keeper    right-wing-cut-inside-shot  0.2800
-->
<situation>
  <ball x="3150" y="-1700"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" region="32"/>
    <robot id="2" region="52"/>
    <robot id="3" region="57"/>
    <robot id="4" region="69"/>
    <robot id="5" region="49"/>
    <robot id="6" region="38"/>
    <robot id="7" region="77"/>
  </own>
  <opponent>
    <robot id="0" x="4300" y="-100"/>
    <robot id="1" region="39"/>
    <robot id="2" x="3300" y="-900"/>
    <robot id="3" region="80"/>
    <robot id="4" region="47"/>
    <robot id="5" region="26"/>
    <robot id="6" region="24"/>
  </opponent>
  <ballcarrier id="4"/>
</situation>
