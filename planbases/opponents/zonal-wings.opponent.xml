<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  A zonal defence packed into the middle: passes out to the wings (rows 1-2
  and 7-8) arrive, passes into the centre are cut out; dribbles into the
  box's edge (column 9) run into the block, elsewhere they go through;
  shots are good only from the centre of the box (39 49). Success depends
  on the region for every kind of action: what context-aware records
  (the option context) are for.
  In the simulator: a keeper and three zones in the middle in front of the
  box, so that the wings stay open as the rules say.
-->
<opponent name="zonal-wings">
  <rule kind="pass" regions="1-20 61-80" success="0.9"/>
  <rule kind="pass" success="0.35"/>
  <rule kind="dribble" regions="29 39 49 59" success="0.25"/>
  <rule kind="dribble" success="0.8"/>
  <rule kind="goalshot" regions="39 49" success="0.75"/>
  <rule kind="goalshot" success="0.4"/>
  <defence>
    <assign behaviour="keeper"/>
    <assign behaviour="zone" regions="27-29 37-39"/>
    <assign behaviour="zone" regions="47-49 57-59"/>
    <assign behaviour="zone" regions="35-36 45-46"/>
  </defence>
</opponent>
