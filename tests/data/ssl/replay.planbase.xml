<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<planbase name="Replay test" format="1">
  <description>For tst_replay and the synthetic game of sc-loggen: a left-wing cross (as in ssl-offense) and a plan that never applies there.</description>
  <plan name="wing-cross">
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
  <plan name="right-corner">
    <variant>
      <ballcarrier role="A" regions="70 80"/>
    </variant>
    <step>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
</planbase>
