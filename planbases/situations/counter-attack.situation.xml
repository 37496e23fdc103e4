<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Situation "counter-attack" for ssl-offense.planbase.xml.
  Ball won in midfield (own 2, right of centre): only two defenders and the
  goalkeeper are behind the ball.

  Ball carrier: own robot 2 (ball 112 mm from its centre), region 45.
  Expected: 6 possibly applicable plans, 6 applicable (planbase order):
    through-ball-left-channel   variant 1  A=2 B=3
    through-ball-right-channel  variant 1  A=2 B=4
    long-ball-over-the-top      variant 2  A=2 B=5
    counter-attack-left         variant 1  A=2 B=3
    counter-attack-right        variant 1  A=2 B=4
    counter-attack-central      variant 1  A=2 B=5

  Other consistent bindings exist: through-ball-right-channel and counter-
  attack-right could also bind B=6 (region 57); the binding above is the
  first one in document order of the robots.

  Own robots:
    0: keeper, region 41
    1: centre-back, region 32
    2: midfielder, ball carrier, region 45
    3: left forward, region 17
    4: right forward, region 67
    5: striker, region 48
    6: midfielder, region 57
  Opponents:
    0: goalkeeper, region 50
    1: centre-back, region 39
    2: centre-back, region 59
    3: midfielder, region 34
    4: forward, region 53
    5: midfielder, region 15
    6: midfielder, region 76
    7: forward, region 22

  Oracle with the profiles in ../opponents/ (true success probability
  of the best applicable plan, the product of its actions' probabilities):
    high-press     through-ball-left-channel = through-ball-right-channel  0.4500
    tight-marking  counter-attack-left = counter-attack-right  0.2860
    weak-keeper    long-ball-over-the-top  0.5200
-->
<situation>
  <ball x="-350" y="-250"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="1" x="-3000" y="500"/>
    <robot id="2" x="-450" y="-300"/>
    <robot id="3" x="1500" y="1700"/>
    <robot id="4" x="1600" y="-1800"/>
    <robot id="5" x="2200" y="-500"/>
    <robot id="6" x="1000" y="-1000"/>
  </own>
  <opponent>
    <robot id="0" x="4300" y="0"/>
    <robot id="1" x="3000" y="300"/>
    <robot id="2" x="2800" y="-1000"/>
    <robot id="3" x="-1500" y="500"/>
    <robot id="4" x="-2000" y="-1000"/>
    <robot id="5" x="-800" y="1800"/>
    <robot id="6" x="200" y="-2500"/>
    <robot id="7" region="22"/>
  </opponent>
</situation>
