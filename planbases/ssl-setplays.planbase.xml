<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<planbase name="SSL set plays" format="1">
  <description>Set plays for an SSL Division B team attacking to the right (+x): our kick-off, direct free kicks near the box and from the corners, our penalty. Each applies only in its game state (the referee command and our colour); open it next to ssl-offense.planbase.xml for running play.</description>
  <plan name="kickoff-left-switch">
    <description>Kick-off: the kicker plays the ball back to the left, who carries it up the wing and crosses to the striker.</description>
    <variant>
      <gamestate is="kickoff-ours"/>
      <ballcarrier role="A" regions="35 36 45 46"/>
      <player role="B" regions="22-24 32-34"/>
      <player role="C" regions="43 44 53 54"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
        <move role="C" to="38"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="22-24 32-34"/>
      </conditions>
      <actions>
        <dribble role="B" to="27"/>
        <move role="C" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="27"/>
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
  <plan name="free-kick-edge-of-box">
    <description>Direct free kick at the edge of the box: a short pass to the striker beside the wall, who shoots.</description>
    <variant>
      <gamestate is="direct-free-ours"/>
      <ballcarrier role="A" regions="37 38 47 48"/>
      <player role="B" regions="39 49"/>
      <passlinefree from="A" to="B"/>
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
  <plan name="corner-left-cross">
    <description>Free kick from the left corner (direct or indirect): a cross to the striker near the penalty spot, who shoots.</description>
    <variant>
      <gamestate is="direct-free-ours indirect-free-ours"/>
      <ballcarrier role="A" regions="9 10 19 20"/>
      <player role="B" regions="29 39"/>
      <passlinefree from="A" to="B"/>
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
  <plan name="corner-right-cross">
    <description>Free kick from the right corner (direct or indirect): a cross to the striker near the penalty spot, who shoots.</description>
    <variant>
      <gamestate is="direct-free-ours indirect-free-ours"/>
      <ballcarrier role="A" regions="69 70 79 80"/>
      <player role="B" regions="49 59"/>
      <passlinefree from="A" to="B"/>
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
  <plan name="penalty-shot">
    <description>Our penalty: the kicker shoots.</description>
    <variant>
      <gamestate is="penalty-ours"/>
      <ballcarrier role="A" regions="38-40 48-50"/>
    </variant>
    <step>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
</planbase>
