<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Aggressive high press: the ball carrier is closed down at once and short
  passes through the middle are intercepted, but the space behind the
  pressing line, on the wings and in front of goal, is open; shots from
  distance are blocked. Best against it: plans that go round or behind the
  press, e.g. left-wing-overlap (left-wing-attack), through-ball-left/right-
  channel (counter-attack), wall-pass-edge-of-box-left/right (edge-of-box,
  crowded-box), left-byline-square-ball (byline-cutback).
  In the simulator: a keeper, two fast pressers with a short reaction on the
  ball carrier and a zone across the middle.
-->
<opponent name="high-press">
  <rule kind="pass" regions="8-10 18-20 68-70 78-80" success="0.85"/>
  <rule kind="pass" regions="29 39 49 59" success="0.75"/>
  <rule kind="pass" regions="17 27 57 67" success="0.7"/>
  <rule kind="pass" success="0.45"/>
  <rule kind="dribble" success="0.35"/>
  <rule kind="goalshot" regions="29 39 49 59" success="0.6"/>
  <rule kind="goalshot" success="0.3"/>
  <defence>
    <assign behaviour="keeper"/>
    <assign count="2" behaviour="press" speed="3000" reaction="0.15"/>
    <assign behaviour="zone" regions="34-36 44-46"/>
  </defence>
</opponent>
