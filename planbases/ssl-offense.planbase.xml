<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<planbase name="SSL offense" format="1">
  <description>Offensive plays for an SSL Division B team attacking to the right (+x). "Left" is the attacking left, the top of the field as drawn (rows 1-2); "right" is the bottom (rows 7-8).</description>
  <plan name="left-wing-cross">
    <description>Left winger carries the ball towards the byline and crosses to the striker arriving in front of goal.</description>
    <variant>
      <ballcarrier role="A" regions="6-8 16-18"/>
      <player role="B" regions="38 39 48 49"/>
      <opponents regions="19 20" max="1"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="26 27"/>
      <player role="B" regions="38 39 48 49"/>
      <free role="A"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="19"/>
        <move role="B" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="19"/>
        <player role="B" regions="39"/>
        <passlinefree from="A" to="B"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="39"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="right-wing-cross">
    <description>Right winger carries the ball towards the byline and crosses to the striker arriving in front of goal.</description>
    <variant>
      <ballcarrier role="A" regions="66-68 76-78"/>
      <player role="B" regions="38 39 48 49"/>
      <opponents regions="69 70" max="1"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="56 57"/>
      <player role="B" regions="38 39 48 49"/>
      <free role="A"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="69"/>
        <move role="B" to="49"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="69"/>
        <player role="B" regions="49"/>
        <passlinefree from="A" to="B"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="49"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="left-wing-overlap">
    <description>Left full-back overlaps outside the winger, receives down the line and squares it for the striker.</description>
    <variant>
      <ballcarrier role="A" regions="17 18"/>
      <player role="B" regions="5-7 15 16"/>
      <player role="C" regions="38 39 48 49"/>
      <free role="B" radius="400"/>
    </variant>
    <step>
      <actions>
        <move role="B" to="19"/>
        <move role="C" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="17 18"/>
        <player role="B" regions="19"/>
        <passlinefree from="A" to="B"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="19"/>
        <player role="C" regions="39"/>
        <passlinefree from="B" to="C" clearance="150"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="39"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="right-wing-overlap">
    <description>Right full-back overlaps outside the winger, receives down the line and squares it for the striker.</description>
    <variant>
      <ballcarrier role="A" regions="67 68"/>
      <player role="B" regions="65 66 75-77"/>
      <player role="C" regions="38 39 48 49"/>
      <free role="B" radius="400"/>
    </variant>
    <step>
      <actions>
        <move role="B" to="69"/>
        <move role="C" to="49"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="67 68"/>
        <player role="B" regions="69"/>
        <passlinefree from="A" to="B"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="69"/>
        <player role="C" regions="49"/>
        <passlinefree from="B" to="C" clearance="150"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="49"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="left-underlap">
    <description>A midfielder runs inside the left winger into the half-space, takes the pass and shoots.</description>
    <variant>
      <ballcarrier role="A" regions="7 8 17 18"/>
      <player role="B" regions="26 27 36 37"/>
      <free role="B" radius="400"/>
    </variant>
    <step>
      <actions>
        <move role="B" to="28"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="7 8 17 18"/>
        <player role="B" regions="28"/>
        <passlinefree from="A" to="B"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="28"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="right-underlap">
    <description>A midfielder runs inside the right winger into the half-space, takes the pass and shoots.</description>
    <variant>
      <ballcarrier role="A" regions="67 68 77 78"/>
      <player role="B" regions="46 47 56 57"/>
      <free role="B" radius="400"/>
    </variant>
    <step>
      <actions>
        <move role="B" to="58"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="67 68 77 78"/>
        <player role="B" regions="58"/>
        <passlinefree from="A" to="B"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="58"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="left-wing-cut-inside-shot">
    <description>Inverted left winger cuts inside from the touchline onto the stronger foot and shoots.</description>
    <variant>
      <ballcarrier role="A" regions="18 19"/>
      <free role="A" radius="600"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="8 9"/>
      <free role="A"/>
      <opponents regions="28 29" max="0"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="29"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="29"/>
        <opponents regions="39 49" max="2"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="right-wing-cut-inside-shot">
    <description>Inverted right winger cuts inside from the touchline onto the stronger foot and shoots.</description>
    <variant>
      <ballcarrier role="A" regions="68 69"/>
      <free role="A" radius="600"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="78 79"/>
      <free role="A"/>
      <opponents regions="58 59" max="0"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="59"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="59"/>
        <opponents regions="39 49" max="2"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="left-byline-cutback">
    <description>Left winger reaches the byline and cuts the ball back to a runner arriving at the edge of the box.</description>
    <variant>
      <ballcarrier role="A" regions="9 19"/>
      <player role="B" regions="28 29 38 39"/>
      <opponents regions="20" max="1"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="10"/>
      <player role="B" regions="28 29 38 39"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="20"/>
        <move role="B" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="20"/>
        <player role="B" regions="39"/>
        <passlinefree from="A" to="B" clearance="150"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="39"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="right-byline-cutback">
    <description>Right winger reaches the byline and cuts the ball back to a runner arriving at the edge of the box.</description>
    <variant>
      <ballcarrier role="A" regions="69 79"/>
      <player role="B" regions="48 49 58 59"/>
      <opponents regions="70" max="1"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="80"/>
      <player role="B" regions="48 49 58 59"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="70"/>
        <move role="B" to="49"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="70"/>
        <player role="B" regions="49"/>
        <passlinefree from="A" to="B" clearance="150"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="49"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="left-byline-square-ball">
    <description>Winger already on the left byline squares the ball across the goal mouth for a tap-in.</description>
    <variant>
      <ballcarrier role="A" regions="10 20"/>
      <player role="B" regions="39 49"/>
      <passlinefree from="A" to="B" clearance="150"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="39 49"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="right-byline-square-ball">
    <description>Winger already on the right byline squares the ball across the goal mouth for a tap-in.</description>
    <variant>
      <ballcarrier role="A" regions="70 80"/>
      <player role="B" regions="39 49"/>
      <passlinefree from="A" to="B" clearance="150"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="39 49"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="left-wing-release">
    <description>Defender plays the ball up the left touchline; the winger carries it on and crosses to a forward.</description>
    <variant>
      <ballcarrier role="A" regions="4 5 14 15"/>
      <player role="B" regions="7 8 17 18"/>
      <passlinefree from="A" to="B" clearance="300"/>
      <opponents regions="6-8 16-18" max="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="7 8 17 18"/>
      </conditions>
      <actions>
        <dribble role="B" to="19"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="19"/>
        <player role="C" regions="38 39 48 49"/>
        <passlinefree from="B" to="C"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="38 39 48 49"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="right-wing-release">
    <description>Defender plays the ball up the right touchline; the winger carries it on and crosses to a forward.</description>
    <variant>
      <ballcarrier role="A" regions="64 65 74 75"/>
      <player role="B" regions="67 68 77 78"/>
      <passlinefree from="A" to="B" clearance="300"/>
      <opponents regions="66-68 76-78" max="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="67 68 77 78"/>
      </conditions>
      <actions>
        <dribble role="B" to="69"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="69"/>
        <player role="C" regions="38 39 48 49"/>
        <passlinefree from="B" to="C"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="38 39 48 49"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="overload-left-then-switch">
    <description>Draw the defence onto an overloaded left wing, switch to the isolated right winger and cut back.</description>
    <variant>
      <ballcarrier role="A" regions="17 18"/>
      <player role="B" regions="67 68 77 78"/>
      <player role="C" regions="38 39 48 49"/>
      <passlinefree from="A" to="B" clearance="300"/>
      <teammates regions="7 8 16-18" min="3"/>
      <opponents regions="7 8 16-18" min="2"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
        <move role="C" to="49"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="67 68 77 78"/>
      </conditions>
      <actions>
        <dribble role="B" to="69"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="69"/>
        <player role="C" regions="49"/>
        <passlinefree from="B" to="C"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="49"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="overload-right-then-switch">
    <description>Draw the defence onto an overloaded right wing, switch to the isolated left winger and cut back.</description>
    <variant>
      <ballcarrier role="A" regions="67 68"/>
      <player role="B" regions="7 8 17 18"/>
      <player role="C" regions="38 39 48 49"/>
      <passlinefree from="A" to="B" clearance="300"/>
      <teammates regions="66-68 77 78" min="3"/>
      <opponents regions="66-68 77 78" min="2"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
        <move role="C" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="7 8 17 18"/>
      </conditions>
      <actions>
        <dribble role="B" to="19"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="19"/>
        <player role="C" regions="39"/>
        <passlinefree from="B" to="C"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="39"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="switch-of-play-left-to-right">
    <description>Long diagonal from the left to the unmarked right winger, who plays it straight into the box.</description>
    <variant>
      <ballcarrier role="A" regions="14-16 24-26"/>
      <player role="B" regions="66-68 76-78"/>
      <player role="C" regions="48 49 58 59"/>
      <passlinefree from="A" to="B" clearance="300"/>
      <free role="B" radius="800"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="4-6"/>
      <player role="B" regions="66-68 76-78"/>
      <player role="C" regions="48 49 58 59"/>
      <passlinefree from="A" to="B" clearance="300"/>
      <opponents regions="56-58 66-68" max="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="66-68 76-78"/>
        <player role="C" regions="48 49 58 59"/>
        <passlinefree from="B" to="C"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="48 49 58 59"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="switch-of-play-right-to-left">
    <description>Long diagonal from the right to the unmarked left winger, who plays it straight into the box.</description>
    <variant>
      <ballcarrier role="A" regions="54-56 64-66"/>
      <player role="B" regions="6-8 16-18"/>
      <player role="C" regions="28 29 38 39"/>
      <passlinefree from="A" to="B" clearance="300"/>
      <free role="B" radius="800"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="74-76"/>
      <player role="B" regions="6-8 16-18"/>
      <player role="C" regions="28 29 38 39"/>
      <passlinefree from="A" to="B" clearance="300"/>
      <opponents regions="16-18 26-28" max="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="6-8 16-18"/>
        <player role="C" regions="28 29 38 39"/>
        <passlinefree from="B" to="C"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="28 29 38 39"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="far-post-diagonal-from-left">
    <description>Diagonal ball from the left half-space to the far-post runner, finished first time.</description>
    <variant>
      <ballcarrier role="A" regions="16 17 26 27"/>
      <player role="B" regions="49 59"/>
      <passlinefree from="A" to="B" clearance="250"/>
      <opponents regions="48 49 58 59" max="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="49 59"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="far-post-diagonal-from-right">
    <description>Diagonal ball from the right half-space to the far-post runner, finished first time.</description>
    <variant>
      <ballcarrier role="A" regions="56 57 66 67"/>
      <player role="B" regions="29 39"/>
      <passlinefree from="A" to="B" clearance="250"/>
      <opponents regions="28 29 38 39" max="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="29 39"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="through-ball-central">
    <description>Striker spins in behind the centre-backs and runs onto a through ball from midfield.</description>
    <variant>
      <ballcarrier role="A" regions="36 37 46 47"/>
      <player role="B" regions="38 48"/>
      <free role="B" radius="400"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="26 27"/>
      <player role="B" regions="38 48"/>
      <passlinefree from="A" to="B" clearance="250"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="56 57"/>
      <player role="B" regions="38 48"/>
      <passlinefree from="A" to="B" clearance="250"/>
    </variant>
    <step>
      <actions>
        <move role="B" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="26 27 36 37 46 47 56 57"/>
        <player role="B" regions="39"/>
        <passlinefree from="A" to="B"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="39"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="through-ball-left-channel">
    <description>Central playmaker splits full-back and centre-back with a through ball into the left channel.</description>
    <variant>
      <ballcarrier role="A" regions="35 36 45 46"/>
      <player role="B" regions="17 18 27"/>
      <opponents regions="19 29" max="1"/>
    </variant>
    <step>
      <actions>
        <move role="B" to="29"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="35 36 45 46"/>
        <player role="B" regions="29"/>
        <passlinefree from="A" to="B" clearance="250"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="29"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="through-ball-right-channel">
    <description>Central playmaker splits full-back and centre-back with a through ball into the right channel.</description>
    <variant>
      <ballcarrier role="A" regions="35 36 45 46"/>
      <player role="B" regions="57 67 68"/>
      <opponents regions="59 69" max="1"/>
    </variant>
    <step>
      <actions>
        <move role="B" to="59"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="35 36 45 46"/>
        <player role="B" regions="59"/>
        <passlinefree from="A" to="B" clearance="250"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="59"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="long-ball-over-the-top">
    <description>Lofted ball from deep over a high defensive line for the striker to run onto and finish.</description>
    <variant>
      <ballcarrier role="A" regions="24 25 34 35"/>
      <player role="B" regions="38 39"/>
      <free role="B" radius="600"/>
      <opponents regions="28 29 38 39" max="1"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="44 45 54 55"/>
      <player role="B" regions="48 49"/>
      <free role="B" radius="600"/>
      <opponents regions="48 49 58 59" max="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="38 39 48 49"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="one-two-central">
    <description>Give-and-go through the middle: into the striker's feet, run past the marker, take the return and shoot.</description>
    <variant>
      <ballcarrier role="A" regions="37 47"/>
      <player role="B" regions="38 48"/>
      <passlinefree from="A" to="B" clearance="150"/>
      <teammates regions="39" max="0"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
        <move role="A" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="38 48"/>
        <player role="A" regions="39"/>
        <passlinefree from="B" to="A"/>
      </conditions>
      <actions>
        <pass from="B" to="A"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="39"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="double-one-two-central">
    <description>Two quick wall passes between the same pair to play through a compact midfield block.</description>
    <variant>
      <ballcarrier role="A" regions="36 46"/>
      <player role="B" regions="37 47"/>
      <passlinefree from="A" to="B" clearance="150"/>
      <opponents regions="37 38 47 48" min="1" max="3"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
        <move role="A" to="38"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="37 47"/>
        <player role="A" regions="38"/>
        <passlinefree from="B" to="A"/>
      </conditions>
      <actions>
        <pass from="B" to="A"/>
        <move role="B" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="38"/>
        <player role="B" regions="39"/>
        <passlinefree from="A" to="B"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="39"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="one-two-left-half-space">
    <description>Wall pass off the left winger: play it into feet, spin in behind and shoot from the half-space.</description>
    <variant>
      <ballcarrier role="A" regions="26 27"/>
      <player role="B" regions="17 18"/>
      <passlinefree from="A" to="B"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
        <move role="A" to="28"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="17 18"/>
        <player role="A" regions="28"/>
        <passlinefree from="B" to="A"/>
      </conditions>
      <actions>
        <pass from="B" to="A"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="28"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="one-two-right-half-space">
    <description>Wall pass off the right winger: play it into feet, spin in behind and shoot from the half-space.</description>
    <variant>
      <ballcarrier role="A" regions="56 57"/>
      <player role="B" regions="67 68"/>
      <passlinefree from="A" to="B"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
        <move role="A" to="58"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="67 68"/>
        <player role="A" regions="58"/>
        <passlinefree from="B" to="A"/>
      </conditions>
      <actions>
        <pass from="B" to="A"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="58"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="wall-pass-edge-of-box-left">
    <description>Quick wall pass off the striker at the edge of the box to get round the defender and into a shooting lane on the left.</description>
    <variant>
      <ballcarrier role="A" regions="28 38"/>
      <player role="B" regions="39 49"/>
      <passlinefree from="A" to="B" clearance="150"/>
      <opponents regions="29 39 40" min="1" max="3"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
        <move role="A" to="29"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="39 49"/>
        <player role="A" regions="29"/>
        <passlinefree from="B" to="A" clearance="150"/>
      </conditions>
      <actions>
        <pass from="B" to="A"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="29"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="wall-pass-edge-of-box-right">
    <description>Quick wall pass off the striker at the edge of the box to get round the defender and into a shooting lane on the right.</description>
    <variant>
      <ballcarrier role="A" regions="48 58"/>
      <player role="B" regions="39 49"/>
      <passlinefree from="A" to="B" clearance="150"/>
      <opponents regions="49 50 59" min="1" max="3"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
        <move role="A" to="59"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="39 49"/>
        <player role="A" regions="59"/>
        <passlinefree from="B" to="A" clearance="150"/>
      </conditions>
      <actions>
        <pass from="B" to="A"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="59"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="third-man-run-left">
    <description>Pass into the left winger, who lays it inside for a third player bursting into the channel.</description>
    <variant>
      <ballcarrier role="A" regions="24-26"/>
      <player role="B" regions="16 17"/>
      <passlinefree from="A" to="B" clearance="250"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="16 17"/>
        <player role="C" regions="27 28"/>
        <passlinefree from="B" to="C" clearance="250"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="27 28"/>
      </conditions>
      <actions>
        <dribble role="C" to="38"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="38"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="third-man-run-right">
    <description>Pass into the right winger, who lays it inside for a third player bursting into the channel.</description>
    <variant>
      <ballcarrier role="A" regions="54-56"/>
      <player role="B" regions="66 67"/>
      <passlinefree from="A" to="B" clearance="250"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="66 67"/>
        <player role="C" regions="57 58"/>
        <passlinefree from="B" to="C" clearance="250"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="57 58"/>
      </conditions>
      <actions>
        <dribble role="C" to="48"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="48"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="central-buildup-through-pivot">
    <description>Centre-back finds the pivot, who sets the advanced midfielder turning between the lines to slip in the striker.</description>
    <variant>
      <ballcarrier role="A" regions="24 34 44 54"/>
      <player role="B" regions="35 45"/>
      <player role="C" regions="36 37 46 47"/>
      <player role="D" regions="38 39 48 49"/>
      <passlinefree from="A" to="B"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="35 45"/>
        <player role="C" regions="36 37 46 47"/>
        <passlinefree from="B" to="C"/>
        <free role="C" radius="400"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="36 37 46 47"/>
        <player role="D" regions="38 39 48 49"/>
        <passlinefree from="C" to="D"/>
      </conditions>
      <actions>
        <pass from="C" to="D"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="D" regions="38 39 48 49"/>
      </conditions>
      <actions>
        <goalshot role="D"/>
      </actions>
    </step>
  </plan>
  <plan name="hold-up-and-lay-off">
    <description>Striker holds the ball up with the back to goal and lays it off to a midfielder arriving for a shot.</description>
    <variant>
      <ballcarrier role="A" regions="36 46"/>
      <player role="B" regions="38 48"/>
      <passlinefree from="A" to="B"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="38 48"/>
        <player role="C" regions="27 28 57 58"/>
        <passlinefree from="B" to="C"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="27 28 57 58"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="escape-the-press-left">
    <description>Under pressure on the left, the defender plays inside to a free midfielder who drives forward and finds the forward.</description>
    <variant>
      <ballcarrier role="A" regions="4 5 14 15"/>
      <player role="B" regions="25 26 35"/>
      <player role="C" regions="28 29 38 39"/>
      <free role="B" radius="500"/>
      <opponents regions="4-6 14-16" min="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="25 26 35"/>
        <free role="B"/>
      </conditions>
      <actions>
        <dribble role="B" to="27"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="27"/>
        <player role="C" regions="28 29 38 39"/>
        <passlinefree from="B" to="C"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="28 29 38 39"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="escape-the-press-right">
    <description>Under pressure on the right, the defender plays inside to a free midfielder who drives forward and finds the forward.</description>
    <variant>
      <ballcarrier role="A" regions="64 65 74 75"/>
      <player role="B" regions="45 55 56"/>
      <player role="C" regions="48 49 58 59"/>
      <free role="B" radius="500"/>
      <opponents regions="64-66 74-76" min="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="45 55 56"/>
        <free role="B"/>
      </conditions>
      <actions>
        <dribble role="B" to="57"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="57"/>
        <player role="C" regions="48 49 58 59"/>
        <passlinefree from="B" to="C"/>
      </conditions>
      <actions>
        <pass from="B" to="C"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="C" regions="48 49 58 59"/>
      </conditions>
      <actions>
        <goalshot role="C"/>
      </actions>
    </step>
  </plan>
  <plan name="counter-attack-left">
    <description>Win the ball in midfield and release the left forward early, before the defence is set.</description>
    <variant>
      <ballcarrier role="A" regions="34 35 44 45"/>
      <player role="B" regions="17 18 27 28"/>
      <free role="B" radius="700"/>
      <opponents regions="27-29 37-39" max="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="17 18 27 28"/>
      </conditions>
      <actions>
        <dribble role="B" to="29"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="29"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="counter-attack-right">
    <description>Win the ball in midfield and release the right forward early, before the defence is set.</description>
    <variant>
      <ballcarrier role="A" regions="34 35 44 45"/>
      <player role="B" regions="57 58 67 68"/>
      <free role="B" radius="700"/>
      <opponents regions="47-49 57-59" max="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="57 58 67 68"/>
      </conditions>
      <actions>
        <dribble role="B" to="59"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="59"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="counter-attack-central">
    <description>Fast vertical pass from midfield into the striker, who runs at the last defender and shoots.</description>
    <variant>
      <ballcarrier role="A" regions="34-36 44-46"/>
      <player role="B" regions="37 38 47 48"/>
      <passlinefree from="A" to="B"/>
      <opponents regions="37-39 47-49" max="2"/>
      <teammates regions="27 28 57 58" min="1"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="37 38 47 48"/>
      </conditions>
      <actions>
        <dribble role="B" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="39"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="midfield-carry-left">
    <description>Midfielder with space in front carries the ball up the left half-space and shoots from distance.</description>
    <variant>
      <ballcarrier role="A" regions="25 26"/>
      <free role="A" radius="800"/>
      <opponents regions="27 28" max="0"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="27"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="27"/>
        <free role="A"/>
      </conditions>
      <actions>
        <dribble role="A" to="28"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="28"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="midfield-carry-right">
    <description>Midfielder with space in front carries the ball up the right half-space and shoots from distance.</description>
    <variant>
      <ballcarrier role="A" regions="55 56"/>
      <free role="A" radius="800"/>
      <opponents regions="57 58" max="0"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="57"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="57"/>
        <free role="A"/>
      </conditions>
      <actions>
        <dribble role="A" to="58"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="58"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="dribble-and-shoot-left-centre">
    <description>Ball carrier in space left of centre drives at the defence and shoots from the edge of the box.</description>
    <variant>
      <ballcarrier role="A" regions="37 38"/>
      <free role="A" radius="700"/>
      <opponents regions="39 49" max="1"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="27 28"/>
      <free role="A"/>
      <teammates regions="48 49" min="1"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="39"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="dribble-and-shoot-right-centre">
    <description>Ball carrier in space right of centre drives at the defence and shoots from the edge of the box.</description>
    <variant>
      <ballcarrier role="A" regions="47 48"/>
      <free role="A" radius="700"/>
      <opponents regions="39 49" max="1"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="57 58"/>
      <free role="A"/>
      <teammates regions="38 39" min="1"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="49"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="49"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="edge-of-box-lay-off">
    <description>Forward crowded out in front of goal lays the ball back to a team-mate arriving outside the box.</description>
    <variant>
      <ballcarrier role="A" regions="39 49"/>
      <player role="B" regions="28 38 48 58"/>
      <passlinefree from="A" to="B" clearance="150"/>
      <opponents regions="39 40 49 50" min="2"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="28 38 48 58"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="long-range-shot">
    <description>Shot from distance when the carrier has a clear sight of goal, or when the box is packed.</description>
    <variant>
      <ballcarrier role="A" regions="38 48"/>
      <free role="A" radius="400"/>
      <opponents regions="39 49" max="0"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="28 38 48 58"/>
      <opponents regions="39 40 49 50" min="3"/>
    </variant>
    <step>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="first-time-finish">
    <description>Ball carrier in front of goal shoots at once.</description>
    <variant>
      <ballcarrier role="A" regions="39 49"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="29 59"/>
      <free role="A" radius="300"/>
    </variant>
    <step>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
  <plan name="close-range-rebound">
    <description>Loose ball won at the edge of the defence area: the attacker shoots first time.</description>
    <variant>
      <ballcarrier role="A" regions="30 40 50 60"/>
    </variant>
    <step>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
</planbase>
