<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  A keeper who guards his near post and the six-yard box but comes off his
  line badly: shots from column 8 (28 38 48 58) beat him, shots from close
  in (column 9) he smothers. Whether a shot works depends on where it is
  taken, so a Coach with one record for every goalshot (the paper) cannot
  learn it; context-aware records (the option context) can. Best against it: plans
  that shoot from column 8, e.g. left-underlap (left-wing-attack),
  long-ball-over-the-top (counter-attack), long-range-shot (edge-of-box).
  In the simulator: a keeper who hugs his line (60 mm off it) and reacts
  late, one marker, the rest standing.
-->
<opponent name="near-post-keeper">
  <rule kind="goalshot" regions="28 38 48 58" success="0.85"/>
  <rule kind="goalshot" regions="29 39 49 59" success="0.15"/>
  <rule kind="goalshot" success="0.5"/>
  <rule kind="pass" regions="29 39 49 59" success="0.9"/>
  <rule kind="pass" success="0.6"/>
  <rule kind="dribble" success="0.7"/>
  <defence>
    <assign behaviour="keeper" distance="60" speed="1800" reaction="0.3"/>
    <assign behaviour="mark"/>
  </defence>
</opponent>
