<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Man-marking defence: every receiver in and around the box has a defender
  on his back, so passes into the box rarely arrive, but the markers leave
  the ball carrier room to dribble. Best against it: plans that dribble and
  shoot instead of passing into the box, e.g. left-wing-cut-inside-shot
  (left-wing-attack), right-wing-cut-inside-shot (right-wing-attack),
  counter-attack-central (central-buildup), counter-attack-left/right
  (counter-attack), long-range-shot (edge-of-box, crowded-box).
  In the simulator: a keeper and four markers close (250 mm) on the
  attackers nearest the goal; nobody presses the carrier.
-->
<opponent name="tight-marking">
  <rule kind="pass" regions="38 39 48 49" success="0.35"/>
  <rule kind="pass" regions="28-30 40 50 58-60" success="0.45"/>
  <rule kind="pass" success="0.65"/>
  <rule kind="dribble" regions="9 10 19 20 69 70 79 80" success="0.6"/>
  <rule kind="dribble" success="0.8"/>
  <rule kind="goalshot" regions="29 39 49 59" success="0.55"/>
  <rule kind="goalshot" success="0.45"/>
  <defence>
    <assign behaviour="keeper"/>
    <assign count="4" behaviour="mark" distance="250" speed="2500" reaction="0.2"/>
  </defence>
</opponent>
