<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Solid outfield defenders who win most one-on-ones, behind them a goalkeeper
  who is slow to react to shots from distance. Best against it: plans that
  pass and shoot early from columns 8 and 9 rather than dribble, e.g.
  left-underlap (left-wing-attack), central-buildup-through-pivot
  (central-buildup), long-ball-over-the-top (counter-attack), long-range-shot
  (edge-of-box, crowded-box).
  In the simulator: a slow keeper with a long reaction; a presser and two
  markers that win their duels.
-->
<opponent name="weak-keeper">
  <rule kind="goalshot" regions="28 38 48 58" success="0.8"/>
  <rule kind="goalshot" regions="18 68" success="0.6"/>
  <rule kind="goalshot" success="0.7"/>
  <rule kind="dribble" success="0.4"/>
  <rule kind="pass" success="0.65"/>
  <defence>
    <assign behaviour="keeper" speed="1200" reaction="0.45"/>
    <assign behaviour="press" speed="2800" reaction="0.15"/>
    <assign count="2" behaviour="mark" speed="2800" reaction="0.15"/>
  </defence>
</opponent>
